#include "scene_painter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "backdrop.h"
#include "gl_headers.h"
#include "palette.h"

namespace cartpole {

namespace {

constexpr double kGroundExtent = 300.0;  // the rail runs +-300 m around the camera
constexpr double kSceneDepth = 200.0;    // the far plane is this far behind the rail [m]
constexpr double kRailTickSpacing = 0.5; // [m]
constexpr double kBoxMargin = 0.01;      // edge boxes are this much larger than the shapes [m]

void colour(const Rgb& c, float alpha = 1.0F) { glColor4f(c.r, c.g, c.b, alpha); }

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace

// Half the width the camera sees at the posts' depth, with 1 m to spare [m].
double ScenePainter::view_half_width(const View& view) const {
  return view.framing.half_height * view.aspect * (1.0 + g_.pole_plane_z / view.framing.distance) + 1.0;
}

ScenePainter::ScenePainter(const SceneGeometry& geometry, const ShapeLibrary& shapes)
    : g_(geometry), shapes_(shapes) {}

void ScenePainter::begin(const View& view) {
  edge_boxes_.clear();

  const CameraFraming& f = view.framing;
  const double near_plane = 0.1;
  const double far_plane = kSceneDepth + f.distance + 50.0;
  const double top = near_plane * std::tan(0.5 * f.fov_y);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-top * view.aspect, top * view.aspect, -top, top, near_plane, far_plane);
  // Level camera in front of the pole plane, looking along -z.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(0.0, -f.eye_height, -(g_.pole_plane_z + f.distance));

  const GLfloat fog_colour[4] = {palette::kHorizon.r, palette::kHorizon.g, palette::kHorizon.b,
                                 1.0F};
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogfv(GL_FOG_COLOR, fog_colour);
  glFogf(GL_FOG_START, static_cast<GLfloat>(f.distance + kFogStart));
  glFogf(GL_FOG_END, static_cast<GLfloat>(f.distance + kFogEnd));

  // Key light from the upper right front, a weak fill from the camera.
  const GLfloat key_position[4] = {0.45F, 0.9F, 0.65F, 0.0F};
  const GLfloat key_diffuse[4] = {0.70F, 0.70F, 0.68F, 1.0F};
  const GLfloat fill_position[4] = {-0.3F, 0.2F, 1.0F, 0.0F};
  const GLfloat fill_diffuse[4] = {0.22F, 0.22F, 0.24F, 1.0F};
  const GLfloat ambient[4] = {0.36F, 0.36F, 0.38F, 1.0F};
  const GLfloat black[4] = {0.0F, 0.0F, 0.0F, 1.0F};
  glLightfv(GL_LIGHT0, GL_POSITION, key_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_position);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, black);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
}

// The body and trim, the wheels on the rail (with hubs and spokes in front)
// and the pivot (axle, collar, cap) up to just in front of the pole plane.
Box3 ScenePainter::cart_box(double x_rel) const {
  const double r = g_.wheel_radius;
  const double half_x = std::max({0.5 * g_.cart_width + 0.003, 0.34 * g_.cart_width + r,
                                  1.9 * g_.pole_radius});
  const double bottom = std::min(g_.cart_bottom, g_.rail_top);
  const double top = std::max({g_.cart_bottom + g_.cart_height, g_.rail_top + 2.0 * r,
                               g_.pivot_height + 1.9 * g_.pole_radius});
  const double wheels = 0.5 * g_.cart_depth + 1.5 * g_.wheel_thickness + 0.01;
  const double front = std::max(wheels, g_.pole_plane_z + 2.1 * g_.pole_radius);
  return {{x_rel - half_x - kBoxMargin, bottom - kBoxMargin, -wheels - kBoxMargin},
          {x_rel + half_x + kBoxMargin, top + kBoxMargin, front + kBoxMargin}};
}

