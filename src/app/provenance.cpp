#include "cartpole/app/provenance.h"

#include "cartpole/plant/bullet_version.h"
#include "cartpole_build_info.h"

namespace cartpole {

const char* build_version() { return CARTPOLE_BUILD_VERSION; }

nlohmann::ordered_json provenance(const std::string& scenario_hash) {
  nlohmann::ordered_json j;
  j["version"] = CARTPOLE_BUILD_VERSION;
  j["scenario_hash"] = scenario_hash;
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
