#include "cartpole/analysis/sweep_spec.h"

#include <nlohmann/json.hpp>
#include <charconv>
#include <algorithm>
#include <cmath>
#include <set>

#include "cartpole/analysis/sample_stream.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"

namespace cartpole::analysis {

namespace {

// Trims spaces at both ends.
std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// Parses a finite double from the whole of `text`; false otherwise.
bool parse_double(std::string_view text, double& out) {
  text = trim(text);
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return !text.empty() && r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

// Splits "KEY=REST"; throws with `option` when there is no key.
std::pair<std::string, std::string_view> split_assignment(std::string_view text, const char* option,
                                                          const char* form) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError(std::string(option) + " " + std::string(text) + ": expected " + form);
  }
  return {std::string(trim(text.substr(0, eq))), text.substr(eq + 1)};
}

// Applies key=value to a copy of `base`, rephrasing apply_override's
// "--set key=value: what" as "<option> <text>: what".
void check_value(const Scenario& base, const std::string& key, double value, const std::string& option) {
  Scenario copy = base;
  const std::string assignment = key + "=" + format_number(value);
  try {
    apply_override(copy, assignment);
  } catch (const InputError& e) {
    std::string what = e.what();
    const std::string prefix = "--set " + assignment + ": ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    throw InputError(option + ": " + key + " = " + format_number(value) + ": " + what);
  }
}

std::string describe(const GridAxis& a) {
  return "--grid " + a.key + "=" + format_number(a.lo) + ":" + format_number(a.hi) + ":" +
         std::to_string(a.n);
}

std::string describe(const RandomParam& r) {
  return "--random " + r.key + "=" + (r.distribution == Distribution::kUniform ? "uniform(" : "normal(") +
         format_number(r.a) + "," + format_number(r.b) + ")";
}

}  // namespace

double GridAxis::value(std::size_t i) const {
  if (n <= 1 || i == 0) return lo;
  if (i + 1 >= n) return hi;  // exactly HI, not LO + (HI - LO) rounded
  const double v = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
  // Interior points to 15 significant digits, so that 0.2:0.4:3 gives 0.3, not
  // 0.30000000000000004 (a change of at most 5e-16 relative; to_chars and
  // from_chars round correctly, so this is the same on every platform).
  char text[32];
  const auto w = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 15);
  double rounded = v;
  std::from_chars(text, w.ptr, rounded);
  return std::clamp(rounded, lo, hi);
}

// a * b; throws InputError when it overflows.
static std::size_t multiply_points(std::size_t a, std::size_t b) {
  std::size_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) {
    throw InputError("the sweep has too many points (the product of the grid's N and --samples overflows); at most " +
                     std::to_string(kMaxRollouts) + " rollouts are allowed");
  }
  return product;
}

std::size_t SweepSpec::grid_points() const {
  std::size_t count = 1;
  for (const GridAxis& a : grid) count = multiply_points(count, a.n);
  return count;
}

std::size_t SweepSpec::points() const { return multiply_points(grid_points(), static_cast<std::size_t>(samples)); }

std::vector<std::string> SweepSpec::keys() const {
  std::vector<std::string> keys;
  for (const GridAxis& a : grid) keys.push_back(a.key);
  for (const RandomParam& r : random) keys.push_back(r.key);
  return keys;
}

std::vector<double> SweepSpec::point(std::size_t p) const {
  const std::size_t g = p / samples;
  const std::uint64_t k = p % samples;
  std::vector<double> values(grid.size() + random.size());
  std::size_t rest = g;
  for (std::size_t a = grid.size(); a-- > 0;) {  // last axis fastest
    values[a] = grid[a].value(rest % grid[a].n);
    rest /= grid[a].n;
  }
  SampleStream stream(seed, k);
  for (std::size_t r = 0; r < random.size(); ++r) {
    const RandomParam& rp = random[r];
    values[grid.size() + r] =
        rp.distribution == Distribution::kUniform ? stream.uniform(rp.a, rp.b) : stream.normal(rp.a, rp.b);
  }
  return values;
}

