#pragma once
// ScenePainter: draws the 3-D world into the current GL viewport.
// In: the rig geometry, a View (camera position along the rail [m], framing,
// aspect, ground motion blur [m]) and cart-pole poses. Out: GL draw calls.
//
// Positions are sent to GL relative to the camera's x (a floating origin),
// so a cart 1 km down the rail is drawn with full float precision.
//
// The sky and the ground are not drawn here: Backdrop (backdrop.h) computes
// them on the CPU and the renderer copies them under the scene.

#include "cartpole/render/camera.h"
#include <vector>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/pixel_rect.h"
#include "cartpole/render/scene.h"
#include "gl_shapes.h"
#include "pole_shape.h"

namespace cartpole {

struct View {
  double camera_x = 0.0;     // [m]
  double aspect = 1.0;       // viewport width / height
  CameraFraming framing;
  double ground_blur = 0.0;  // distance the ground moves on screen during one exposure [m]
  double frame_step = 0.0;   // trajectory time between frames [s]; the exposure is half of it
};

// How a cart-pole is drawn: solid (opaque, standard colours) or as a
// translucent ghost in one colour.
struct Appearance {
  bool ghost = false;
  Rgb colour;          // ghost colour (ignored when solid)
  float alpha = 0.42F; // ghost opacity
};

class ScenePainter {
 public:
  ScenePainter(const SceneGeometry& geometry, const ShapeLibrary& shapes);
  ScenePainter(const ScenePainter&) = delete;
  ScenePainter& operator=(const ScenePainter&) = delete;

  // Projection, lights and fog. Call first for each viewport, on top of the
  // viewport's Backdrop; then posts() and rail() before the cart-poles.
  void begin(const View& view);
  // The rail's supports every post_spacing metres, with their foot plates;
  // smeared by the ground's blur (translucent, wide) when it is fast.
  void posts(const View& view);
  // The rail, with tick marks on its front face.
  void rail(const View& view);
  // The cart at pose.x with its pole at pose.theta, of length pole_length
  // [m], bent by pose.bend; with tip_mass > 0 [kg] a ball at its tip.
  void cart_pole(const View& view, const RunPose& pose, double pole_length,
                 const Appearance& appearance, double tip_mass = 0.0);
  // A translucent pole at theta_ref [rad] on the cart at x [m] (skipped if NaN).
  void reference_pole(const View& view, double x, double theta_ref, double pole_length);
  // Boxes around every geometric edge drawn since begin() (x relative to the
  // camera) [m]: the rail with its ticks, each post with its foot, and each
  // cart-pole or pole. Outside them is only the Backdrop, which
  // multisampling does not change.
  [[nodiscard]] const std::vector<Box3>& edge_boxes() const { return edge_boxes_; }

 private:
  [[nodiscard]] double view_half_width(const View& view) const;
  void cart(double x_rel, double x_world, bool ghost);
  void pole(double x_rel, const PoleShape& shape);
  void tip_ball(double x_rel, const PoleShape& shape, double radius);
  [[nodiscard]] double tip_radius(double tip_mass) const;
  void pivot(double x_rel);
  template <typename Draw>
  void as_ghost(const Rgb& colour, float alpha, Draw draw);

  [[nodiscard]] Box3 cart_box(double x_rel) const;
  [[nodiscard]] Box3 pole_box(double x_rel, const PoleShape& shape, double tip_radius) const;

  SceneGeometry g_;
  const ShapeLibrary& shapes_;
  std::vector<Box3> edge_boxes_;
  double blur_ = 0.0;  // distance the current cart rolls during one exposure [m]
};

}  // namespace cartpole
