#include "cartpole/plant/bullet_version.h"

// Bullet's headers only: the library itself is in the Bullet module.
#include <LinearMath/btScalar.h>

namespace cartpole {

int bullet_header_version() { return BT_BULLET_VERSION; }

}  // namespace cartpole