GridAxis parse_grid_axis(std::string_view text) {
  const auto [key, rest] = split_assignment(text, "--grid", "KEY=LO:HI:N, e.g. controller.aftsmc-do.k1=1:10:5");
  const auto fail = [&](const std::string& what) {
    throw InputError("--grid " + std::string(text) + ": " + what);
  };
  const std::size_t c1 = rest.find(':');
  const std::size_t c2 = c1 == std::string_view::npos ? c1 : rest.find(':', c1 + 1);
  if (c2 == std::string_view::npos || rest.find(':', c2 + 1) != std::string_view::npos) {
    fail("expected KEY=LO:HI:N, e.g. controller.aftsmc-do.k1=1:10:5");
  }
  GridAxis axis;
  axis.key = key;
  if (!parse_double(rest.substr(0, c1), axis.lo)) fail("LO is not a finite number");
  if (!parse_double(rest.substr(c1 + 1, c2 - c1 - 1), axis.hi)) fail("HI is not a finite number");
  const std::string_view n_text = trim(rest.substr(c2 + 1));
  long long n = 0;
  const auto r = std::from_chars(n_text.data(), n_text.data() + n_text.size(), n);
  if (n_text.empty() || r.ec != std::errc() || r.ptr != n_text.data() + n_text.size() || n < 1) {
    fail("N = " + std::string(n_text) + " must be an integer >= 1");
  }
  if (axis.lo > axis.hi) fail("LO = " + format_number(axis.lo) + " must not exceed HI = " + format_number(axis.hi));
  axis.n = static_cast<std::size_t>(n);
  return axis;
}

RandomParam parse_random_param(std::string_view text) {
  const char* form = "KEY=uniform(LO,HI) or KEY=normal(MU,SD)";
  const auto [key, rest_raw] = split_assignment(text, "--random", form);
  const std::string_view rest = trim(rest_raw);
  const auto fail = [&](const std::string& what) {
    throw InputError("--random " + std::string(text) + ": " + what);
  };
  const std::size_t open = rest.find('(');
  if (open == std::string_view::npos || rest.back() != ')') fail(std::string("expected ") + form);
  const std::string_view name = trim(rest.substr(0, open));
  RandomParam param;
  param.key = key;
  if (name == "uniform") {
    param.distribution = Distribution::kUniform;
  } else if (name == "normal") {
    param.distribution = Distribution::kNormal;
  } else {
    fail("unknown distribution '" + std::string(name) + "'; use uniform(LO,HI) or normal(MU,SD)");
  }
  const std::string_view args = rest.substr(open + 1, rest.size() - open - 2);
  const std::size_t comma = args.find(',');
  if (comma == std::string_view::npos || args.find(',', comma + 1) != std::string_view::npos) {
    fail(std::string("expected two numbers: ") + form);
  }
  if (!parse_double(args.substr(0, comma), param.a) || !parse_double(args.substr(comma + 1), param.b)) {
    fail(std::string("the arguments must be finite numbers: ") + form);
  }
  if (param.distribution == Distribution::kUniform && param.a > param.b) {
    fail("LO = " + format_number(param.a) + " must not exceed HI = " + format_number(param.b));
  }
  if (param.distribution == Distribution::kNormal && param.b < 0.0) {
    fail("SD = " + format_number(param.b) + " must be >= 0");
  }
  return param;
}