// The capped cylinders of radius pole_radius from the pivot through each
// segment's end to the tip, and the tip's ball of radius tip_radius.
Box3 ScenePainter::pole_box(double x_rel, const PoleShape& shape, double tip_radius) const {
  double lo_x = x_rel, hi_x = x_rel, lo_y = g_.pivot_height, hi_y = g_.pivot_height;
  for (std::size_t k = 1; k <= shape.segments; ++k) {
    const double x = x_rel + shape.joint_x(k);
    const double y = g_.pivot_height + shape.joint_y(k);
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
  }
  const double m = std::max(g_.pole_radius, tip_radius) + kBoxMargin;
  return {{lo_x - m, lo_y - m, g_.pole_plane_z - m}, {hi_x + m, hi_y + m, g_.pole_plane_z + m}};
}

void ScenePainter::posts(const View& view) {
  glEnable(GL_LIGHTING);
  const double half_view = view_half_width(view);
  // Supports every post_spacing metres, with a foot plate. A post of width
  // w that moves `blur` during the exposure is, box-filtered, a smear of
  // width w + blur at opacity w / (w + blur).
  const double post_bottom_height = g_.rail_top - g_.rail_thickness;
  const double post_width = 0.05;
  // A smear wider than the view is drawn as wide as the view: the tint it
  // gives the ground, post_width / post_spacing, is the same at any width.
  const double smear = post_width + std::min(view.ground_blur, 2.0 * half_view);
  const auto post_alpha = static_cast<float>(post_width / smear);
  const bool blurred = post_alpha < 0.98F;
  if (blurred) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
  }
  colour(palette::kPost, blurred ? post_alpha : 1.0F);
  constexpr double kPostZ = -0.02;      // z of the posts' and feet's centres [m]
  constexpr double kFootDepth = 0.16;   // the foot plate's side along z [m]
  // Only the posts that can reach into the view (half_view has 1 m to spare),
  // counted from the camera: as many as the frame holds wherever it is.
  const double drawn_width = blurred ? smear : post_width;
  const double foot_width = kFootDepth + (blurred ? smear - post_width : 0.0);
  const double reach = half_view + 0.5 * std::max(drawn_width, foot_width);
  const double phase = std::fmod(view.camera_x, g_.post_spacing);  // exact
  const int posts_each_side = static_cast<int>(std::ceil(reach / g_.post_spacing)) + 1;
  for (int k = -posts_each_side; k <= posts_each_side; ++k) {
    const double x = k * g_.post_spacing - phase;
    shapes_.box(x, 0.5 * post_bottom_height, kPostZ, drawn_width, post_bottom_height, post_width);
    shapes_.box(x, 0.006, kPostZ, foot_width, 0.012, kFootDepth);
    // The post's two sides (a blurred post is a wide translucent smear with
    // nothing inside to smooth; its top meets the rail) and the foot, all
    // as deep as the foot.
    const double back = kPostZ - 0.5 * kFootDepth - kBoxMargin;
    const double front = kPostZ + 0.5 * kFootDepth + kBoxMargin;
    for (const double side : {x - 0.5 * drawn_width, x + 0.5 * drawn_width}) {
      edge_boxes_.push_back({{side - kBoxMargin, -kBoxMargin, back},
                             {side + kBoxMargin, post_bottom_height + kBoxMargin, front}});
    }
    edge_boxes_.push_back({{x - 0.5 * foot_width - kBoxMargin, -kBoxMargin, back},
                           {x + 0.5 * foot_width + kBoxMargin, 0.012 + kBoxMargin, front}});
  }
  if (blurred) {
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
}

