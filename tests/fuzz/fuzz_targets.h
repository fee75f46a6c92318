#pragma once
// Fuzz entry points, one per input parser. Each takes arbitrary bytes,
// returns 0, and lets through only what is a bug: a bad input must end in
// InputError (caught here), never in a crash, a hang or another exception.
// libfuzzer_main.cpp turns one into a libFuzzer target (-DCARTPOLE_FUZZ=ON,
// clang); test_fuzz_corpora.cpp feeds every seed and regression file under
// tests/fuzz/<target>/ to them in the normal build.

#include <cstddef>
#include <cstdint>

namespace cartpole::fuzz {

// TOML scenario text; lines "#set KEY=VALUE" at the top are --set overrides.
int scenario(const std::uint8_t* data, std::size_t size);
// trajectory.csv text.
int trajectory(const std::uint8_t* data, std::size_t size);
// URDF XML.
int urdf(const std::uint8_t* data, std::size_t size);
// One sweep option per line: "grid KEY=LO:HI:N", "random KEY=uniform(A,B)",
// "shard K/N"; then the spec is checked against the default scenario.
int sweep_spec(const std::uint8_t* data, std::size_t size);

}  // namespace cartpole::fuzz
