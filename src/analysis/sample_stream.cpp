#include "cartpole/analysis/sample_stream.h"

#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/sensor.h"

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

double SampleStream::normal(double mu, double sd) { return mu + sd * standard_normal(engine_); }

}  // namespace cartpole::analysis