void ScenePainter::rail(const View& view) {
  glEnable(GL_LIGHTING);
  const double rail_y = g_.rail_top - 0.5 * g_.rail_thickness;
  colour(palette::kRail);
  shapes_.box(0.0, rail_y, 0.0, 2.0 * kGroundExtent, g_.rail_thickness, g_.rail_depth);
  // The rail with the ticks on its front face.
  edge_boxes_.push_back({{-kGroundExtent, g_.rail_top - g_.rail_thickness - kBoxMargin,
                          -0.5 * g_.rail_depth - kBoxMargin},
                         {kGroundExtent, g_.rail_top + kBoxMargin, 0.5 * g_.rail_depth + 0.003 + kBoxMargin}});

  // Tick marks on the rail's front face: the finest motion cue, faded by blur.
  const double half_view = view_half_width(view);
  const auto tick_alpha = static_cast<float>(pattern_contrast(view.ground_blur, kRailTickSpacing));
  if (tick_alpha > 0.0F) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    colour(palette::kRailTick, tick_alpha);
    // Counted from the camera like the posts; the phase is taken over two
    // ticks, so that k even is a metre mark as it is from the origin.
    const double phase = std::fmod(view.camera_x, 2.0 * kRailTickSpacing);  // exact
    const int ticks_each_side = static_cast<int>(std::ceil(half_view / kRailTickSpacing)) + 2;
    for (int k = -ticks_each_side; k <= ticks_each_side; ++k) {
      const double x = k * kRailTickSpacing - phase;
      const bool metre = k % 2 == 0;
      const double h = (metre ? 0.8 : 0.45) * g_.rail_thickness;
      shapes_.box(x, g_.rail_top - 0.5 * h, 0.5 * g_.rail_depth + 0.001, 0.006, h, 0.002);
    }
    glDisable(GL_BLEND);
  }
}

template <typename Draw>
void ScenePainter::as_ghost(const Rgb& c, float alpha, Draw draw) {
  // Two passes: depth of the ghost's nearest surfaces first, then colour
  // only where that depth is met, so each pixel is tinted once. The
  // polygon offset keeps ghosts behind the solid cart-pole they overlap.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0F, 8.0F);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  draw();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_COLOR_MATERIAL);
  const GLfloat material[4] = {c.r, c.g, c.b, alpha};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, material);
  draw();
  glEnable(GL_COLOR_MATERIAL);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void ScenePainter::cart_pole(const View& view, const RunPose& pose, double pole_length,
                             const Appearance& appearance, double tip_mass) {
  const double x_rel = pose.x - view.camera_x;
  const PoleShape shape = pole_shape(pose, pole_length);
  const double tip = tip_radius(tip_mass);
  blur_ = 0.5 * std::fabs(pose.x_dot) * view.frame_step;
  edge_boxes_.push_back(bounding(cart_box(x_rel), pole_box(x_rel, shape, tip)));
  glEnable(GL_LIGHTING);
  if (appearance.ghost) {
    as_ghost(appearance.colour, appearance.alpha, [&] {
      cart(x_rel, pose.x, true);
      pole(x_rel, shape);
      tip_ball(x_rel, shape, tip);
      pivot(x_rel);
    });
    return;
  }
  cart(x_rel, pose.x, false);
  colour(palette::kPole);
  pole(x_rel, shape);
  colour(palette::kTipMass);
  tip_ball(x_rel, shape, tip);
  pivot(x_rel);
}

void ScenePainter::reference_pole(const View& view, double x, double theta_ref,
                                  double pole_length) {
  if (!std::isfinite(theta_ref)) return;
  const PoleShape shape = rigid_pole(theta_ref, pole_length);
  edge_boxes_.push_back(pole_box(x - view.camera_x, shape, 0.0));
  glEnable(GL_LIGHTING);
  as_ghost(palette::kReference, palette::kReferenceAlpha, [&] { pole(x - view.camera_x, shape); });
}

