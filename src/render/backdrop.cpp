#include "backdrop.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "palette.h"

namespace cartpole {

namespace {

constexpr int kGroundTexels = 512;   // pattern side; one pattern = one tile
constexpr double kGroundTile = 1.0;  // tile period [m]
constexpr double kGroundBand = 5.0;  // band width [m]; bands alternate, period 10 m
constexpr float kBandAlpha = 0.07F;  // darkening of the dark bands, before blur

// A square RGB8 image, rows along v.
struct Level {
  int size = 0;
  std::vector<std::uint8_t> rgb;
};

// Tile pattern: light base, thin lines every 1/4 tile, a darker tile edge.
Level ground_pattern() {
  Level level{kGroundTexels, std::vector<std::uint8_t>(kGroundTexels * kGroundTexels * 3)};
  const auto line_distance = [](int i, int period) {
    const int r = i % period;
    return std::min(r, period - r);
  };
  for (int v = 0; v < kGroundTexels; ++v) {
    for (int u = 0; u < kGroundTexels; ++u) {
      Rgb c = palette::kGround;
      if (line_distance(u, kGroundTexels / 4) < 2 || line_distance(v, kGroundTexels / 4) < 2) {
        c = palette::kGroundMinor;
      }
      if (line_distance(u, kGroundTexels) < 4 || line_distance(v, kGroundTexels) < 4) {
        c = palette::kGroundMajor;
      }
      std::uint8_t* p = &level.rgb[(static_cast<std::size_t>(v) * kGroundTexels + u) * 3];
      const float rgb[3] = {c.r, c.g, c.b};
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(rgb[k] * 255.0F));
    }
  }
  return level;
}

// The mip chain down to 1x1, each texel the rounded mean of its 2x2 parents.
std::vector<Level> mip_chain(Level base) {
  std::vector<Level> levels{std::move(base)};
  while (levels.back().size > 1) {
    const Level& up = levels.back();
    const int n = up.size / 2;
    Level down{n, std::vector<std::uint8_t>(static_cast<std::size_t>(n) * n * 3)};
    const auto at = [&](int u, int v, int k) {
      return static_cast<int>(up.rgb[(static_cast<std::size_t>(v) * up.size + u) * 3 + k]);
    };
    for (int v = 0; v < n; ++v) {
      for (int u = 0; u < n; ++u) {
        for (int k = 0; k < 3; ++k) {
          const int sum = at(2 * u, 2 * v, k) + at(2 * u + 1, 2 * v, k) + at(2 * u, 2 * v + 1, k) +
                          at(2 * u + 1, 2 * v + 1, k);
          down.rgb[(static_cast<std::size_t>(v) * n + u) * 3 + k] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
      }
    }
    levels.push_back(std::move(down));
  }
  return levels;
}

// GL's bilinear sample of a level at (u, v) in tiles, repeating; rgb 0..255.
void bilinear(const Level& level, double u, double v, double out[3]) {
  const int n = level.size;
  const double uu = u * n - 0.5, vv = v * n - 0.5;
  const double fu = std::floor(uu), fv = std::floor(vv);
  const double a = uu - fu, b = vv - fv;
  const auto wrap = [n](double i) { return static_cast<int>(((static_cast<long long>(i) % n) + n) % n); };
  const int u0 = wrap(fu), u1 = (u0 + 1) % n, v0 = wrap(fv), v1 = (v0 + 1) % n;
  const auto texel = [&](int u_i, int v_i, int k) {
    return static_cast<double>(level.rgb[(static_cast<std::size_t>(v_i) * n + u_i) * 3 + k]);
  };
  for (int k = 0; k < 3; ++k) {
    const double bottom = (1.0 - a) * texel(u0, v0, k) + a * texel(u1, v0, k);
    const double top = (1.0 - a) * texel(u0, v1, k) + a * texel(u1, v1, k);
    out[k] = (1.0 - b) * bottom + b * top;
  }
}

// A non-negative value in 32.32 fixed point.
std::uint64_t to_fixed(double value) { return static_cast<std::uint64_t>(std::llround(value * 0x1p32)); }

std::uint8_t to_unorm8(double value) {
  return static_cast<std::uint8_t>(std::clamp(value + 0.5, 0.0, 255.0));
}

}  // namespace

Backdrop::Backdrop(const SceneGeometry& geometry, const CameraFraming& framing, int width,
                   int height, int y_origin)
    : width_(width), height_(height), rows_(static_cast<std::size_t>(height)),
      sky_(static_cast<std::size_t>(height)) {
  const std::vector<Level> levels = mip_chain(ground_pattern());
  double sum[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < levels[0].rgb.size(); ++i) sum[i % 3] += levels[0].rgb[i];
  for (int k = 0; k < 3; ++k) {
    mean_[k] = static_cast<float>(sum[k] / (255.0 * kGroundTexels * kGroundTexels));
  }

  const double tan_half = std::tan(0.5 * framing.fov_y);
  const double aspect = static_cast<double>(width) / height;
  const double camera_z = geometry.pole_plane_z + framing.distance;
  const double fog_start = framing.distance + kFogStart;
  const double fog_end = framing.distance + kFogEnd;
  const auto ndc_y = [height](int row) { return (2.0 * (row + 0.5)) / height - 1.0; };
  const auto dist_of = [&](int row) { return framing.eye_height / (-ndc_y(row) * tan_half); };

  for (int r = 0; r < height; ++r) {
    // Sky above mid-height (an ortho quad from 0.5 to 1 of the viewport),
    // the horizon colour below it.
    const double y01 = (r + 0.5) / height;
    const double s = y01 > 0.5 ? (y01 - 0.5) / 0.5 : 0.0;
    const Rgb& h = palette::kHorizon;
    const Rgb& t = palette::kSkyTop;
    sky_[r] = {to_unorm8(255.0 * (h.r + s * (t.r - h.r))), to_unorm8(255.0 * (h.g + s * (t.g - h.g))),
               to_unorm8(255.0 * (h.b + s * (t.b - h.b))), 255};
    if (ndc_y(r) >= 0.0) continue;

    GroundRow& row = rows_[r];
    const double dist = dist_of(r);
    row.fog = static_cast<float>(std::clamp((fog_end - dist) / (fog_end - fog_start), 0.0, 1.0));
    if (row.fog <= 0.0F) continue;  // all horizon colour
    row.x_per_ndc = tan_half * aspect * dist;

    // Level of detail over this row's 2x2 quad (framebuffer rows 2k, 2k + 1).
    const int quad_first = ((y_origin + r) & ~1) - y_origin;
    const double dv_dy = std::fabs(dist_of(quad_first) - dist_of(quad_first + 1)) / kGroundTile;
    const double du_dx = 2.0 * row.x_per_ndc / width / kGroundTile;
    const double rho = std::max(dv_dy, du_dx) * kGroundTexels;
    // rho is infinite when the quad's other row lies on the horizon (an
    // odd height): the coarsest level, as for any lod past it.
    const double lod = std::log2(rho);
    const int last = static_cast<int>(levels.size()) - 1;
    int level = 0;
    double mix = 0.0;
    if (lod >= static_cast<double>(last)) {
      level = last;
    } else if (lod > 0.0) {
      level = static_cast<int>(lod);
      mix = lod - level;
    }
    // Both levels' bilinear samples are linear in u between the half-texels
    // of the finer one: sampling there and interpolating is exact.
    const double v = (camera_z - dist) / kGroundTile;
    row.samples = std::max(2, 2 * levels[level].size);
    row.offset = profiles_.size();
    profiles_.resize(profiles_.size() + static_cast<std::size_t>(row.samples) * 3);
    for (int m = 0; m < row.samples; ++m) {
      const double u = static_cast<double>(m) / row.samples;
      double fine[3], coarse[3] = {0.0, 0.0, 0.0};
      bilinear(levels[level], u, v, fine);
      if (mix > 0.0) bilinear(levels[level + 1], u, v, coarse);
      for (int k = 0; k < 3; ++k) {
        profiles_[row.offset + 3 * m + k] = static_cast<float>((1.0 - mix) * fine[k] + mix * coarse[k]);
      }
    }
  }
}

void Backdrop::paint(double camera_x, double ground_blur, std::uint8_t* rgba,
                     std::size_t row_stride) const {
  // u = world x / tile, reduced by an integer to keep precision.
  const double s_offset = camera_x / kGroundTile - std::floor(camera_x / kGroundTile);
  const double w = pattern_contrast(ground_blur, kGroundTile);
  const double band_alpha = kBandAlpha * pattern_contrast(ground_blur, 2.0 * kGroundBand);
  const double horizon[3] = {255.0 * palette::kHorizon.r, 255.0 * palette::kHorizon.g,
                             255.0 * palette::kHorizon.b};
  const double ndc_step = 2.0 / width_;

  for (int r = 0; r < height_; ++r) {
    std::uint8_t* out = rgba + static_cast<std::size_t>(r) * row_stride;
    const GroundRow& row = rows_[r];
    if (row.samples == 0) {
      const std::array<std::uint8_t, 4> px = sky_[static_cast<std::size_t>(r)];
      for (int i = 0; i < width_; ++i) std::memcpy(out + 4 * i, px.data(), 4);
      continue;
    }
    // out = scale[dark] * texel + offset[dark], per channel: the fog, the
    // band's shade and the blur folded into one multiply-add.
    float scale[2], offset[2][3];
    for (const int dark : {0, 1}) {
      const double shade = dark == 1 ? 1.0 - band_alpha : 1.0;
      scale[dark] = static_cast<float>(row.fog * shade * w);
      for (int k = 0; k < 3; ++k) {
        offset[dark][k] = static_cast<float>(row.fog * shade * (1.0 - w) * 255.0 * mean_[k] +
                                             (1.0 - row.fog) * horizon[k] + 0.5);
      }
    }
    // Walk the row in 32.32 fixed point: m, the position in the profile
    // [samples], and b, the position in bands, both advance by a constant
    // step per pixel. samples is a power of two, so the integer part of m
    // wraps with a mask, and the parity of b's is the band's.
    const float* profile = &profiles_[row.offset];
    const auto mask = static_cast<std::uint64_t>(row.samples - 1);
    const double x0 = (0.5 * ndc_step - 1.0) * row.x_per_ndc;  // centre of pixel 0, camera-relative [m]
    const double dx = ndc_step * row.x_per_ndc;
    const double u0 = x0 / kGroundTile + s_offset;
    std::uint64_t m = to_fixed((u0 - std::floor(u0)) * row.samples);
    const std::uint64_t m_step = to_fixed(dx / kGroundTile * row.samples);
    const double b0 = (camera_x + x0) / kGroundBand;
    const double band0 = std::floor(b0);
    // fmod, not a cast: a cart far down the rail is still a valid double.
    const std::uint64_t odd = std::fabs(std::fmod(band0, 2.0)) == 1.0 ? 1 : 0;
    std::uint64_t b = (odd << 32) + to_fixed(b0 - band0);
    const std::uint64_t b_step = to_fixed(dx / kGroundBand);
    for (int i = 0; i < width_; ++i) {
      const auto k0 = static_cast<std::size_t>((m >> 32) & mask);
      const auto k1 = static_cast<std::size_t>(((m >> 32) + 1) & mask);
      const float t = static_cast<float>(static_cast<std::uint32_t>(m)) * 0x1p-32F;
      const std::size_t dark = ((b >> 32) & 1) == 0 ? 1 : 0;  // even bands are dark
      const float* p0 = profile + 3 * k0;
      const float* p1 = profile + 3 * k1;
      for (int k = 0; k < 3; ++k) {
        const float texel = p0[k] + t * (p1[k] - p0[k]);
        out[4 * i + k] = static_cast<std::uint8_t>(scale[dark] * texel + offset[dark][k]);
      }
      out[4 * i + 3] = 255;
      m += m_step;
      b += b_step;
    }
  }
}

}  // namespace cartpole
