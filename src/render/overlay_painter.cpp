#include "overlay_painter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gl_headers.h"
#include "cartpole/base/number_format.h"
#include "palette.h"

namespace cartpole {

namespace {

constexpr const char* kMinus = "\xE2\x88\x92";  // U+2212, as wide as '+' in most fonts
constexpr const char* kDash = "\xE2\x80\x94";   // not logged

Rgba rgba(const Rgb& c, float a = 1.0F) { return {c.r, c.g, c.b, a}; }

std::string typographic_minus(std::string s) {
  if (!s.empty() && s[0] == '-') s.replace(0, 1, kMinus);
  return s;
}

}  // namespace

std::string format_signed(double value, int decimals, const char* unit) {
  if (!std::isfinite(value)) return kDash;
  return typographic_minus(format_printf("%+.*f", decimals, value)) + unit;
}

std::string format_degrees(double radians) {
  return format_signed(radians * 180.0 / std::numbers::pi, 1, "\xC2\xB0");
}

void OverlayPainter::begin(int width, int height) {
  width_ = width;
  height_ = height;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void OverlayPainter::rounded_rect(float x, float y, float w, float h, float radius,
                                  const Rgba& c) {
  // The outline is drawn single-sampled (the renderer multisamples only the
  // scene's edges), so it carries its own antialiasing: a fan of full
  // opacity to half a pixel inside the edge, and a one-pixel ring fading to
  // transparent half a pixel outside it, the coverage of a pixel the edge
  // crosses.
  constexpr float kFringe = 0.5F;  // [px]
  radius = std::min({radius, 0.5F * w, 0.5F * h});
  const float cx[4] = {x + w - radius, x + radius, x + radius, x + w - radius};
  const float cy[4] = {y + radius, y + radius, y + h - radius, y + h - radius};
  constexpr int kSteps = 6;
  constexpr int kPoints = 4 * (kSteps + 1);
  float nx[kPoints], ny[kPoints], px[kPoints], py[kPoints];
  for (int corner = 0, n = 0; corner < 4; ++corner) {
    for (int i = 0; i <= kSteps; ++i, ++n) {
      // Corners in screen order top-right, top-left, bottom-left, bottom-right.
      const double a = (corner * 90.0 + 90.0 * i / kSteps) * std::numbers::pi / 180.0;
      nx[n] = static_cast<float>(std::cos(a));
      ny[n] = -static_cast<float>(std::sin(a));
      px[n] = cx[corner] + radius * nx[n];
      py[n] = cy[corner] + radius * ny[n];
    }
  }
  glBegin(GL_TRIANGLE_FAN);
  glColor4f(c.r, c.g, c.b, c.a);
  glVertex2f(x + 0.5F * w, y + 0.5F * h);
  for (int n = 0; n <= kPoints; ++n) {
    const int k = n % kPoints;
    glVertex2f(px[k] - kFringe * nx[k], py[k] - kFringe * ny[k]);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int n = 0; n <= kPoints; ++n) {
    const int k = n % kPoints;
    glColor4f(c.r, c.g, c.b, c.a);
    glVertex2f(px[k] - kFringe * nx[k], py[k] - kFringe * ny[k]);
    glColor4f(c.r, c.g, c.b, 0.0F);
    glVertex2f(px[k] + kFringe * nx[k], py[k] + kFringe * ny[k]);
  }
  glEnd();
}

void OverlayPainter::swatch(float x, float baseline, float size, const Rgb& c, float alpha) {
  const float side = 0.72F * size;
  rounded_rect(x, baseline - side, side, side, 0.2F * side, rgba(c, alpha));
}

void OverlayPainter::line(float x0, float y0, float x1, float y1, float thickness,
                          const Rgb& c) {
  glColor4f(c.r, c.g, c.b, 1.0F);
  glBegin(GL_QUADS);
  if (x0 == x1) {
    glVertex2f(x0 - 0.5F * thickness, y0);
    glVertex2f(x0 - 0.5F * thickness, y1);
    glVertex2f(x0 + 0.5F * thickness, y1);
    glVertex2f(x0 + 0.5F * thickness, y0);
  } else {
    glVertex2f(x0, y0 - 0.5F * thickness);
    glVertex2f(x0, y0 + 0.5F * thickness);
    glVertex2f(x1, y1 + 0.5F * thickness);
    glVertex2f(x1, y1 - 0.5F * thickness);
  }
  glEnd();
}

void OverlayPainter::info_panel(const RunStyle& style, const RunPose& pose, double t,
                                float s) {
  struct Row {
    std::string label;
    std::string value;
    bool reference_swatch = false;
  };
  const double x_abs = std::fabs(pose.x);
  const double v_abs = std::fabs(pose.x_dot);
  const std::vector<Row> rows = {
      {"t", format_printf("%.3f s", t)},
      {"\xCE\xB8", format_degrees(pose.theta)},
      {"\xCE\xB8 ref", format_degrees(pose.theta_ref), true},
      {"u", format_signed(pose.u, 1, " N")},
      {"x", style.has_cart_position ? format_signed(pose.x, x_abs < 100.0 ? 3 : 1, " m")
                                    : "not modelled"},
      {"v", style.has_cart_position ? format_signed(pose.x_dot, v_abs < 100.0 ? 2 : 1, " m/s")
                                    : "not modelled"},
  };
  const float margin = std::round(0.8F * s);
  const float pad = std::round(0.75F * s);
  const float line = std::round(1.42F * s);
  const float title_size = 1.08F * s;
  const std::string separator = "  \xC2\xB7  ";

  const float label_width = text_.width("\xCE\xB8 ref", s) + 1.6F * s;
  const float value_width = text_.width("+0000.000 m/s", s);
  float width = label_width + value_width;
  const float title_width = text_.width(style.title, title_size) +
                            (style.subtitle.empty() ? 0.0F
                                                    : text_.width(separator + style.subtitle, s));
  width = std::max(width, title_width);
  const std::string ended = format_printf("run ended at %.3f s", style.t_end) +
                            (style.end_note.empty() ? "" : " (" + style.end_note + ")");
  if (pose.ended) width = std::max(width, text_.width(ended, s));
  const float rows_height = line * static_cast<float>(rows.size() + (pose.ended ? 1 : 0));
  const float height = pad + line * 1.15F + rows_height + pad - 0.4F * s;

  rounded_rect(margin, margin, width + 2.0F * pad, height, 0.5F * s,
               rgba(palette::kPanel, palette::kPanelAlpha));
  float x = margin + pad;
  float baseline = margin + pad + text_.cap_height(title_size);
  x += text_.draw(style.title, x, baseline, title_size, rgba(palette::kText));
  if (!style.subtitle.empty()) {
    text_.draw(separator + style.subtitle, x, baseline, s, rgba(palette::kMutedText));
  }
  baseline += line * 1.15F;
  for (const Row& row : rows) {
    const float left = margin + pad;
    float label_x = left;
    if (row.reference_swatch) {
      swatch(left, baseline, s, palette::kReference, 0.75F);
      label_x += 0.95F * s;
    }
    text_.draw(row.label, label_x, baseline, s, rgba(palette::kMutedText));
    const float w = text_.width(row.value, s);
    text_.draw(row.value, left + width - w, baseline, s, rgba(palette::kText));
    baseline += line;
  }
  if (pose.ended) text_.draw(ended, margin + pad, baseline, s, rgba(palette::kWarning));
}

void OverlayPainter::legend(const std::vector<RunStyle>& runs, const std::vector<RunPose>& poses,
                            float s) {
  const float margin = std::round(0.8F * s);
  const float pad = std::round(0.75F * s);
  const float line = std::round(1.42F * s);
  const std::string separator = " \xC2\xB7 ";
  std::vector<std::string> labels;
  float label_width = text_.width("reference \xCE\xB8 ref", s);
  for (const RunStyle& r : runs) {
    labels.push_back(r.subtitle.empty() ? r.title : r.title + separator + r.subtitle);
    label_width = std::max(label_width, text_.width(labels.back(), s));
  }
  const float value_width = text_.width("\xCE\xB8 +000.0\xC2\xB0", s);
  const float swatch_width = 1.1F * s;
  const float width = swatch_width + label_width + 1.2F * s + value_width;
  const float height = pad * 2.0F + line * static_cast<float>(runs.size() + 1) - 0.4F * s;
  const float left = static_cast<float>(width_) - margin - width - 2.0F * pad;
  rounded_rect(left, margin, width + 2.0F * pad, height, 0.5F * s,
               rgba(palette::kPanel, palette::kPanelAlpha));
  float baseline = margin + pad + text_.cap_height(s);
  const float x = left + pad;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    swatch(x, baseline, s, runs[i].colour, i == 0 ? 1.0F : 0.75F);
    text_.draw(labels[i], x + swatch_width, baseline, s, rgba(palette::kText));
    const std::string value = "\xCE\xB8 " + format_degrees(poses[i].theta);
    const float w = text_.width(value, s);
    text_.draw(value, x + width - w, baseline, s,
               rgba(poses[i].ended ? palette::kWarning : palette::kText));
    baseline += line;
  }
  swatch(x, baseline, s, palette::kReference, 0.75F);
  text_.draw("reference \xCE\xB8 ref", x + swatch_width, baseline, s, rgba(palette::kMutedText));
}

void OverlayPainter::travel_bar(const std::vector<RunStyle>& runs,
                                const std::vector<RunPose>& poses, double view_x0,
                                double view_x1, float s) {
  double lo = runs.front().x_min;
  double hi = runs.front().x_max;
  for (const RunStyle& r : runs) {
    lo = std::min(lo, r.x_min);
    hi = std::max(hi, r.x_max);
  }
  if (!(hi - lo > view_x1 - view_x0)) return;  // everything fits the view: no bar

  const std::string left_label = format_signed(lo, 0, " m");
  const std::string right_label = format_signed(hi, 0, " m");
  const float margin = std::round(0.8F * s);
  const float pad = std::round(0.6F * s);
  const float height = 1.9F * s;
  const float top = static_cast<float>(height_) - margin - height;
  const float panel_width = static_cast<float>(width_) - 2.0F * margin;
  rounded_rect(margin, top, panel_width, height, 0.5F * height,
               rgba(palette::kPanel, palette::kPanelAlpha));
  const float baseline = top + 0.5F * height + 0.5F * text_.cap_height(0.85F * s);
  text_.draw(left_label, margin + pad, baseline, 0.85F * s, rgba(palette::kMutedText));
  const float rw = text_.width(right_label, 0.85F * s);
  text_.draw(right_label, margin + panel_width - pad - rw, baseline, 0.85F * s,
             rgba(palette::kMutedText));

  const float bar_x0 = margin + pad + text_.width(left_label, 0.85F * s) + s;
  const float bar_x1 = margin + panel_width - pad - rw - s;
  const float bar_y = top + 0.5F * height;
  const auto to_px = [&](double x) {
    return bar_x0 + static_cast<float>((x - lo) / (hi - lo)) * (bar_x1 - bar_x0);
  };
  // The span the camera sees, then the rail, then one marker per run.
  const float v0 = std::clamp(to_px(view_x0), bar_x0, bar_x1);
  const float v1 = std::clamp(to_px(view_x1), bar_x0, bar_x1);
  rounded_rect(v0 - 2.0F, bar_y - 0.45F * s, std::max(4.0F, v1 - v0 + 4.0F), 0.9F * s, 3.0F,
               rgba(palette::kReference, 0.25F));
  rounded_rect(bar_x0, bar_y - 1.5F, bar_x1 - bar_x0, 3.0F, 1.5F, rgba(palette::kMutedText, 0.8F));
  for (std::size_t i = runs.size(); i-- > 0;) {
    const float px = std::clamp(to_px(poses[i].x), bar_x0, bar_x1);
    const float r = 0.32F * s;
    rounded_rect(px - r, bar_y - r, 2.0F * r, 2.0F * r, r, rgba(runs[i].colour));
  }
}

void OverlayPainter::corner_note(const std::string& note, float s) {
  // Above the travel bar's place (kept free whether or not the bar shows),
  // wrapped at ", " into as many lines as the viewport's width needs.
  const float size = std::max(kMinNoteTextPx, 0.8F * s);
  const float margin = std::round(0.8F * s);
  const float pad = std::round(0.5F * s);
  const float room = static_cast<float>(width_) - 2.0F * margin - 2.0F * pad;
  std::vector<std::string> lines(1);
  std::size_t from = 0;
  while (from < note.size()) {
    const std::size_t comma = note.find(", ", from);
    const std::string item = note.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    from = comma == std::string::npos ? note.size() : comma + 2;
    const std::string joined = lines.back().empty() ? item : lines.back() + ", " + item;
    if (lines.back().empty() || text_.width(joined, size) <= room) {
      lines.back() = joined;
    } else {
      lines.push_back(item);
    }
  }
  float widest = 0.0F;
  for (const std::string& l : lines) widest = std::max(widest, text_.width(l, size));
  const float line_height = 1.5F * text_.cap_height(size);
  const float height = text_.cap_height(size) + line_height * static_cast<float>(lines.size() - 1) + 2.0F * pad;
  const float top = static_cast<float>(height_) - 2.0F * margin - 1.9F * s - height;
  rounded_rect(margin, top, std::min(widest, room) + 2.0F * pad, height, 0.3F * std::min(height, 2.0F * s),
               rgba(palette::kPanel, palette::kPanelAlpha));
  float baseline = top + pad + text_.cap_height(size);
  for (const std::string& l : lines) {
    text_.draw(l, margin + pad, baseline, size, rgba(palette::kMutedText));
    baseline += line_height;
  }
}

}  // namespace cartpole