void ScenePainter::cart(double x_rel, double x_world, bool ghost) {
  const double body_y = g_.cart_bottom + 0.5 * g_.cart_height;
  if (!ghost) colour(palette::kCart);
  shapes_.box(x_rel, body_y, 0.0, g_.cart_width, g_.cart_height, g_.cart_depth);
  if (!ghost) colour(palette::kCartTrim);
  shapes_.box(x_rel, g_.cart_bottom + 0.06 * g_.cart_height, 0.0, g_.cart_width + 0.006,
              0.12 * g_.cart_height, g_.cart_depth + 0.006);

  // Wheels on the front and back faces, standing on the rail; they roll
  // (rotation -x / r about z) so slow motion is visible on the cart itself.
  const double r = g_.wheel_radius;
  const double wheel_y = g_.rail_top + r;
  const double wheel_z = 0.5 * g_.cart_depth + 0.5 * g_.wheel_thickness;
  const double roll = -degrees(x_world / r);
  // The spoke looks the same every half turn: fade it as the wheel turns
  // through more of that during one exposure.
  const float spoke_alpha =
      static_cast<float>(std::clamp(1.0 - (blur_ / r) / std::numbers::pi, 0.0, 1.0));
  for (const double side : {-1.0, 1.0}) {
    for (const double along : {-0.34, 0.34}) {
      const double wx = x_rel + along * g_.cart_width;
      const double wz = side * wheel_z;
      if (!ghost) colour(palette::kTyre);
      shapes_.cylinder_z(wx, wheel_y, wz, r, g_.wheel_thickness);
      if (ghost || side < 0.0) continue;
      colour(palette::kHub);
      shapes_.cylinder_z(wx, wheel_y, wz + 0.5 * g_.wheel_thickness, 0.42 * r, 0.004);
      if (spoke_alpha <= 0.0F) continue;
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      colour(palette::kHub, spoke_alpha);
      glPushMatrix();
      glTranslated(wx, wheel_y, wz + 0.5 * g_.wheel_thickness + 0.002);
      glRotated(std::fmod(roll, 360.0), 0.0, 0.0, 1.0);
      shapes_.box(0.0, 0.0, 0.0, 1.7 * r, 0.18 * r, 0.003);
      glPopMatrix();
      glDisable(GL_BLEND);
    }
  }
}

void ScenePainter::pole(double x_rel, const PoleShape& shape) {
  // Rotating +y by an angle counter-clockwise about +z puts a segment's end
  // at (-sin, cos) * its length: the project's convention. A bent pole's
  // segments meet in a ball of the pole's radius, so the joints stay closed.
  for (std::size_t k = 0; k < shape.segments; ++k) {
    const double jx = x_rel + shape.joint_x(k);
    const double jy = g_.pivot_height + shape.joint_y(k);
    if (k > 0) shapes_.sphere(jx, jy, g_.pole_plane_z, g_.pole_radius);
    glPushMatrix();
    glTranslated(jx, jy, g_.pole_plane_z);
    glRotated(degrees(shape.angle[k]), 0.0, 0.0, 1.0);
    shapes_.cylinder_y(g_.pole_radius, shape.segment_length);
    glPopMatrix();
  }
}

// A tip mass is drawn as a steel ball of its mass, at least 1.8 times the
// pole's (exaggerated) radius so that a few grams still show; none: 0.
double ScenePainter::tip_radius(double tip_mass) const {
  if (!(tip_mass > 0.0)) return 0.0;
  constexpr double kSteelDensity = 7850.0;  // [kg/m^3]
  const double physical = std::cbrt(3.0 * tip_mass / (4.0 * std::numbers::pi * kSteelDensity));
  return std::max(1.8 * g_.pole_radius, physical);
}

void ScenePainter::tip_ball(double x_rel, const PoleShape& shape, double radius) {
  if (!(radius > 0.0)) return;
  shapes_.sphere(x_rel + shape.joint_x(shape.segments), g_.pivot_height + shape.joint_y(shape.segments),
                 g_.pole_plane_z, radius);
}

void ScenePainter::pivot(double x_rel) {
  const double face_z = 0.5 * g_.cart_depth;
  const double axle_length = g_.pole_plane_z - face_z;
  const bool tinted = glIsEnabled(GL_COLOR_MATERIAL) == GL_TRUE;
  if (tinted) colour(palette::kHub);
  shapes_.cylinder_z(x_rel, g_.pivot_height, face_z + 0.5 * axle_length, 0.35 * g_.pole_radius + 0.004,
                     axle_length);
  if (tinted) colour(palette::kPivot);
  shapes_.cylinder_z(x_rel, g_.pivot_height, g_.pole_plane_z, 1.9 * g_.pole_radius,
                     3.0 * g_.pole_radius);
  if (tinted) colour(palette::kPivotCentre);
  shapes_.sphere(x_rel, g_.pivot_height, g_.pole_plane_z + 1.5 * g_.pole_radius,
                 0.55 * g_.pole_radius);
}

}  // namespace cartpole
