// Cost of one closed-loop control step on the Bullet truth:
//   raw      a hand-written btMultiBody loop (read joints, feedback, add the
//            joint force, stepSimulation(dt, 0, dt)), the floor to beat;
//   plant    the same loop through BulletPlant (Plant interface, friction
//            and disturbance torque computed every step);
//   exact    the same loop on ExactPlant (RK4 of the exact equations);
//   truth    BulletPlant with each engine-only truth option on (the cost
//            of friction's solver, a bending joint, bumpers, contact).
// The loop: pole hanging and swinging, cart held by u = -k_x x - k_v x_dot,
// so the state stays bounded however long the benchmark runs.
// After the runs, the ratios plant/raw per integrator and raw/exact are
// printed; the budget for BulletPlant is 1.2x raw. On a shared machine run
//   bench_bullet --benchmark_repetitions=10 --benchmark_min_time=0.2
//                --benchmark_enable_random_interleaving=true
// so that load changes hit every benchmark alike.
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <benchmark/benchmark.h>

#include "cartpole/plant/analytic_plants.h"
#include "cartpole/plant/bullet_plant.h"

namespace cartpole {
namespace {

constexpr double kDt = 1e-3;      // [s]
constexpr double kKx = 1.0;       // [N/m]
constexpr double kKv = 2.0;       // [N s/m]
const CartPoleState kStart{0.0, 0.0, 2.8, 0.0};

double feedback(double x, double x_dot) { return -kKx * x - kKv * x_dot; }

// The hand-written loop's engine: same settings as BulletPlant.
class RawEngine {
 public:
  explicit RawEngine(bool rk4) : body_(2, 0.0, btVector3(0, 0, 0), true, false) {
    const CartPoleParams p;
    const double rod = p.pole_inertia_com();
    world_.setGravity(btVector3(0, 0, -p.gravity));
    body_.setupPrismatic(0, p.cart_mass, btVector3(0, 0, 0), -1, btQuaternion::getIdentity(),
                         btVector3(1, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    body_.setupRevolute(1, p.pole_mass, btVector3(rod, rod, 0), 0, btQuaternion::getIdentity(),
                        btVector3(0, -1, 0), btVector3(0, 0, 0),
                        btVector3(0, 0, p.half_length()), true);
    body_.finalizeMultiDof();
    body_.setLinearDamping(0.0);
    body_.setAngularDamping(0.0);
    body_.setMaxCoordinateVelocity(std::numeric_limits<double>::infinity());
    body_.useRK4Integration(rk4);
    world_.addMultiBody(&body_);
    body_.setJointPos(1, kStart.theta);
  }
  ~RawEngine() { world_.removeMultiBody(&body_); }
  RawEngine(const RawEngine&) = delete;
  RawEngine& operator=(const RawEngine&) = delete;

  void control_step() {
    body_.addJointTorque(0, feedback(body_.getJointPos(0), body_.getJointVel(0)));
    world_.stepSimulation(kDt, 0, kDt);
  }
  [[nodiscard]] double theta() const { return body_.getJointPos(1); }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  btMultiBody body_;
};

void BM_RawBullet(benchmark::State& state) {
  RawEngine engine(state.range(0) != 0);
  for (auto _ : state) {
    engine.control_step();
    benchmark::DoNotOptimize(engine.theta());
  }
}

void closed_loop(benchmark::State& state, Plant& plant) {
  plant.reset(kStart);
  for (auto _ : state) {
    const CartPoleState s = plant.state();
    plant.step({feedback(s.x, s.x_dot), 0.0}, kDt);
    benchmark::DoNotOptimize(plant.state().theta);
  }
}

void BM_BulletPlant(benchmark::State& state) {
  BulletPlant plant(CartPoleParams{}, Friction{},
                    state.range(0) != 0 ? BulletIntegrator::kRk4 : BulletIntegrator::kEuler);
  closed_loop(state, plant);
}

// The engine-only truth (docs/truth.md), RK4: 0 none, 1 dry friction
// (constraint solver runs every step), 2 a 2-segment flexible pole,
// 3 bumpers at +-0.5 m, 4 pole-rail contact (broad- and narrow-phase).
void BM_BulletTruth(benchmark::State& state) {
  EngineTruth truth;
  switch (state.range(0)) {
    case 1: truth.cart_coulomb = 0.5; truth.pivot_coulomb = 0.002; break;
    case 2: truth.pole_segments = 2; truth.pole_bending_hz = 15.0; break;
    case 3: truth.end_stop_half_length = 0.5; break;
    case 4: truth.pole_contact = true; break;
    default: break;
  }
  BulletPlant plant(CartPoleParams{}, Friction{}, BulletIntegrator::kRk4, truth);
  closed_loop(state, plant);
}

void BM_ExactPlant(benchmark::State& state) {
  ExactPlant plant(CartPoleParams{}, Friction{});
  closed_loop(state, plant);
}

BENCHMARK(BM_RawBullet)->ArgName("rk4")->Arg(0)->Arg(1);
BENCHMARK(BM_BulletPlant)->ArgName("rk4")->Arg(0)->Arg(1);
BENCHMARK(BM_ExactPlant);
BENCHMARK(BM_BulletTruth)->ArgName("option")->DenseRange(0, 4);

// Console output plus, at the end, the ratios of mean real time per step.
class RatioReporter final : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    // Iteration runs, or only the "mean" aggregate under
    // --benchmark_report_aggregates_only; all benchmarks here report in ns.
    for (const Run& r : runs) {
      const bool iteration = r.run_type == Run::RT_Iteration && r.iterations > 0;
      const bool mean = r.run_type == Run::RT_Aggregate && r.aggregate_name == "mean";
      if (!iteration && !mean) continue;
      Mean& m = ns_[r.run_name.str()];
      m.sum += r.GetAdjustedRealTime();
      m.count += 1;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nmean real time per closed-loop step [ns]:\n");
    for (const auto& [name, m] : ns_) std::printf("  %-22s %8.1f\n", name.c_str(), m.value());
    ratio("BM_BulletPlant/rk4:0", "BM_RawBullet/rk4:0", "BulletPlant / raw, Euler (budget 1.2)");
    ratio("BM_BulletPlant/rk4:1", "BM_RawBullet/rk4:1", "BulletPlant / raw, RK4   (budget 1.2)");
    ratio("BM_RawBullet/rk4:1", "BM_RawBullet/rk4:0", "raw RK4 / raw Euler");
    ratio("BM_RawBullet/rk4:1", "BM_ExactPlant", "raw Bullet RK4 / ExactPlant RK4");
  }

 private:
  struct Mean {
    double sum = 0.0;
    int count = 0;
    [[nodiscard]] double value() const { return count > 0 ? sum / count : 0.0; }
  };
  void ratio(const std::string& a, const std::string& b, const char* label) const {
    const auto ia = ns_.find(a);
    const auto ib = ns_.find(b);
    if (ia == ns_.end() || ib == ns_.end() || ib->second.value() <= 0.0) return;
    std::printf("  %-40s %.3f\n", label, ia->second.value() / ib->second.value());
  }
  std::map<std::string, Mean> ns_;
};

}  // namespace
}  // namespace cartpole

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  cartpole::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
