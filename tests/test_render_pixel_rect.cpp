// Pixel rectangles (pure arithmetic): projection of a box by hand-computed
// matrices, clipping, and the merge rule of the multisampled passes.

#include <gtest/gtest.h>

#include <array>

#include "cartpole/render/pixel_rect.h"

namespace cartpole {
namespace {

constexpr std::array<double, 16> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

TEST(PixelRect, IntersectionAndBounding) {
  const PixelRect a{0, 0, 10, 10}, b{5, 6, 10, 10};
  EXPECT_EQ(intersection(a, b), (PixelRect{5, 6, 5, 4}));
  EXPECT_EQ(bounding(a, b), (PixelRect{0, 0, 15, 16}));
  EXPECT_TRUE(intersection(a, PixelRect{10, 0, 5, 5}).empty()) << "touching edges share no pixel";
  EXPECT_TRUE(intersection(a, PixelRect{20, 20, 1, 1}).empty());
  EXPECT_EQ(bounding(PixelRect{}, b), b) << "an empty rectangle adds nothing";
}

// Identity matrices: window x = (ndc + 1) / 2 * 100 + 10 on a 100 x 50
// viewport at (10, 20). The box [-0.5, 0.5] x [0, 0.2] covers window x
// [35, 85] and y [20 + 25, 20 + 30] = [45, 50]; pad 1 grows it by a pixel.
TEST(PixelRect, ProjectsABoxThroughTheMatrices) {
  const PixelRect viewport{10, 20, 100, 50};
  const Box3 box{{-0.5, 0.0, 0.0}, {0.5, 0.2, 0.1}};
  EXPECT_EQ(project_box(box, kIdentity, kIdentity, viewport, 0), (PixelRect{35, 45, 50, 5}));
  EXPECT_EQ(project_box(box, kIdentity, kIdentity, viewport, 1), (PixelRect{34, 44, 52, 7}));
}

TEST(PixelRect, ModelviewTranslationMovesTheRectangle) {
  std::array<double, 16> shift = kIdentity;
  shift[12] = 0.25;  // x += 0.25: 16 px on a 128 px wide viewport
  const PixelRect viewport{0, 0, 128, 128};
  const Box3 box{{-0.25, -0.25, 0.0}, {0.25, 0.25, 0.0}};  // window [48, 80] unshifted
  EXPECT_EQ(project_box(box, kIdentity, shift, viewport, 0), (PixelRect{64, 48, 32, 32}));
}

TEST(PixelRect, PerspectiveDivideShrinksFarBoxes) {
  // w = -z (a frustum's last row): the same box at z = -2 covers half the size.
  std::array<double, 16> perspective{};
  perspective[0] = 1.0;
  perspective[5] = 1.0;
  perspective[10] = -1.0;
  perspective[11] = -1.0;
  const PixelRect viewport{0, 0, 200, 200};
  const PixelRect near = project_box({{-0.5, -0.5, -1.0}, {0.5, 0.5, -1.0}}, perspective, kIdentity, viewport, 0);
  const PixelRect far = project_box({{-0.5, -0.5, -2.0}, {0.5, 0.5, -2.0}}, perspective, kIdentity, viewport, 0);
  EXPECT_EQ(near, (PixelRect{50, 50, 100, 100}));
  EXPECT_EQ(far, (PixelRect{75, 75, 50, 50}));
  // A corner behind the eye: the whole viewport, the safe answer.
  EXPECT_EQ(project_box({{-0.5, -0.5, -1.0}, {0.5, 0.5, 1.0}}, perspective, kIdentity, viewport, 0), viewport);
}

TEST(PixelRect, ClipsToTheViewportAndDropsWhatIsOutside) {
  const PixelRect viewport{0, 0, 128, 128};
  const Box3 wide{{-300.0, -0.125, 0.0}, {300.0, 0.125, 0.0}};  // window y [56, 72]
  EXPECT_EQ(project_box(wide, kIdentity, kIdentity, viewport, 1), (PixelRect{0, 55, 128, 18}));
  const Box3 off_screen{{2.0, 2.0, 0.0}, {3.0, 3.0, 0.0}};
  EXPECT_TRUE(project_box(off_screen, kIdentity, kIdentity, viewport, 1).empty());
}

TEST(PixelRect, MergesOnlyWhereOnePassCostsNoMoreThanTwo) {
  // Two ghosts nearly on top of each other: one pass over their bounding rectangle.
  const std::vector<PixelRect> ghosts = merge_rects({{100, 100, 50, 200}, {105, 100, 50, 200}, {}});
  ASSERT_EQ(ghosts.size(), 1U);
  EXPECT_EQ(ghosts[0], (PixelRect{100, 100, 55, 200}));
  // A cart-pole standing on the full-width rail strip: merging would cover
  // the whole width at the pole's height, so both stay (overlapping).
  const std::vector<PixelRect> rail = merge_rects({{0, 290, 1280, 30}, {560, 300, 150, 300}});
  EXPECT_EQ(rail.size(), 2U);
  // Three pieces that chain: the merged pair then takes the third.
  const std::vector<PixelRect> chain = merge_rects({{0, 0, 10, 10}, {20, 0, 10, 10}, {8, 0, 14, 10}});
  ASSERT_EQ(chain.size(), 1U);
  EXPECT_EQ(chain[0], (PixelRect{0, 0, 30, 10}));
}

// A cart-pole on the full-width rail strip: the cart-pole keeps what lies
// above and below the rail, and loses the 150 x 20 pixels both cover.
TEST(PixelRect, DisjointCoversTheSamePixelsOnce) {
  const std::vector<PixelRect> rail_and_cart{{0, 290, 1280, 30}, {560, 300, 150, 300}};
  const std::vector<PixelRect> pieces = disjoint(rail_and_cart);
  ASSERT_EQ(pieces.size(), 2U);
  EXPECT_EQ(pieces[0], (PixelRect{0, 290, 1280, 30}));
  EXPECT_EQ(pieces[1], (PixelRect{560, 320, 150, 280}));  // above the rail

  // A rectangle inside a larger one adds nothing; one across another's
  // corner keeps an L of two pieces; empty ones are dropped.
  EXPECT_EQ(disjoint({{0, 0, 100, 100}, {10, 10, 20, 20}, {}}).size(), 1U);
  const std::vector<PixelRect> corner = disjoint({{0, 0, 10, 10}, {5, 5, 10, 10}});
  ASSERT_EQ(corner.size(), 3U);
  EXPECT_EQ(corner[1], (PixelRect{5, 10, 10, 5}));  // above the first
  EXPECT_EQ(corner[2], (PixelRect{10, 5, 5, 5}));   // right of it

  // Every pixel of the inputs once, and no other.
  const std::vector<PixelRect> many{{0, 0, 40, 8}, {30, 2, 6, 30}, {10, 4, 30, 4}, {38, 6, 10, 10}};
  int covered[64][64] = {};
  for (const PixelRect& r : disjoint(many)) {
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) ++covered[y][x];
    }
  }
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      bool inside = false;
      for (const PixelRect& r : many) {
        inside = inside || (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height);
      }
      EXPECT_EQ(covered[y][x], inside ? 1 : 0) << "pixel " << x << ", " << y;
    }
  }
}

}  // namespace
}  // namespace cartpole
