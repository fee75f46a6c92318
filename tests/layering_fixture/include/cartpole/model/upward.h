#pragma once
// A model header that includes the loop: the layering check must refuse it.
#include "cartpole/sim/rollout.h"
