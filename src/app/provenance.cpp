#include "cartpole/app/provenance.h"

#include "cartpole/base/hash.h"
#include "cartpole/plant/bullet_version.h"
#include "cartpole_build_info.h"

namespace cartpole {

const char* build_version() { return CARTPOLE_BUILD_VERSION; }

nlohmann::ordered_json provenance(const Scenario& scenario) {
  nlohmann::ordered_json j;
  j["version"] = CARTPOLE_BUILD_VERSION;
  j["scenario_hash"] = fnv1a64_tag(to_toml(scenario));
  j["bullet"] = bullet_header_version();
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  j["compiler"] = std::string("gcc ") + __VERSION__;
#else
  j["compiler"] = "unknown";
#endif
  j["platform"] = CARTPOLE_BUILD_PLATFORM;
  return j;
}

}  // namespace cartpole
