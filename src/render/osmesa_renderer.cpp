// OsmesaRenderer: the Renderer on OSMesa. Per frame:
//   1. each viewport's Backdrop (sky and ground, computed on the CPU) into
//      one RGBA image, copied into the picture;
//   2. for each viewport (one in the overlay layout, one tile per run
//      otherwise) the scene single-sampled on top: the rail, the solid
//      cart-pole, the track's ends (rig_painter.h, from the solid run's
//      rig), translucent ghosts (other runs, the reference pole),
//      noting the pixel rectangles that hold geometric edges (the rail, each
//      post, each cart-pole: ScenePainter::edge_boxes projected);
//   3. with MSAA, those rectangles again, multisampled: the backdrop under
//      all of them in one draw (which also resets their depth), the posts
//      inside each (made disjoint: a fast post is translucent), the rest of
//      the scene once, scissored to their bounding box, then each rectangle
//      resolved over the same pixels of the picture (the rest of the box is
//      never resolved);
//   4. the 2-D overlay on the picture (it antialiases its own edges), and
//      the options note once over the whole frame;
// then the picture is read back. Inside the rectangles the frame is the
// full-frame multisampled one; outside them multisampling changes nothing
// (tests/test_render_edges.cpp). Over the whole frame it cost about half of
// a 720p frame's CPU time on llvmpipe (clearing, writing and resolving 4
// samples per pixel); the rectangles are ~12% of a paper video frame
// (docs/performance.md). The scene was once drawn again for each
// rectangle and resolved before the next was drawn (drawing each, then
// resolving all, left seams on Mesa 22.3); drawn once over all of them it
// shows none (RenderedFrames in tests/test_render_edges.cpp) and costs
// 0.5 ms less a 720p frame.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <span>
#include <stdexcept>

#include "cartpole/render/camera.h"
#include "cartpole/render/offscreen_target.h"
#include "cartpole/render/osmesa_context.h"
#include "cartpole/render/pixel_rect.h"
#include "cartpole/render/renderer.h"
#include "backdrop.h"
#include "osmesa_renderer.h"
#include "gl_headers.h"
#include "gl_shapes.h"
#include "gl_text.h"
#include "overlay_painter.h"
#include "palette.h"
#include "rig_painter.h"
#include "scene_painter.h"

namespace cartpole {

namespace {

using Viewport = PixelRect;

// Tiles in a near-square grid, filled row by row from the top left.
std::vector<Viewport> tile_viewports(int width, int height, std::size_t count) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const int rows = static_cast<int>((count + static_cast<std::size_t>(cols) - 1) /
                                    static_cast<std::size_t>(cols));
  std::vector<Viewport> out;
  for (std::size_t i = 0; i < count; ++i) {
    const int c = static_cast<int>(i) % cols;
    const int r = static_cast<int>(i) / cols;
    const int x0 = c * width / cols, x1 = (c + 1) * width / cols;
    const int top = r * height / rows, bottom = (r + 1) * height / rows;
    out.push_back({x0, height - bottom, x1 - x0, bottom - top});
  }
  return out;
}

float text_size_for(int viewport_height) {
  return std::clamp(std::round(static_cast<float>(viewport_height) / 34.0F), 10.0F, 30.0F);
}

class OsmesaRenderer final : public Renderer {
 public:
  explicit OsmesaRenderer(const SceneSetup& setup)
      : setup_(setup),
        max_pole_(max_pole_length(setup)),
        geometry_(make_scene_geometry(max_pole_)),
        context_(setup.width, setup.height),
        target_(setup.width, setup.height, setup.msaa_samples),
        scene_(geometry_, shapes_),
        rig_(geometry_, shapes_),
        overlay_(text_),
        edge_rects_(setup.runs.size()) {
    if (setup.runs.empty()) throw std::invalid_argument("SceneSetup has no runs");
    overlay_all_ = setup_.layout == Layout::kOverlay || setup_.runs.size() == 1;
    if (overlay_all_) {
      viewports_.assign(1, {0, 0, setup_.width, setup_.height});
    } else {
      viewports_ = tile_viewports(setup_.width, setup_.height, setup_.runs.size());
    }
    for (const Viewport& vp : viewports_) {
      const double aspect = static_cast<double>(vp.width) / vp.height;
      backdrops_.emplace_back(geometry_, frame_camera(geometry_, max_pole_, aspect), vp.width,
                              vp.height, vp.y);
    }
    // Grid cells without a tile keep the horizon colour.
    backdrop_rgba_.resize(static_cast<std::size_t>(setup_.width) * setup_.height * 4);
    const unsigned char horizon[4] = {unorm8(palette::kHorizon.r), unorm8(palette::kHorizon.g),
                                      unorm8(palette::kHorizon.b), 255};
    for (std::size_t i = 0; i < backdrop_rgba_.size(); ++i) backdrop_rgba_[i] = horizon[i % 4];
  }

