#include "cartpole/render/pixel_rect.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace cartpole {

namespace {

long long area(const PixelRect& r) {
  return r.empty() ? 0 : static_cast<long long>(r.width) * r.height;
}

}  // namespace

PixelRect intersection(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width);
  const int y1 = std::min(a.y + a.height, b.y + b.height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {x0, y0, x1 - x0, y1 - y0};
}

PixelRect bounding(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width);
  const int y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}

Box3 bounding(const Box3& a, const Box3& b) {
  Box3 out;
  for (std::size_t k = 0; k < 3; ++k) {
    out.lo[k] = std::min(a.lo[k], b.lo[k]);
    out.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return out;
}

PixelRect project_box(const Box3& box, const std::array<double, 16>& projection,
                      const std::array<double, 16>& modelview, const PixelRect& viewport, int pad) {
  // clip = P * M * (x, y, z, 1); column-major: element (row r, column c) is m[4c + r].
  std::array<double, 16> pm{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += projection[4 * k + r] * modelview[4 * c + k];
      pm[4 * c + r] = sum;
    }
  }
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (int corner = 0; corner < 8; ++corner) {
    const double p[3] = {(corner & 1) != 0 ? box.hi[0] : box.lo[0],
                         (corner & 2) != 0 ? box.hi[1] : box.lo[1],
                         (corner & 4) != 0 ? box.hi[2] : box.lo[2]};
    double clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = pm[r] * p[0] + pm[4 + r] * p[1] + pm[8 + r] * p[2] + pm[12 + r];
    if (!(clip[3] > 0.0)) return viewport;
    // Window coordinates of GL: (ndc + 1) / 2 * size + origin.
    const double wx = viewport.x + 0.5 * (clip[0] / clip[3] + 1.0) * viewport.width;
    const double wy = viewport.y + 0.5 * (clip[1] / clip[3] + 1.0) * viewport.height;
    x_min = std::min(x_min, wx);
    x_max = std::max(x_max, wx);
    y_min = std::min(y_min, wy);
    y_max = std::max(y_max, wy);
  }
  // Keep far-off corners from overflowing int before the clip.
  const auto clamp_to = [](double v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
  };
  const int lo_x = viewport.x - pad - 1, hi_x = viewport.x + viewport.width + pad + 1;
  const int lo_y = viewport.y - pad - 1, hi_y = viewport.y + viewport.height + pad + 1;
  const int x0 = clamp_to(std::floor(x_min), lo_x, hi_x) - pad;
  const int x1 = clamp_to(std::ceil(x_max), lo_x, hi_x) + pad;
  const int y0 = clamp_to(std::floor(y_min), lo_y, hi_y) - pad;
  const int y1 = clamp_to(std::ceil(y_max), lo_y, hi_y) + pad;
  return intersection({x0, y0, x1 - x0, y1 - y0}, viewport);
}

std::vector<PixelRect> merge_rects(std::vector<PixelRect> rects) {
  std::erase_if(rects, [](const PixelRect& r) { return r.empty(); });
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < rects.size() && !merged; ++j) {
        const PixelRect both = bounding(rects[i], rects[j]);
        if (area(both) <= area(rects[i]) + area(rects[j])) {
          rects[i] = both;
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
    }
  }
  return rects;
}

namespace {

// Appends to `out` the parts of `r` outside `cut`.
void subtract(const PixelRect& r, const PixelRect& cut, std::vector<PixelRect>& out) {
  const PixelRect common = intersection(r, cut);
  if (common.empty()) {
    out.push_back(r);
    return;
  }
  const int r_top = r.y + r.height, c_top = common.y + common.height;
  const PixelRect pieces[4] = {
      {r.x, r.y, r.width, common.y - r.y},                                   // below
      {r.x, c_top, r.width, r_top - c_top},                                  // above
      {r.x, common.y, common.x - r.x, common.height},                        // left
      {common.x + common.width, common.y, r.x + r.width - common.x - common.width, common.height},  // right
  };
  for (const PixelRect& piece : pieces) {
    if (!piece.empty()) out.push_back(piece);
  }
}

}  // namespace

std::vector<PixelRect> disjoint(const std::vector<PixelRect>& rects) {
  std::vector<PixelRect> out;
  std::vector<PixelRect> pieces, next;
  for (const PixelRect& r : rects) {
    if (r.empty()) continue;
    pieces.assign(1, r);
    for (const PixelRect& earlier : out) {
      next.clear();
      for (const PixelRect& piece : pieces) subtract(piece, earlier, next);
      pieces.swap(next);
    }
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

}  // namespace cartpole
