#include "cartpole/control/controller_factory.h"

#include "cartpole/control/afotvsmc.h"
#include "cartpole/control/aftsmc_do.h"
#include "cartpole/control/simple_controllers.h"

namespace cartpole {

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  const NominalModel model(s.nominal.kind, s.nominal.params);
  switch (s.controller) {
    case ControllerKind::kAftsmcDo: return std::make_unique<AftsmcDoController>(s.aftsmc_do, model);
    case ControllerKind::kAfotvsmc: return std::make_unique<AfotvsmcController>(s.afotvsmc, model);
    case ControllerKind::kPassive: return std::make_unique<PassiveController>();
    case ControllerKind::kOpenLoop: return std::make_unique<OpenLoopController>(s.open_loop);
  }
  return nullptr;
}

}  // namespace cartpole
