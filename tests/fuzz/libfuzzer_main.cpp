// One libFuzzer target: CARTPOLE_FUZZ_ENTRY names the entry (fuzz_targets.h).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cartpole::fuzz::CARTPOLE_FUZZ_ENTRY(data, size);
}
