#pragma once
// What a sweep varies: grid axes (--grid KEY=LO:HI:N) and random parameters
// (--random KEY=uniform(LO,HI) | KEY=normal(MU,SD), --samples N, --seed S).
//
// Points: the grid is the Cartesian product of its axes (the last axis varies
// fastest); each grid point is run with `samples` random draws, so a sweep has
// points() = grid_points() * samples points per controller, and point
// p = g * samples + k is grid point g with random sample k. Sample k's values
// come from SampleStream(seed, k), so every grid point and every controller
// sees the same random draws (common random numbers: differences between
// controllers are not sampling noise).
//
// Keys are scenario keys (as for --set); a key's values are applied to the
// scenario with apply_override, so the same key names and ranges hold.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/scenario/scenario.h"

namespace cartpole::analysis {

// The most rollouts a sweep may have (over all controllers), so that a typo
// in N or --samples is an error, not a sweep that never ends.
inline constexpr std::size_t kMaxRollouts = 10'000'000;

// N points LO, LO + (HI - LO)/(N - 1), ..., HI (inclusive); N = 1 gives LO.
// The ends are exactly LO and HI; interior points are rounded to 15
// significant digits (0.2:0.4:3 gives 0.3, not 0.30000000000000004).
struct GridAxis {
  std::string key;
  double lo = 0.0;
  double hi = 0.0;
  std::size_t n = 1;
  [[nodiscard]] double value(std::size_t i) const;
  bool operator==(const GridAxis&) const = default;
};

enum class Distribution { kUniform, kNormal };

// uniform(a, b): [a, b); normal(a, b): mean a, standard deviation b.
struct RandomParam {
  std::string key;
  Distribution distribution = Distribution::kUniform;
  double a = 0.0;
  double b = 0.0;
  bool operator==(const RandomParam&) const = default;
};

struct SweepSpec {
  std::vector<GridAxis> grid;
  std::vector<RandomParam> random;
  std::uint64_t samples = 1;  // random draws per grid point (>= 1)
  std::uint64_t seed = 0;     // of the random draws

  // Both throw InputError when the product overflows std::size_t.
  [[nodiscard]] std::size_t grid_points() const;  // 1 without axes
  [[nodiscard]] std::size_t points() const;       // grid_points() * samples
  // Grid keys in axis order, then random keys: the parameter columns.
  [[nodiscard]] std::vector<std::string> keys() const;
  // The values of point p < points(), in keys() order.
  [[nodiscard]] std::vector<double> point(std::size_t p) const;
  bool operator==(const SweepSpec&) const = default;
};

// "KEY=LO:HI:N". Throws InputError: "--grid <text>: <what>".
[[nodiscard]] GridAxis parse_grid_axis(std::string_view text);
// "KEY=uniform(LO,HI)" or "KEY=normal(MU,SD)". Throws InputError.
[[nodiscard]] RandomParam parse_random_param(std::string_view text);
// Checks the spec against a base scenario: distinct keys, samples >= 1,
// samples > 1 only with random parameters, at most kMaxRollouts points, and
// every key and end value accepted by apply_override (grid LO and HI; the
// uniform's LO and HI; the normal's mean). On an integer key (e.g.
// disturbance.seed) every grid point must be a whole number and --random is
// refused. Throws InputError with the same message --set gives.
void validate_sweep_spec(const SweepSpec& spec, const Scenario& base);

// --shard K/N: this process runs the rollouts with index % N == K - 1.
struct Shard {
  std::size_t k = 1;  // 1-based slice
  std::size_t n = 1;  // number of slices
  [[nodiscard]] bool contains(std::size_t index) const { return index % n == k - 1; }
};
// "K/N" with 1 <= K <= N. Throws InputError.
[[nodiscard]] Shard parse_shard(std::string_view text);

// Applies "key=format_number(value)" to the scenario (apply_override).
void apply_parameter(Scenario& scenario, const std::string& key, double value);

[[nodiscard]] nlohmann::ordered_json to_json(const SweepSpec& spec);
// Inverse of to_json; throws InputError naming `origin` on a malformed spec.
[[nodiscard]] SweepSpec sweep_spec_from_json(const nlohmann::ordered_json& j, const std::string& origin);

}  // namespace cartpole::analysis
