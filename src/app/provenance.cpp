#include "cartpole/app/provenance.h"

#include "cartpole/plant/bullet_version.h"
#include "cartpole_build_info.h"

namespace cartpole {

const char* build_version() { return CARTPOLE_BUILD_VERSION; }

Provenance provenance(const std::string& scenario_hash) {
  Provenance p;
  p.version = CARTPOLE_BUILD_VERSION;
  p.scenario_hash = scenario_hash;
  p.bullet = bullet_header_version();
#if defined(__clang__)
  p.compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  p.compiler = std::string("gcc ") + __VERSION__;
#else
  p.compiler = "unknown";
#endif
  p.platform = CARTPOLE_BUILD_PLATFORM;
  return p;
}

}  // namespace cartpole
