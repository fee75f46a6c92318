#include <string>

#include "cartpole/base/errors.h"
#include "cartpole/model/urdf_truth.h"
#include "fuzz_targets.h"

namespace cartpole::fuzz {

int urdf(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parse_urdf_truth(std::string(reinterpret_cast<const char*>(data), size), "fuzz.urdf");
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace cartpole::fuzz
