#include <array>

#include "cartpole/render/scene.h"

namespace cartpole {

Rgb run_colour(std::size_t index) {
  // Index 0 matches the solid pole; the rest are distinct from it and from
  // the reference ghost's blue, and readable on the light ground.
  static constexpr std::array<Rgb, 6> kGhosts = {{
      {0.00F, 0.62F, 0.58F},  // teal
      {0.58F, 0.36F, 0.82F},  // violet
      {0.38F, 0.66F, 0.16F},  // green
      {0.86F, 0.20F, 0.36F},  // crimson
      {0.55F, 0.40F, 0.24F},  // brown
      {0.35F, 0.38F, 0.45F},  // slate
  }};
  if (index == 0) return {0.96F, 0.47F, 0.10F};  // orange
  return kGhosts[(index - 1) % kGhosts.size()];
}

}  // namespace cartpole
