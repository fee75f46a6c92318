#include "cartpole/plant/bullet_version.h"

#include <LinearMath/btScalar.h>

namespace cartpole {

int bullet_header_version() { return BT_BULLET_VERSION; }
int bullet_library_version() { return btGetVersion(); }

}  // namespace cartpole
