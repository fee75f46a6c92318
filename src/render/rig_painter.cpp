#include "rig_painter.h"

#include <algorithm>

#include "gl_headers.h"
#include "palette.h"

namespace cartpole {

namespace {

constexpr double kTrimOverhang = 0.003;  // the cart's trim reaches this far beyond its body [m]
constexpr double kPadWidth = 0.03;       // the rubber pad, along x [m]
constexpr double kBracketWidth = 0.025;  // the bracket, along x [m]
constexpr double kPlateWidth = 0.012;    // the limit plate without bumpers, along x [m]
constexpr double kBracketZ = -0.02;      // centre of the bracket in depth, behind the pole's plane [m]
constexpr double kMargin = 0.01;         // edge boxes are this much larger than the shapes [m]

Rgb mix(const Rgb& a, const Rgb& b, double w) {
  const auto f = static_cast<float>(w);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

void colour(const Rgb& c) { glColor4f(c.r, c.g, c.b, 1.0F); }

}  // namespace

RigPainter::RigPainter(const SceneGeometry& geometry, const ShapeLibrary& shapes)
    : g_(geometry), shapes_(shapes) {}

double RigPainter::stop_face(double half_length, int side) const {
  return side * (half_length + 0.5 * g_.cart_width + kTrimOverhang);
}

void RigPainter::track_ends(const View& view, const RigLook& rig, double t) {
  edge_boxes_.clear();
  if (!(rig.half_length > 0.0)) return;
  glEnable(GL_LIGHTING);
  const double flash_time = std::max(kImpactFlashTime, kImpactFlashFrames * view.frame_step);
  // From the rail's underside to a little above the cart's top.
  const double bottom = g_.rail_top - g_.rail_thickness;
  const double top = g_.cart_bottom + g_.cart_height + 0.03;
  const double depth = std::min(g_.rail_depth, 2.0 * (g_.pole_plane_z - g_.pole_radius + kBracketZ));
  for (const int side : {-1, 1}) {
    const double face = stop_face(rig.half_length, side) - view.camera_x;
    double outer = face + side * kPlateWidth;
    if (rig.bumpers) {
      const double flash = impact_flash(rig.impacts, side, t, flash_time);
      const double pad_height = 0.8 * g_.cart_height;
      colour(mix(palette::kBumper, palette::kImpactFlash, flash));
      shapes_.box(face + side * 0.5 * kPadWidth, g_.cart_bottom + 0.5 * g_.cart_height, kBracketZ, kPadWidth,
                  pad_height, 0.8 * g_.cart_depth);
      const double bracket = face + side * (kPadWidth + 0.5 * kBracketWidth);
      colour(mix(palette::kEndStop, palette::kImpactFlash, flash));
      shapes_.box(bracket, 0.5 * (bottom + top), kBracketZ, kBracketWidth, top - bottom, depth);
      outer = face + side * (kPadWidth + kBracketWidth);
    } else {
      colour(palette::kTrackLimit);
      shapes_.box(face + side * 0.5 * kPlateWidth, 0.5 * (bottom + top), kBracketZ, kPlateWidth, top - bottom,
                  depth);
    }
    edge_boxes_.push_back({{std::min(face, outer) - kMargin, bottom - kMargin, kBracketZ - 0.5 * depth - kMargin},
                           {std::max(face, outer) + kMargin, top + kMargin, kBracketZ + 0.5 * depth + kMargin}});
  }
}

}  // namespace cartpole