  // GL objects are deleted in the context that made them: make it current
  // before the members go (another renderer's context may be current).
  ~OsmesaRenderer() override {
    try {
      context_.make_current();
    } catch (const std::exception&) {
      // Nothing to do: the context goes anyway.
    }
  }
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  const Image& render(const FrameState& frame) override {
    if (frame.poses.size() != setup_.runs.size()) {
      throw std::invalid_argument("FrameState has " + std::to_string(frame.poses.size()) +
                                  " poses for " + std::to_string(setup_.runs.size()) + " runs");
    }
    context_.make_current();
    target_.bind();
    clear_depth();
    const std::size_t row_stride = static_cast<std::size_t>(setup_.width) * 4;
    for (std::size_t i = 0; i < viewports_.size(); ++i) {
      const Viewport& vp = viewports_[i];
      const View view = view_of(vp, frame.poses[i], frame);
      unsigned char* origin = backdrop_rgba_.data() + static_cast<std::size_t>(vp.y) * row_stride +
                              static_cast<std::size_t>(vp.x) * 4;
      backdrops_[i].paint(view.camera_x, view.ground_blur, origin, row_stride);
    }
    target_.copy_backdrop(backdrop_rgba_.data());
    for (std::size_t i = 0; i < viewports_.size(); ++i) {
      edge_rects_[i].clear();
      draw_scene(viewports_[i], std::span(&viewports_[i], 1), frame, i, &edge_rects_[i]);
    }
    if (target_.samples() > 0) {
      target_.bind_multisampled();
      for (std::size_t i = 0; i < viewports_.size(); ++i) {
        const std::vector<PixelRect> rects = merge_rects(edge_rects_[i]);
        if (rects.empty()) continue;
        target_.draw_backdrop(rects);
        // The posts are drawn once in each of these: translucent, they must
        // not overlap.
        draw_scene(viewports_[i], disjoint(rects), frame, i, nullptr);
        for (const PixelRect& rect : rects) target_.resolve(rect);
        target_.bind_multisampled();
      }
      target_.bind();
    }
    for (std::size_t i = 0; i < viewports_.size(); ++i) {
      draw_overlay(viewports_[i], frame, i);
    }
    if (!overlay_all_) draw_separators(viewports_);
    draw_note();
    target_.read_rgb(image_);
    return image_;
  }

 private:
  static double max_pole_length(const SceneSetup& setup) {
    double m = 0.0;
    for (const RunStyle& r : setup.runs) m = std::max(m, r.pole_length);
    return m;
  }

  static unsigned char unorm8(float value) {
    return static_cast<unsigned char>(std::lround(std::clamp(value, 0.0F, 1.0F) * 255.0F));
  }

  // Clears depth and stencil of the picture (the colour comes from the
  // backdrop; a multisampled rectangle's depth is reset by its backdrop quad).
  static void clear_depth() {
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  View view_of(const Viewport& vp, const RunPose& pose, const FrameState& frame) const {
    View view;
    view.aspect = static_cast<double>(vp.width) / vp.height;
    view.framing = frame_camera(geometry_, max_pole_, view.aspect);
    const bool follow = setup_.camera == CameraMode::kFollow;
    view.camera_x = follow ? pose.x : setup_.fixed_camera_x;
    // 180-degree shutter: the exposure is half the frame interval.
    view.frame_step = frame.frame_step;
    view.ground_blur = follow ? 0.5 * std::fabs(pose.x_dot) * frame.frame_step : 0.0;
    return view;
  }

  // The 3-D scene of run `primary` (and, in the overlay layout, every other run
  // as a ghost) in viewport `vp`, drawn within `clips`: the posts once in
  // each (a fast post is a translucent smear as wide as the ground moves in
  // an exposure: drawn 4x multisampled over the rectangles' whole bounding
  // box it cost ~2.6 ms of a 720p compare frame), the rest once within
  // their bounding box. With `edges`, also appends the pixel rectangles
  // that hold its geometric edges.
  void draw_scene(const Viewport& vp, std::span<const PixelRect> clips, const FrameState& frame,
                  std::size_t primary, std::vector<PixelRect>* edges) {
    // No depth clear here: the caller cleared, and tiles do not overlap.
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);

    const RunPose& pose = frame.poses[primary];
    const View view = view_of(vp, pose, frame);
    scene_.begin(view);
    std::array<double, 16> projection{}, modelview{};
    if (edges != nullptr) {
      glGetDoublev(GL_PROJECTION_MATRIX, projection.data());
      glGetDoublev(GL_MODELVIEW_MATRIX, modelview.data());
    }
    PixelRect all = clips.front();
    for (const PixelRect& clip : clips) {
      glScissor(clip.x, clip.y, clip.width, clip.height);
      scene_.posts(view);
      all = bounding(all, clip);
    }
    glScissor(all.x, all.y, all.width, all.height);
    scene_.rail(view);
    const RunStyle& style = setup_.runs[primary];
    rig_.track_ends(view, style.rig, frame.t);
    scene_.cart_pole(view, pose, style.pole_length, Appearance{}, style.rig.tip_mass);
    if (overlay_all_) {
      for (std::size_t i = 0; i < frame.poses.size(); ++i) {
        if (i == primary) continue;
        Appearance ghost;
        ghost.ghost = true;
        ghost.colour = setup_.runs[i].colour;
        ghost.alpha = 0.45F;
        scene_.cart_pole(view, frame.poses[i], setup_.runs[i].pole_length, ghost, setup_.runs[i].rig.tip_mass);
      }
    }
    scene_.reference_pole(view, pose.x, pose.theta_ref, setup_.runs[primary].pole_length);
    if (edges != nullptr) {
      for (const std::vector<Box3>* boxes : {&scene_.edge_boxes(), &rig_.edge_boxes()}) {
        for (const Box3& box : *boxes) edges->push_back(project_box(box, projection, modelview, vp, 1));
      }
    }
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
  }

