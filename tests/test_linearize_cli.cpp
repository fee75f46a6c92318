// cartpole linearize: the nominal model's Jacobians at upright, their ZOH
// discretization, and the Bullet engine's Jacobians measured against them.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cli_runner.h"

namespace cartpole {
namespace {

using testing::line_count;
using testing::run_cli;

const std::string& kPaper = testing::kPaperScenario;

// Paper parameters: M = m_c + m_p = 1.1 kg, l = 0.25 m, m_p = 0.1 kg.
constexpr double kG = 9.81, kM = 1.1, kL = 0.25, kMp = 0.1;
constexpr double kD0 = kL * (4.0 / 3.0 - kMp / kM);

TEST(LinearizeCli, ExactModelAtUprightMatchesTheClosedForm) {
  const auto r = run_cli({"linearize", kPaper, "--set", "nominal.model=exact", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse_json(r.out);
  EXPECT_NEAR(j["A"][3][2].get<double>(), kG / kD0, 1e-9);
  EXPECT_NEAR(j["A"][3][2].get<double>(), 31.583414634, 1e-9);
  EXPECT_NEAR(j["B"][3].get<double>(), 1.0 / (kM * kD0), 1e-9);
  EXPECT_NEAR(j["B"][3].get<double>(), 2.926829268, 1e-9);
  EXPECT_NEAR(j["A"][0][1].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["A"][2][3].get<double>(), 1.0, 1e-12);
  EXPECT_TRUE(j["plant"].is_null());
  EXPECT_EQ(j["at"]["force"].get<double>(), 0.0);
  ASSERT_EQ(j["eigenvalues"].size(), 4u);
  // Upright is unstable: one eigenvalue +sqrt(A[3][2]).
  double largest = -1e9;
  for (const auto& e : j["eigenvalues"]) largest = std::max(largest, e["re"].get<double>());
  EXPECT_NEAR(largest, std::sqrt(kG / kD0), 1e-6);
  // Ad = exp(A T) = I + A T + O(T^2), Bd = (I T + A T^2 / 2 + ...) B, T =
  // sim.control_period; checked against the series to third order (the
  // fourth-order term is ~|A|^4 T^4 / 24 < 1e-10).
  const double T = 1e-3;
  using M4 = std::array<std::array<double, 4>, 4>;
  M4 A{}, A2{}, A3{};
  for (int r_ = 0; r_ < 4; ++r_) {
    for (int c = 0; c < 4; ++c) A[r_][c] = j["A"][r_][c].get<double>();
  }
  const auto mul = [](const M4& x, const M4& y) {
    M4 out{};
    for (int r_ = 0; r_ < 4; ++r_) {
      for (int c = 0; c < 4; ++c) {
        for (int k = 0; k < 4; ++k) out[r_][c] += x[r_][k] * y[k][c];
      }
    }
    return out;
  };
  A2 = mul(A, A);
  A3 = mul(A2, A);
  for (int r_ = 0; r_ < 4; ++r_) {
    double bd = 0.0;
    for (int c = 0; c < 4; ++c) {
      const double first = (r_ == c ? 1.0 : 0.0) + A[r_][c] * T;
      EXPECT_NEAR(j["Ad"][r_][c].get<double>(), first, 2e-5) << r_ << "," << c;  // O(T^2)
      const double third = first + A2[r_][c] * T * T / 2 + A3[r_][c] * T * T * T / 6;
      EXPECT_NEAR(j["Ad"][r_][c].get<double>(), third, 1e-10) << r_ << "," << c;
      const double b = j["B"][c].get<double>();
      bd += ((r_ == c ? T : 0.0) + A[r_][c] * T * T / 2 + A2[r_][c] * T * T * T / 6) * b;
    }
    EXPECT_NEAR(j["Bd"][r_].get<double>(), bd, 1e-10) << r_;  // next term A^3 T^4 B / 24 ~ 4e-12
  }
}

TEST(LinearizeCli, BulletJacobiansAgreeWithTheExactModel) {
  const auto r = run_cli({"linearize", kPaper, "--set", "nominal.model=exact", "--plant", "bullet", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse_json(r.out);
  EXPECT_EQ(j["plant"], "bullet");
  for (int r_ = 0; r_ < 4; ++r_) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(j["engine_A"][r_][c].get<double>(), j["A"][r_][c].get<double>(), 1e-5) << r_ << "," << c;
    }
    EXPECT_NEAR(j["engine_B"][r_].get<double>(), j["B"][r_].get<double>(), 1e-5) << r_;
  }
  EXPECT_LT(j["max_abs_diff"].get<double>(), 1e-5);
}

TEST(LinearizeCli, PaperModelGainDiffersFromTheEngine) {
  const auto r = run_cli({"linearize", kPaper, "--plant", "bullet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("engine minus model"), std::string::npos);
  EXPECT_NE(r.out.find("theta > 0 counter-clockwise"), std::string::npos);
  const auto j = parse_json(run_cli({"linearize", kPaper, "--plant", "bullet", "--json"}).out);
  // The paper's b is M = 1.1 times the true gain: B[3] differs by 0.1 b_true.
  EXPECT_NEAR(j["B"][3].get<double>(), 1.0 / kD0, 1e-9);
  EXPECT_NEAR(j["engine_B"][3].get<double>(), 1.0 / (kM * kD0), 1e-5);
  EXPECT_GT(j["max_abs_diff"].get<double>(), 0.1);
}

TEST(LinearizeCli, BadAtGivesExitTwoAndOneLine) {
  const auto r = run_cli({"linearize", kPaper, "--at", "1,2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("error:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("--at"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace cartpole
