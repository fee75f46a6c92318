#include "cartpole/app/bullet_module.h"

#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "cartpole/app/validate.h"
#include "cartpole/base/module_loader.h"

namespace cartpole {

namespace {

using MakePlant = Plant* (*)(const CartPoleParams*, const Friction*, BulletIntegrator, const EngineTruth*);
using Validate = void (*)(const CartPoleParams*, double, double, ValidationReport*);

struct BulletModule {
  MakePlant make_plant = nullptr;
  Validate validate = nullptr;
};

// Loaded once and never unloaded: plants it made call back into it until
// the process ends.
const BulletModule& load_module() {
  static std::once_flag once;
  static BulletModule module;
  static std::string error;
  std::call_once(once, [] {
    void* handle = open_module("CARTPOLE_BULLET_MODULE", CARTPOLE_BULLET_MODULE, "Bullet", error);
    if (handle == nullptr) return;
    module.make_plant = reinterpret_cast<MakePlant>(::dlsym(handle, "cartpole_bullet_make_plant"));
    module.validate = reinterpret_cast<Validate>(::dlsym(handle, "cartpole_bullet_validate"));
    if (module.make_plant == nullptr || module.validate == nullptr) {
      module = {};
      error = "the Bullet module lacks cartpole_bullet_make_plant or cartpole_bullet_validate";
    }
  });
  if (module.make_plant == nullptr) throw std::runtime_error(error);
  return module;
}

}  // namespace

std::unique_ptr<Plant> make_bullet_plant(const CartPoleParams& truth, const Friction& friction,
                                         BulletIntegrator integrator, const EngineTruth& engine) {
  return std::unique_ptr<Plant>(load_module().make_plant(&truth, &friction, integrator, &engine));
}

ValidationReport validate_bullet(const CartPoleParams& truth, double dt, double duration) {
  ValidationReport report;
  load_module().validate(&truth, dt, duration, &report);
  return report;
}

PlantEntry bullet_plant_entry() {
  PlantEntry e;
  e.name = "bullet";
  e.description = "Bullet btMultiBody (prismatic cart, revolute pole), double precision: the ground truth";
  e.label = "Bullet engine";
  e.params = ParamSet(BulletParams{});
  e.ground_truth = true;
  e.make = [](const ParamSet& params, const TruthSpec& truth) -> std::unique_ptr<Plant> {
    return make_bullet_plant(truth.params, truth.friction, params.get<BulletParams>().integrator, truth.engine);
  };
  return e;
}

}  // namespace cartpole
