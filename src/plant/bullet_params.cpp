#include "cartpole/plant/bullet_integrator.h"

namespace cartpole {

void describe_params(BulletParams& p, ParamVisitor& v) {
  visit_choice(v, "integrator", p.integrator, {"rk4", "euler"});
}

}  // namespace cartpole
