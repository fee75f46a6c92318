#pragma once
// OverlayPainter: the 2-D layer over a viewport. In: viewport size [px],
// run styles and poses. Out: GL draw calls in pixel coordinates (origin
// top-left): an info panel (label, t, theta, theta_ref, u, x, v; angles in
// degrees), a legend for overlaid runs, and a travel bar when the cart goes
// further than the view is wide.

#include <string>
#include <vector>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/scene.h"
#include "gl_text.h"

namespace cartpole {

// The smallest size of the options note's text [px].
inline constexpr float kMinNoteTextPx = 12.0F;

class OverlayPainter {
 public:
  explicit OverlayPainter(TextRenderer& text) : text_(text) {}

  // Sets a pixel-space projection for a viewport of width x height [px].
  void begin(int width, int height);
  // Panel in the top-left corner; `text_size` [px].
  void info_panel(const RunStyle& style, const RunPose& pose, double t, float text_size);
  // Panel in the top-right corner listing every run (overlay layout).
  void legend(const std::vector<RunStyle>& runs, const std::vector<RunPose>& poses,
              float text_size);
  // Bar along the bottom: travel range of the runs, their positions, and
  // the span the camera shows ([view_x0, view_x1] m).
  void travel_bar(const std::vector<RunStyle>& runs, const std::vector<RunPose>& poses,
                  double view_x0, double view_x1, float text_size);
  // Muted text in the bottom-left corner, above the travel bar, wrapped at
  // ", " to the viewport's width; 0.8 text_size, at least kMinNoteTextPx.
  void corner_note(const std::string& text, float text_size);
  // A line of `thickness` px (tile separators).
  void line(float x0, float y0, float x1, float y1, float thickness, const Rgb& colour);

 private:
  void rounded_rect(float x, float y, float w, float h, float radius, const Rgba& colour);
  void swatch(float x, float baseline, float size, const Rgb& colour, float alpha);

  TextRenderer& text_;
  int width_ = 0;
  int height_ = 0;
};

// Formatting used by the panel, e.g. "+12.3°", "−4.20 N", "—" for NaN.
[[nodiscard]] std::string format_degrees(double radians);
[[nodiscard]] std::string format_signed(double value, int decimals, const char* unit);

}  // namespace cartpole
