#pragma once
// RigPainter: the track's ends, drawn into the current GL viewport after
// ScenePainter::begin (the same projection, lights and floating origin).
// In: the rig (rig.h), a View, the frame's time. Out: GL draw calls and the
// boxes around the edges it drew (for the renderer's multisampling).
//
// Where a cart's trim touches the stop its centre is at +-half_length, the
// limit of the cart's joint (docs/truth.md, End stops). With bumpers each
// end has a rubber pad at that face and a safety-yellow bracket behind it;
// the pad and the bracket flash (kImpactFlash) at an impact and fade over
// kImpactFlashTime. Without bumpers (track.end_stop = "stop", the run ends
// at the limit) each end is a thin red plate at that face.

#include <vector>

#include "cartpole/render/camera.h"
#include "cartpole/render/pixel_rect.h"
#include "cartpole/render/rig.h"
#include "gl_shapes.h"
#include "scene_painter.h"

namespace cartpole {

// How long an impact's flash lasts, trajectory time [s], at least
// kImpactFlashFrames frames so that fast playback still shows it.
inline constexpr double kImpactFlashTime = 0.25;
inline constexpr double kImpactFlashFrames = 6.0;

class RigPainter {
 public:
  RigPainter(const SceneGeometry& geometry, const ShapeLibrary& shapes);

  // Both ends of the track of `rig` (nothing for an endless track), lit by
  // the impacts before time t [s].
  void track_ends(const View& view, const RigLook& rig, double t);
  // Boxes around what the last track_ends drew (x relative to the camera) [m].
  [[nodiscard]] const std::vector<Box3>& edge_boxes() const { return edge_boxes_; }

  // The x of the face a cart touches at the end on `side` (+1 or -1) [m].
  [[nodiscard]] double stop_face(double half_length, int side) const;

 private:
  SceneGeometry g_;
  const ShapeLibrary& shapes_;
  std::vector<Box3> edge_boxes_;
};

}  // namespace cartpole
