// Sweep specs: --grid, --random, --samples, --shard parsing, the points they
// expand to, and one clear error line for each kind of bad input.
#include <nlohmann/json.hpp>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/analysis/sample_stream.h"
#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"

namespace cartpole::analysis {
namespace {

// The InputError message of `f`, or "" when it does not throw one.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepSpec, GridAxisIsInclusiveAndEndsExactlyAtHi) {
  const GridAxis a = parse_grid_axis("controller.aftsmc-do.k1=1:10:4");
  EXPECT_EQ(a.key, "controller.aftsmc-do.k1");
  EXPECT_EQ(a.n, 4u);
  EXPECT_DOUBLE_EQ(a.value(0), 1.0);
  EXPECT_DOUBLE_EQ(a.value(1), 4.0);
  EXPECT_DOUBLE_EQ(a.value(2), 7.0);
  EXPECT_EQ(a.value(3), 10.0);
  // 0.1:0.7:7 would give 0.7000000000000001 for the last point by the formula.
  EXPECT_EQ(parse_grid_axis("x=0.1:0.7:7").value(6), 0.7);
  // Interior points are rounded to 15 digits: the formula gives 0.30000000000000004.
  EXPECT_EQ(parse_grid_axis("x=0.2:0.4:3").value(1), 0.3);
  EXPECT_EQ(format_number(parse_grid_axis("x=0.1:0.7:7").value(2)), "0.3");
  // The ends are LO and HI bit for bit, even when they have 17 digits.
  const GridAxis odd{"x", 0.1 + 0.2, 0.7000000000000001, 4};
  EXPECT_EQ(odd.value(0), 0.1 + 0.2);
  EXPECT_EQ(odd.value(3), 0.7000000000000001);
  for (std::size_t i = 0; i + 1 < 4; ++i) EXPECT_LT(odd.value(i), odd.value(i + 1));
  // N = 1 means LO.
  EXPECT_EQ(parse_grid_axis("x=2:5:1").value(0), 2.0);
  EXPECT_EQ(parse_grid_axis("x=-1e-3:2e-3:2").lo, -1e-3);
}

TEST(SweepSpec, GridIsTheCartesianProductWithTheLastAxisFastest) {
  SweepSpec spec;
  spec.grid = {parse_grid_axis("a.x=0:1:2"), parse_grid_axis("b.y=10:30:3")};
  ASSERT_EQ(spec.points(), 6u);
  EXPECT_EQ(spec.keys(), (std::vector<std::string>{"a.x", "b.y"}));
  EXPECT_EQ(spec.point(0), (std::vector<double>{0, 10}));
  EXPECT_EQ(spec.point(1), (std::vector<double>{0, 20}));
  EXPECT_EQ(spec.point(2), (std::vector<double>{0, 30}));
  EXPECT_EQ(spec.point(3), (std::vector<double>{1, 10}));
  EXPECT_EQ(spec.point(5), (std::vector<double>{1, 30}));
}

TEST(SweepSpec, RandomSamplesAreSeededAndSharedAcrossGridPoints) {
  SweepSpec spec;
  spec.grid = {parse_grid_axis("a.x=0:1:2")};
  spec.random = {parse_random_param("initial.theta=uniform(0.1,0.5)"),
                 parse_random_param("nominal.pole_mass=normal(0.1,0.01)")};
  spec.samples = 3;
  spec.seed = 42;
  ASSERT_EQ(spec.points(), 6u);
  // Point p = g * samples + k: sample k is the same draw at every grid point.
  for (std::size_t k = 0; k < 3; ++k) {
    const std::vector<double> g0 = spec.point(k), g1 = spec.point(3 + k);
    EXPECT_EQ(g0[0], 0.0);
    EXPECT_EQ(g1[0], 1.0);
    EXPECT_EQ(g0[1], g1[1]);
    EXPECT_EQ(g0[2], g1[2]);
    SampleStream stream(42, k);
    EXPECT_EQ(g0[1], stream.uniform(0.1, 0.5));
    EXPECT_EQ(g0[2], stream.normal(0.1, 0.01));
    EXPECT_GE(g0[1], 0.1);
    EXPECT_LT(g0[1], 0.5);
  }
  EXPECT_NE(spec.point(0)[1], spec.point(1)[1]);
  SweepSpec other = spec;
  other.seed = 43;
  EXPECT_NE(other.point(0)[1], spec.point(0)[1]);
  std::printf("seed 42 sample 0: theta %.17g, pole_mass %.17g\n", spec.point(0)[1], spec.point(0)[2]);
}

TEST(SweepSpec, ParseErrorsAreOneClearLine) {
  struct Case {
    std::string text;
    bool grid;
    std::string expected;
  };
  const Case cases[] = {
      {"controller.aftsmc-do.k1=5:1:3", true, "LO = 5 must not exceed HI = 1"},
      {"controller.aftsmc-do.k1=1:5:0", true, "N = 0 must be an integer >= 1"},
      {"controller.aftsmc-do.k1=1:5:2.5", true, "N = 2.5 must be an integer >= 1"},
      {"controller.aftsmc-do.k1=1:5", true, "expected KEY=LO:HI:N"},
      {"=1:5:3", true, "expected KEY=LO:HI:N"},
      {"controller.aftsmc-do.k1=one:5:3", true, "LO is not a finite number"},
      {"controller.aftsmc-do.k1=1:inf:3", true, "HI is not a finite number"},
      {"initial.theta=gauss(0,1)", false, "unknown distribution 'gauss'; use uniform(LO,HI) or normal(MU,SD)"},
      {"initial.theta=uniform(1,0)", false, "LO = 1 must not exceed HI = 0"},
      {"initial.theta=normal(0,-1)", false, "SD = -1 must be >= 0"},
      {"initial.theta=uniform(0)", false, "expected two numbers"},
      {"initial.theta=uniform(0,x)", false, "must be finite numbers"},
      {"initial.theta", false, "expected KEY=uniform(LO,HI) or KEY=normal(MU,SD)"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of([&] {
      if (c.grid) {
        (void)parse_grid_axis(c.text);
      } else {
        (void)parse_random_param(c.text);
      }
    });
    std::printf("%s %s -> %s\n", c.grid ? "--grid" : "--random", c.text.c_str(), message.c_str());
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_EQ(message.rfind(c.grid ? "--grid " + c.text : "--random " + c.text, 0), 0u) << message;
  }
}

TEST(SweepSpec, KeysAreValidatedLikeSet) {
  const Scenario base = default_scenario();
  const auto check = [&](SweepSpec spec) { return error_of([&] { validate_sweep_spec(spec, base); }); };
  SweepSpec unknown;
  unknown.grid = {parse_grid_axis("sim.durration=1:2:2")};
  const std::string m1 = check(unknown);
  std::printf("%s\n", m1.c_str());
  EXPECT_NE(m1.find("unknown key 'sim.durration'; keys of [sim] are duration"), std::string::npos) << m1;

  SweepSpec range;
  range.grid = {parse_grid_axis("controller.aftsmc-do.gamma1=0.5:1:3")};
  const std::string m2 = check(range);
  std::printf("%s\n", m2.c_str());
  EXPECT_NE(m2.find("controller.aftsmc-do.gamma1 = 1: must be a finite number in (0, 1)"), std::string::npos) << m2;

  SweepSpec choice;
  choice.random = {parse_random_param("sim.plant=uniform(0,1)")};
  EXPECT_NE(check(choice).find("must be one of"), std::string::npos);

  SweepSpec twice;
  twice.grid = {parse_grid_axis("initial.theta=0:1:2")};
  twice.random = {parse_random_param("initial.theta=uniform(0,1)")};
  EXPECT_NE(check(twice).find("sweep key 'initial.theta' is given twice"), std::string::npos);

  SweepSpec samples_alone;
  samples_alone.samples = 10;
  EXPECT_NE(check(samples_alone).find("--samples 10: needs at least one --random"), std::string::npos);

  SweepSpec integer_key;  // a grid of whole numbers works on an integer key
  integer_key.grid = {parse_grid_axis("disturbance.seed=0:9:10")};
  EXPECT_EQ(check(integer_key), "");

  // Every point of a grid on an integer key must be whole, not only LO and HI.
  SweepSpec fractional;
  fractional.grid = {parse_grid_axis("disturbance.seed=0:10:4")};
  const std::string m3 = check(fractional);
  std::printf("%s\n", m3.c_str());
  EXPECT_EQ(m3, "--grid disturbance.seed=0:10:4: disturbance.seed is an integer key, but point 2 is "
                "3.33333333333333; use integer LO and HI with (HI - LO) / (N - 1) whole");
  SweepSpec drawn;  // random draws are never whole numbers
  drawn.random = {parse_random_param("disturbance.seed=uniform(0,10)")};
  const std::string m4 = check(drawn);
  std::printf("%s\n", m4.c_str());
  EXPECT_EQ(m4, "--random disturbance.seed=uniform(0,10): disturbance.seed is an integer key: use --grid "
                "disturbance.seed=LO:HI:N");
  SweepSpec real_key;  // a real key that refuses 0.5 by its range is not taken for an integer key
  real_key.random = {parse_random_param("controller.aftsmc-do.gamma2=uniform(1.5,2)")};  // (1, inf)
  EXPECT_EQ(check(real_key), "");
}

TEST(SweepSpec, SizeIsCheckedAndCapped) {
  const Scenario base = default_scenario();
  const auto check = [&](SweepSpec spec) { return error_of([&] { validate_sweep_spec(spec, base); }); };
  SweepSpec overflow;  // 2^32 x 2^32 points overflow std::size_t
  overflow.grid = {GridAxis{"initial.theta", 0, 1, std::size_t{1} << 32},
                   GridAxis{"initial.theta_dot", 0, 1, std::size_t{1} << 32}};
  EXPECT_NE(error_of([&] { (void)overflow.points(); }).find("the sweep has too many points"), std::string::npos);
  EXPECT_NE(check(overflow).find("at most 10000000 rollouts"), std::string::npos) << check(overflow);

  SweepSpec huge_axis;
  huge_axis.grid = {parse_grid_axis("initial.theta=0:1:100000000000")};
  EXPECT_EQ(check(huge_axis), "--grid initial.theta=0:1:100000000000: N = 100000000000 is too large; at most "
                              "10000000 rollouts are allowed");
  SweepSpec product;
  product.grid = {parse_grid_axis("initial.theta=0:1:4000"), parse_grid_axis("initial.theta_dot=0:1:4000")};
  EXPECT_EQ(check(product), "the sweep has 16000000 points per controller; at most 10000000 rollouts are allowed");
  SweepSpec many_samples;
  many_samples.random = {parse_random_param("initial.theta=uniform(0,1)")};
  many_samples.samples = std::uint64_t{1} << 63;
  EXPECT_NE(check(many_samples).find("at most 10000000 rollouts are allowed"), std::string::npos);
  SweepSpec zero;
  zero.samples = 0;
  EXPECT_EQ(check(zero), "--samples 0: must be an integer >= 1");
  SweepSpec fine;
  fine.grid = {parse_grid_axis("initial.theta=0:1:1000"), parse_grid_axis("initial.theta_dot=0:1:1000")};
  EXPECT_EQ(check(fine), "");
}

TEST(SweepSpec, ShardsPartitionTheIndices) {
  const Shard s = parse_shard("2/3");
  EXPECT_EQ(s.k, 2u);
  EXPECT_EQ(s.n, 3u);
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  EXPECT_FALSE(s.contains(0));
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "3", "1/2/3", "-1/2"}) {
    const std::string m = error_of([&] { (void)parse_shard(bad); });
    EXPECT_NE(m.find("expected K/N with 1 <= K <= N"), std::string::npos) << bad << ": " << m;
  }
}

TEST(SweepSpec, NumbersRoundTripThroughText) {
  for (double v : {0.1, 1.0 / 3.0, 3.0, -2.5e-7, 123456789.125}) {
    const std::string text = format_number(v);
    EXPECT_EQ(std::stod(text), v) << text;
  }
  EXPECT_EQ(format_number(3.0), "3");
  SweepSpec spec;
  spec.grid = {parse_grid_axis("a.x=0.1:0.3:3")};
  spec.random = {parse_random_param("b.y=normal(1,0.5)")};
  spec.samples = 2;
  spec.seed = 9;
  const SweepSpec back = sweep_spec_from_json(to_json(spec), "test");
  EXPECT_EQ(back.points(), spec.points());
  for (std::size_t p = 0; p < spec.points(); ++p) EXPECT_EQ(back.point(p), spec.point(p));
}

}  // namespace
}  // namespace cartpole::analysis
