#include "cartpole/analysis/sample_stream.h"

#include <cmath>
#include <numbers>

#include "cartpole/sim/disturbance.h"

namespace cartpole::analysis {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t sample_index)
    : engine_(splitmix64(seed + 0x9E3779B97F4A7C15ULL * (sample_index + 1))) {}

double SampleStream::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(engine_); }

double SampleStream::normal(double mu, double sd) {
  const double u1 = uniform01(engine_);
  const double u2 = uniform01(engine_);
  return mu + sd * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace cartpole::analysis
