#pragma once
// Reproducible random numbers for Monte Carlo sweeps, the same with every
// standard library: std::mt19937_64 (its sequence is fixed by the C++
// standard), mapped to [0, 1) by its top 53 bits (uniform01 of
// disturbance.h), and Box-Muller for normal samples. The library
// distributions (std::uniform_real_distribution, std::normal_distribution)
// are not used: their algorithms are implementation-defined.
//
// Sample k of a sweep with seed S draws from its own engine, seeded with
// splitmix64(S + 0x9E3779B97F4A7C15 (k + 1)), so a sample's values depend on
// (S, k) only: not on the thread that runs it, the shard, or other samples.

#include <cstdint>
#include <random>

namespace cartpole::analysis {

// The splitmix64 finaliser: a bijective 64-bit mix.
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);

class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t sample_index);
  // Uniform on [lo, hi): lo + (hi - lo) U with U in [0, 1).
  [[nodiscard]] double uniform(double lo, double hi);
  // Normal N(mu, sd^2) by Box-Muller from two uniforms U1, U2, the sensor
  // noise's standard_normal (sensor.h):
  //   mu + sd (sqrt(-2 ln(1 - U1)) cos(2 pi U2))   (1 - U1 in (0, 1], so ln is finite)
  [[nodiscard]] double normal(double mu, double sd);

 private:
  std::mt19937_64 engine_;
};

}  // namespace cartpole::analysis
