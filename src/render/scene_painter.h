#pragma once
// ScenePainter: draws the 3-D world into the current GL viewport.
// In: the rig geometry, a View (camera position along the rail [m], framing,
// aspect, ground motion blur [m]) and cart-pole poses. Out: GL draw calls.
//
// Positions are sent to GL relative to the camera's x (a floating origin),
// so a cart 1 km down the rail is drawn with full float precision.
//
// Ground motion: the ground carries a 1 m tile pattern and 5 m bands that
// pass under a following camera. When the camera moves more than a pattern
// period during one exposure (the paper's cart reaches ~150 m/s), a still
// frame of the pattern would alias (it can even seem to move backwards), so
// each pattern fades by its exposure blur, as a box filter over the
// exposure would: contrast * clamp(1 - blur / period, 0, 1).
//
// The ground is one pass with one texture (on llvmpipe every pass over half
// the frame, and every texture sampled there, costs ~1 ms at 640x480): the
// texture environment mixes the tile texture with its mean colour by the
// tile blur and darkens the dark bands, drawn as strips with their own
// constants. That equals the former three passes (texture, mean colour
// blended over it, black bands blended over that), fog included, since
// the fog is linear in the colour.

#include "cartpole/render/camera.h"
#include <vector>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/pixel_rect.h"
#include "cartpole/render/scene.h"
#include "gl_shapes.h"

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
  ~ScenePainter();
  ScenePainter(const ScenePainter&) = delete;
  ScenePainter& operator=(const ScenePainter&) = delete;

  // Sky, projection, lights, ground and rail. Call first for each viewport.
  void begin(const View& view);
  // The cart at pose.x with its pole at pose.theta, of length pole_length [m].
  void cart_pole(const View& view, const RunPose& pose, double pole_length,
                 const Appearance& appearance);
  // A translucent pole at theta_ref [rad] on the cart at x [m] (skipped if NaN).
  void reference_pole(const View& view, double x, double theta_ref, double pole_length);
  // Boxes around every geometric edge drawn since begin() (x relative to the
  // camera) [m]: the rail with its ticks, each post with its foot, and each
  // cart-pole or pole. Outside them are only the sky, the
  // ground (its tiles come from a mipmapped texture) and the ground's band
  // boundaries, a 7% shade step: multisampling changes nothing else.
  [[nodiscard]] const std::vector<Box3>& edge_boxes() const { return edge_boxes_; }

 private:
  void sky();
  void ground(const View& view);
  void rail(const View& view);
  void cart(double x_rel, double x_world, bool ghost);
  void pole(double x_rel, double theta, double pole_length);
  void pivot(double x_rel);
  template <typename Draw>
  void as_ghost(const Rgb& colour, float alpha, Draw draw);

  [[nodiscard]] Box3 cart_box(double x_rel) const;
  [[nodiscard]] Box3 pole_box(double x_rel, double theta, double pole_length) const;

  SceneGeometry g_;
  const ShapeLibrary& shapes_;
  std::vector<Box3> edge_boxes_;
  unsigned ground_texture_ = 0;
  float ground_mean_[3] = {0.0F, 0.0F, 0.0F};  // average colour of the ground texture
  double blur_ = 0.0;  // distance the current cart rolls during one exposure [m]
};

}  // namespace cartpole
