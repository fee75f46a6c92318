#pragma once
// What a Renderer draws. SceneSetup is fixed for a whole render (sizes,
// layout, camera, one RunStyle per run); FrameState is what changes per frame
// (the time and one RunPose per run, in the same order as SceneSetup::runs).

#include <string>
#include <vector>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/render_options.h"
#include "cartpole/render/rig.h"

namespace cartpole {

// The farthest a cart or the camera may be from the rail's origin to be
// drawn [m]: a double places it to 0.12 um there (to 2 m at 1e16 m), and
// positions beyond make no picture but a frozen or jumping one.
inline constexpr double kMaxDrawableX = 1e9;

struct Rgb {
  float r = 0.0F, g = 0.0F, b = 0.0F;  // linear 0..1
};

struct RunStyle {
  std::string title;     // first label line, e.g. the controller name
  std::string subtitle;  // second label part, e.g. the plant name
  double pole_length = 0.5;  // full pole length 2l [m]
  Rgb colour;             // ghost / legend colour in the overlay layout
  bool has_cart_position = true;  // false: the plant has no x (drawn at rest at x = 0)
  double x_min = 0.0;     // cart travel within the render window [m]
  double x_max = 0.0;
  double t_end = 0.0;     // time of the run's last logged row [s]
  std::string end_note;   // why it ended, e.g. "diverged" (shown once the run has ended)
  RigLook rig;            // track ends, impacts, tip mass (its track is drawn in its own view)
};

struct SceneSetup {
  int width = 1280;      // [px]
  int height = 720;      // [px]
  int msaa_samples = 4;  // 0 = none
  Layout layout = Layout::kOverlay;
  CameraMode camera = CameraMode::kFollow;
  double fixed_camera_x = 0.0;  // [m], for CameraMode::kFixed
  std::vector<RunStyle> runs;   // at least one; runs[0] is the solid one in kOverlay
  // A note in the frame's bottom-left corner, once per frame whatever the
  // layout, naming the run's non-default truth, actuator, sensor and track
  // options ("truth.cart_coulomb = 1 N, ..."); empty: none.
  std::string options_note;
};

struct FrameState {
  double t = 0.0;           // trajectory time shown [s]
  double frame_step = 0.0;  // trajectory time between frames [s], sets the ground's motion blur
  std::vector<RunPose> poses;  // one per SceneSetup::runs
};

// Colour of run i in overlay/legend: i = 0 is the solid pole's orange, the
// others cycle through a palette that avoids it and the reference's blue.
[[nodiscard]] Rgb run_colour(std::size_t index);

}  // namespace cartpole
