#include "cartpole/render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cartpole {

SceneGeometry make_scene_geometry(double max_pole_length) {
  SceneGeometry g;
  // A hanging pole's tip stays 0.3 m above the ground.
  g.rail_top = max_pole_length + 0.30;
  // The wheels (on the cart's front and back faces) stand on the rail and
  // reach half a radius below the body.
  g.cart_bottom = g.rail_top + 0.5 * g.wheel_radius;
  g.pivot_height = g.cart_bottom + 0.7 * g.cart_height;
  // Pole plane: in front of the front wheels, with an axle gap.
  g.pole_plane_z = 0.5 * g.cart_depth + g.wheel_thickness + 0.021;
  g.pole_radius = std::clamp(0.024 * max_pole_length, 0.008, 0.05);
  return g;
}

CameraFraming frame_camera(const SceneGeometry& geometry, double max_pole_length, double aspect) {
  CameraFraming f;
  f.fov_y = 30.0 * std::numbers::pi / 180.0;
  // Vertically: the pole at any angle plus headroom for the text panel.
  // Horizontally: a horizontal pole plus the cart must fit a narrow tile.
  const double vertical = 1.35 * max_pole_length + 0.12;
  const double horizontal = (max_pole_length + 0.5 * geometry.cart_width + 0.12) / aspect;
  f.half_height = std::max(vertical, horizontal);
  f.distance = f.half_height / std::tan(0.5 * f.fov_y);
  f.eye_height = geometry.pivot_height;
  return f;
}

}  // namespace cartpole