void validate_sweep_spec(const SweepSpec& spec, const Scenario& base) {
  if (spec.samples < 1) throw InputError("--samples " + std::to_string(spec.samples) + ": must be an integer >= 1");
  if (spec.samples > kMaxRollouts) {
    throw InputError("--samples " + std::to_string(spec.samples) + ": at most " + std::to_string(kMaxRollouts) +
                     " rollouts are allowed");
  }
  if (spec.samples > 1 && spec.random.empty()) {
    throw InputError("--samples " + std::to_string(spec.samples) +
                     ": needs at least one --random KEY=uniform(LO,HI) or KEY=normal(MU,SD)");
  }
  std::set<std::string> seen;
  for (const std::string& key : spec.keys()) {
    if (!seen.insert(key).second) throw InputError("sweep key '" + key + "' is given twice");
  }
  for (const GridAxis& a : spec.grid) {
    if (a.n > kMaxRollouts) {
      throw InputError(describe(a) + ": N = " + std::to_string(a.n) + " is too large; at most " +
                       std::to_string(kMaxRollouts) + " rollouts are allowed");
    }
  }
  const std::size_t points = spec.points();  // throws on overflow
  if (points > kMaxRollouts) {
    throw InputError("the sweep has " + std::to_string(points) + " points per controller; at most " +
                     std::to_string(kMaxRollouts) + " rollouts are allowed");
  }
  for (const GridAxis& a : spec.grid) {
    check_value(base, a.key, a.lo, describe(a));
    check_value(base, a.key, a.hi, describe(a));
    if (!is_integer_key(base, a.key)) continue;
    for (std::size_t i = 0; i < a.n; ++i) {
      const double v = a.value(i);
      if (v != std::floor(v)) {
        throw InputError(describe(a) + ": " + a.key + " is an integer key, but point " + std::to_string(i + 1) +
                         " is " + format_number(v) + "; use integer LO and HI with (HI - LO) / (N - 1) whole");
      }
    }
  }
  for (const RandomParam& r : spec.random) {
    if (is_integer_key(base, r.key)) {
      throw InputError(describe(r) + ": " + r.key + " is an integer key: use --grid " + r.key + "=LO:HI:N");
    }
    if (r.distribution == Distribution::kUniform) {
      check_value(base, r.key, r.a, describe(r));
      check_value(base, r.key, r.b, describe(r));
    } else {
      check_value(base, r.key, r.a, describe(r));
    }
  }
  if (points == 0) throw InputError("the sweep has no points");
}

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  long long k = 0;
  long long n = 0;
  bool ok = slash != std::string_view::npos;
  if (ok) {
    const std::string_view ks = text.substr(0, slash);
    const std::string_view ns = text.substr(slash + 1);
    const auto rk = std::from_chars(ks.data(), ks.data() + ks.size(), k);
    const auto rn = std::from_chars(ns.data(), ns.data() + ns.size(), n);
    ok = !ks.empty() && !ns.empty() && rk.ec == std::errc() && rn.ec == std::errc() &&
         rk.ptr == ks.data() + ks.size() && rn.ptr == ns.data() + ns.size() && n >= 1 && k >= 1 && k <= n;
  }
  if (!ok) throw InputError("--shard " + std::string(text) + ": expected K/N with 1 <= K <= N, e.g. 2/4");
  return Shard{static_cast<std::size_t>(k), static_cast<std::size_t>(n)};
}

void apply_parameter(Scenario& scenario, const std::string& key, double value) {
  apply_override(scenario, key + "=" + format_number(value));
}

nlohmann::ordered_json to_json(const SweepSpec& spec) {
  nlohmann::ordered_json j;
  j["grid"] = nlohmann::ordered_json::array();
  for (const GridAxis& a : spec.grid) j["grid"].push_back({{"key", a.key}, {"lo", a.lo}, {"hi", a.hi}, {"n", a.n}});
  j["random"] = nlohmann::ordered_json::array();
  for (const RandomParam& r : spec.random) {
    if (r.distribution == Distribution::kUniform) {
      j["random"].push_back({{"key", r.key}, {"distribution", "uniform"}, {"lo", r.a}, {"hi", r.b}});
    } else {
      j["random"].push_back({{"key", r.key}, {"distribution", "normal"}, {"mean", r.a}, {"sd", r.b}});
    }
  }
  j["samples"] = spec.samples;
  j["seed"] = spec.seed;
  return j;
}

SweepSpec sweep_spec_from_json(const nlohmann::ordered_json& j, const std::string& origin) {
  try {
    SweepSpec spec;
    for (const auto& a : j.at("grid")) {
      spec.grid.push_back(GridAxis{a.at("key").get<std::string>(), a.at("lo").get<double>(),
                                   a.at("hi").get<double>(), a.at("n").get<std::size_t>()});
    }
    for (const auto& r : j.at("random")) {
      const std::string dist = r.at("distribution").get<std::string>();
      if (dist == "uniform") {
        spec.random.push_back(RandomParam{r.at("key").get<std::string>(), Distribution::kUniform,
                                          r.at("lo").get<double>(), r.at("hi").get<double>()});
      } else if (dist == "normal") {
        spec.random.push_back(RandomParam{r.at("key").get<std::string>(), Distribution::kNormal,
                                          r.at("mean").get<double>(), r.at("sd").get<double>()});
      } else {
        throw InputError(origin + ": unknown distribution '" + dist + "'");
      }
    }
    spec.samples = j.at("samples").get<std::uint64_t>();
    spec.seed = j.at("seed").get<std::uint64_t>();
    return spec;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": malformed sweep spec: " + e.what());
  }
}

}  // namespace cartpole::analysis
