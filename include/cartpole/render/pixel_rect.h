#pragma once
// Pixel rectangles and the rectangle a box covers on screen (pure
// arithmetic, no GL): where the renderer multisamples.
//
// Multisampling only changes pixels that a geometric edge crosses; the rest
// shade once per pixel either way. The renderer therefore draws a frame
// single-sampled and redraws, multisampled, only the rectangles that hold
// edges (the rail, each post, each cart-pole), projected from boxes in the
// scene, merged where that pays and then made disjoint.

#include <array>
#include <vector>

namespace cartpole {

// Pixels [x, x + width) x [y, y + height), GL window convention (y from the
// bottom row). Empty when width or height is <= 0.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const PixelRect&) const = default;
};

[[nodiscard]] PixelRect intersection(const PixelRect& a, const PixelRect& b);
// The smallest rectangle that holds both (an empty one adds nothing).
[[nodiscard]] PixelRect bounding(const PixelRect& a, const PixelRect& b);

// An axis-aligned box [lo, hi] in a scene's coordinates [m].
struct Box3 {
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};
};

// The box that holds both.
[[nodiscard]] Box3 bounding(const Box3& a, const Box3& b);

// The pixels the box covers when drawn through `projection` * `modelview`
// (column-major 4x4, as glGetDoublev returns them) into `viewport`: the
// bounding rectangle of its eight projected corners, grown by `pad` pixels
// and clipped to the viewport. Corners on or behind the eye (w <= 0) make
// it the whole viewport, the safe answer. Pixels are covered when their
// centre is inside, so a rectangle grown by one pixel holds every pixel a
// primitive inside the box can touch, its multisample coverage included.
[[nodiscard]] PixelRect project_box(const Box3& box, const std::array<double, 16>& projection,
                                    const std::array<double, 16>& modelview, const PixelRect& viewport,
                                    int pad);

// Replaces two rectangles by their bounding rectangle wherever that has no
// more pixels than the two together (one pass then costs no more than two
// did), until no pair qualifies; empty ones are dropped. Rectangles left
// overlapping (a cart-pole on the full-width rail) stay so: disjoint()
// splits them.
[[nodiscard]] std::vector<PixelRect> merge_rects(std::vector<PixelRect> rects);

// The same pixels as `rects`, in rectangles that do not overlap: each one
// in turn loses what the earlier ones cover (up to four pieces: above,
// below, left and right of each). A translucent primitive drawn once per
// rectangle is then blended once per pixel.
[[nodiscard]] std::vector<PixelRect> disjoint(const std::vector<PixelRect>& rects);

}  // namespace cartpole