  void draw_overlay(const Viewport& vp, const FrameState& frame, std::size_t primary) {
    glViewport(vp.x, vp.y, vp.width, vp.height);
    glScissor(vp.x, vp.y, vp.width, vp.height);
    glEnable(GL_SCISSOR_TEST);
    const RunPose& pose = frame.poses[primary];
    const View view = view_of(vp, pose, frame);
    const float s = text_size_for(vp.height);
    overlay_.begin(vp.width, vp.height);
    overlay_.info_panel(setup_.runs[primary], pose, frame.t, s);
    std::vector<RunStyle> bar_runs{setup_.runs[primary]};
    std::vector<RunPose> bar_poses{pose};
    if (overlay_all_ && setup_.runs.size() > 1) {
      overlay_.legend(setup_.runs, frame.poses, s);
      bar_runs = setup_.runs;
      bar_poses = frame.poses;
    }
    const double half_width = view.framing.half_height * view.aspect;
    overlay_.travel_bar(bar_runs, bar_poses, view.camera_x - half_width,
                        view.camera_x + half_width, s);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
  }

  // The options note, once per frame over the whole frame (in the tiles
  // layout over the bottom-left tile, above its travel bar), sized to it.
  void draw_note() {
    if (setup_.options_note.empty()) return;
    glViewport(0, 0, setup_.width, setup_.height);
    overlay_.begin(setup_.width, setup_.height);
    const float s = text_size_for(overlay_all_ ? setup_.height : viewports_.back().height);
    overlay_.corner_note(setup_.options_note, s);
    glDisable(GL_BLEND);
  }

  void draw_separators(const std::vector<Viewport>& tiles) {
    glViewport(0, 0, setup_.width, setup_.height);
    overlay_.begin(setup_.width, setup_.height);
    const float thickness = std::max(2.0F, static_cast<float>(setup_.height) / 360.0F);
    for (const Viewport& t : tiles) {
      const auto x1 = static_cast<float>(t.x + t.width);
      const auto top = static_cast<float>(setup_.height - t.y - t.height);
      const auto bottom = static_cast<float>(setup_.height - t.y);
      if (t.x + t.width < setup_.width) overlay_.line(x1, top, x1, bottom, thickness, palette::kTileSeparator);
      if (t.y > 0) overlay_.line(static_cast<float>(t.x), bottom, x1, bottom, thickness, palette::kTileSeparator);
    }
    glDisable(GL_BLEND);
  }

  SceneSetup setup_;
  double max_pole_;
  SceneGeometry geometry_;
  // GL objects below need the context: declared after it, destroyed before it.
  OsmesaContext context_;
  OffscreenTarget target_;
  ShapeLibrary shapes_;
  TextRenderer text_;
  ScenePainter scene_;
  RigPainter rig_;
  OverlayPainter overlay_;
  bool overlay_all_ = false;             // one viewport, every other run a ghost in it
  std::vector<Viewport> viewports_;
  std::vector<Backdrop> backdrops_;      // one per viewport
  std::vector<unsigned char> backdrop_rgba_;  // the whole frame's backdrop, rows bottom-up
  std::vector<std::vector<PixelRect>> edge_rects_;  // per viewport, reused from frame to frame
  Image image_;
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer_linked(const SceneSetup& setup) {
  return std::make_unique<OsmesaRenderer>(setup);
}

}  // namespace cartpole
