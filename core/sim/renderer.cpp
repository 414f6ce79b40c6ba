// The software renderer. Per frame: rasterise every quad into a G-buffer (depth, quad, surface
// coordinates), shade it from textures and precomputed light tables, overlay glass, add the
// laser stripe where the laser sheet meets a surface seen by both laser and camera, then
// apply the sensor model.
#include "core/sim/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/util/angles.h"

namespace lintel::sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kNear = 0.02;         // m, camera near plane
constexpr double kLaserFanDeg = 45;    // half angle of the line generator's fan
constexpr double kLaserMaxRange = 12;  // m, beyond this the stripe is lost in noise
constexpr int kTex = 256;              // texture tile size (texels, power of two)

// Tileable noise in [-1, 1]: a periodic grid of `cells` random values, cubic-upsampled.
cv::Mat PeriodicNoise(std::mt19937& rng, int cells_x, int cells_y) {
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  cv::Mat small(cells_y, cells_x, CV_32F);
  for (int y = 0; y < cells_y; ++y)
    for (int x = 0; x < cells_x; ++x) small.at<float>(y, x) = u(rng);
  cv::Mat tiled, big;
  cv::repeat(small, 3, 3, tiled);
  cv::resize(tiled, big, cv::Size(3 * kTex, 3 * kTex), 0, 0, cv::INTER_CUBIC);
  return big(cv::Rect(kTex, kTex, kTex, kTex)).clone();
}

cv::Mat Fbm(std::mt19937& rng, int first_cells, int octaves) {
  cv::Mat sum = cv::Mat::zeros(kTex, kTex, CV_32F);
  float amp = 1.f, total = 0.f;
  for (int o = 0, cells = first_cells; o < octaves && cells <= kTex; ++o, cells *= 2) {
    sum += amp * PeriodicNoise(rng, cells, cells);
    total += amp;
    amp *= 0.55f;
  }
  return sum / total;
}

// One modulation tile (mean about 1) per texture kind, and its texel size in metres.
void MakeTextures(unsigned seed, std::array<cv::Mat, kTextureCount>* tex,
                  std::array<float, kTextureCount>* texel) {
  std::mt19937 rng(seed * 7919u + 17u);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  auto& t = *tex;
  auto& m = *texel;
  t[int(Texture::kFlat)] = cv::Mat::ones(kTex, kTex, CV_32F);
  m[int(Texture::kFlat)] = 1.f;
  t[int(Texture::kPaint)] = 1.f + 0.035f * Fbm(rng, 4, 6);
  m[int(Texture::kPaint)] = 0.01f;
  {  // wood: vertical grain (varies across u), a little figure
    cv::Mat warp = Fbm(rng, 4, 3), fine = Fbm(rng, 16, 4), w(kTex, kTex, CV_32F);
    for (int y = 0; y < kTex; ++y)
      for (int x = 0; x < kTex; ++x)
        w.at<float>(y, x) =
            1.f +
            0.035f *
                std::sin(float(2 * kPi) * (float(x) * 40.f / kTex + 0.35f * warp.at<float>(y, x))) +
            0.03f * fine.at<float>(y, x);
    t[int(Texture::kWood)] = w;
    m[int(Texture::kWood)] = 0.004f;
  }
  {  // floor tiles of 0.32 m (64 texels of 5 mm) with 1 cm grout
    cv::Mat w = 1.f + 0.03f * Fbm(rng, 8, 5);
    for (int ty = 0; ty < 4; ++ty)
      for (int tx = 0; tx < 4; ++tx) w(cv::Rect(tx * 64, ty * 64, 64, 64)) *= 1.f + 0.05f * u(rng);
    for (int k = 0; k < kTex; k += 64) {
      w.rowRange(k, k + 2) *= 0.6f;
      w.colRange(k, k + 2) *= 0.6f;
    }
    t[int(Texture::kTiles)] = w;
    m[int(Texture::kTiles)] = 0.005f;
  }
  {  // polished stone, 0.64 m slabs, hairline seams
    cv::Mat w = 1.f + 0.025f * Fbm(rng, 4, 6);
    for (int k = 0; k < kTex; k += 128) {
      w.row(k) *= 0.8f;
      w.col(k) *= 0.8f;
    }
    t[int(Texture::kPolished)] = w;
    m[int(Texture::kPolished)] = 0.005f;
  }
  t[int(Texture::kCarpet)] = 1.f + 0.10f * PeriodicNoise(rng, 128, 128) + 0.04f * Fbm(rng, 8, 4);
  m[int(Texture::kCarpet)] = 0.003f;
  {  // ceiling: 0.64 m acoustic tiles in a T-bar grid, speckled
    cv::Mat w = 1.f + 0.05f * PeriodicNoise(rng, 128, 128);
    for (int k = 0; k < kTex; k += 128) {
      w.rowRange(k, k + 2) *= 0.78f;
      w.colRange(k, k + 2) *= 0.78f;
    }
    t[int(Texture::kCeiling)] = w;
    m[int(Texture::kCeiling)] = 0.005f;
  }
  t[int(Texture::kMetal)] = 1.f + 0.06f * PeriodicNoise(rng, 128, 4);
  m[int(Texture::kMetal)] = 0.002f;
  t[int(Texture::kCork)] = 1.f + 0.18f * PeriodicNoise(rng, 128, 128) + 0.06f * Fbm(rng, 8, 3);
  m[int(Texture::kCork)] = 0.003f;
}

// A quad in float with the camera-independent parts precomputed per frame.
struct FrameQuad {
  float nd0, ndx, ndy;  // n . d(x, y)
  float ud0, udx, udy;  // u . d(x, y)
  float vd0, vdx, vdy;
  float h;       // n . (p0 - C)
  float uc, vc;  // u . (C - p0), v . (C - p0)
  float lu, lv;
};

// Light on a surface point from one ceiling panel (cosine emitter facing down).
double PanelIrradiance(const cv::Vec3d& p, const cv::Vec3d& n, const cv::Vec3d& light) {
  const cv::Vec3d w = light - p;
  const double d2 = w.dot(w), d = std::sqrt(d2);
  const double cos_s = n.dot(w) / d, cos_e = w[1] / d;
  if (cos_s <= 0 || cos_e <= 0) return 0;
  return cos_s * cos_e / (d2 + 0.25);
}

}  // namespace

struct Renderer::Impl {
  World world;
  Intrinsics k;       // output camera
  Intrinsics canvas;  // rendering canvas: the output, plus margins when distorted
  int mx = 0, my = 0;
  int cw = 0, ch = 0;
  // Each texture with its box-filtered mip levels (256, 128, ... 8 texels), so that distant
  // surfaces do not alias into speckle and false edges.
  static constexpr int kMips = 6;
  std::array<std::array<cv::Mat, kMips>, kTextureCount> tex;
  std::array<float, kTextureCount> texel{};
  // A light map per quad: the light (exposure and light_scale folded in) on a grid of
  // kCell-sized cells over its surface, for each side that can be seen. Light is smooth, so
  // this replaces per-pixel sums over the ceiling panels by one lookup.
  static constexpr double kCell = 0.05;
  struct LightMap {
    int nu = 0, nv = 0;
    std::vector<float> front, back;
  };
  std::vector<LightMap> maps;
  double light_k = 1;                 // normalises panel irradiance
  std::vector<float> spec_z, spec_x;  // light panel coverage for floor/glass reflections
  double spec_cell = 0.02;
  std::vector<cv::Mat> noise_pos, noise_neg;
  cv::Mat map1, map2;
  // G-buffer.
  std::vector<float> depth, gu, gv, glass_depth;
  std::vector<int32_t> gid, glass_id;
  std::vector<FrameQuad> fq;

  explicit Impl(const World& w) : world(w) {
    const Scene& s = world.scene;
    k = MakeIntrinsics(s.camera);
    canvas = k;
    canvas.k1 = canvas.k2 = 0;
    if (k.k1 != 0 || k.k2 != 0) {
      // The undistorted view the output needs, from its border pixels.
      double x0 = 0, y0 = 0, x1 = k.width - 1, y1 = k.height - 1;
      for (int i = 0; i <= 64; ++i) {
        const double fx = (k.width - 1) * i / 64.0, fy = (k.height - 1) * i / 64.0;
        for (const cv::Point2d p : {cv::Point2d(fx, 0), cv::Point2d(fx, k.height - 1),
                                    cv::Point2d(0, fy), cv::Point2d(k.width - 1, fy)}) {
          const cv::Point2d q = Undistort(k, p);
          x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
          x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
        }
      }
      mx = static_cast<int>(std::ceil(std::max(-x0, x1 - (k.width - 1)))) + 2;
      my = static_cast<int>(std::ceil(std::max(-y0, y1 - (k.height - 1)))) + 2;
      canvas.cx += mx;
      canvas.cy += my;
      map1.create(k.height, k.width, CV_32F);
      map2.create(k.height, k.width, CV_32F);
      for (int y = 0; y < k.height; ++y)
        for (int x = 0; x < k.width; ++x) {
          const cv::Point2d q = Undistort(k, cv::Point2d(x, y));
          map1.at<float>(y, x) = static_cast<float>(q.x + mx);
          map2.at<float>(y, x) = static_cast<float>(q.y + my);
        }
    }
    cw = k.width + 2 * mx;
    ch = k.height + 2 * my;
    canvas.width = cw;
    canvas.height = ch;
    std::array<cv::Mat, kTextureCount> base;
    MakeTextures(s.seed, &base, &texel);
    for (int t = 0; t < kTextureCount; ++t) {
      tex[t][0] = base[t];
      for (int l = 1; l < kMips; ++l)
        cv::resize(tex[t][l - 1], tex[t][l], cv::Size(kTex >> l, kTex >> l), 0, 0, cv::INTER_AREA);
    }
    BuildLightTables();
    // Sensor noise: a bank of frames, each split into its positive and negative parts so that
    // adding it is two saturating 8-bit operations.
    if (s.camera.noise_sigma > 0) {
      cv::RNG rng(s.seed * 2654435761u + 1u);
      for (int i = 0; i < 8; ++i) {
        cv::Mat n(k.height, k.width, CV_32FC3);
        rng.fill(n, cv::RNG::NORMAL, 0.0, s.camera.noise_sigma);
        cv::Mat pos, neg;
        cv::max(n, 0.0, pos);
        cv::max(-n, 0.0, neg);
        pos.convertTo(pos, CV_8UC3);
        neg.convertTo(neg, CV_8UC3);
        noise_pos.push_back(pos);
        noise_neg.push_back(neg);
      }
    }
    const size_t n = static_cast<size_t>(cw) * ch;
    depth.resize(n);
    gu.resize(n);
    gv.resize(n);
    gid.resize(n);
    glass_depth.resize(n);
    glass_id.resize(n);
  }

  void BuildLightTables() {
    const Scene& s = world.scene;
    const Corridor& c = s.corridor;
    auto irradiance = [&](const cv::Vec3d& p, const cv::Vec3d& n) {
      double e = 0;
      for (const Light& l : world.lights) e += PanelIrradiance(p, n, l.centre);
      return e;
    };
    // Normalise so that the floor under the middle light receives 0.65 at power 1.
    const cv::Vec3d mid = world.lights.empty() ? cv::Vec3d(0, c.height, c.length / 2)
                                               : world.lights[world.lights.size() / 2].centre;
    const double e_ref = irradiance({mid[0], 0, mid[2]}, {0, 1, 0});
    light_k = e_ref > 0 ? 0.65 / e_ref : 0;
    const double amb = s.lighting.ambient, power = s.lighting.light_power * light_k;
    const double exposure = s.lighting.exposure * 255.0;
    const double emissive = 255.0 * std::clamp(0.35 + 0.8 * s.lighting.light_power, 0.0, 1.0);
    auto light = [&](const Quad& q, const cv::Vec3d& p, const cv::Vec3d& n) {
      if (q.shade == Shade::kEmissive) return emissive;
      if (q.shade == Shade::kRoom)
        return s.lighting.room_light * (0.75 + 0.25 * p[1] / c.height) * q.light_scale * exposure;
      double l;
      if (n[1] < -0.9) {  // a ceiling sees the panels only by their bounce off the floor
        l = amb * 1.1 + 0.3 * power * irradiance({p[0], 0, p[2]}, {0, 1, 0});
      } else {
        l = amb + power * irradiance(p, n);
      }
      return l * q.light_scale * exposure;
    };
    maps.resize(world.quads.size());
    for (size_t i = 0; i < world.quads.size(); ++i) {
      const Quad& q = world.quads[i];
      LightMap& m = maps[i];
      m.nu = std::max(1, static_cast<int>(std::ceil(q.lu / kCell)));
      m.nv = std::max(1, static_cast<int>(std::ceil(q.lv / kCell)));
      m.front.resize(size_t(m.nu) * m.nv);
      if (q.two_sided) m.back.resize(m.front.size());
      for (int a = 0; a < m.nu; ++a)
        for (int b = 0; b < m.nv; ++b) {
          const cv::Vec3d p = q.p0 + q.u * std::min(q.lu, (a + 0.5) * kCell) +
                              q.v * std::min(q.lv, (b + 0.5) * kCell);
          m.front[size_t(a) * m.nv + b] = float(light(q, p, q.n));
          if (q.two_sided) m.back[size_t(a) * m.nv + b] = float(light(q, p, -q.n));
        }
    }
    // Soft panel coverage along z and x, for mirror-like reflections.
    const int sz = static_cast<int>((c.length + 4) / spec_cell);
    spec_z.assign(sz, 0.f);
    for (int i = 0; i < sz; ++i) {
      const double z = i * spec_cell - 2;
      double v = 0;
      for (const Light& l : world.lights) {
        const double dz = std::max(0.0, std::abs(z - l.centre[2]) - 0.6);
        v += std::exp(-dz * dz / (2 * 0.12 * 0.12));
      }
      spec_z[i] = float(std::min(1.0, v));
    }
    const int sx = static_cast<int>((c.width + 4) / spec_cell);
    spec_x.assign(sx, 0.f);
    for (int i = 0; i < sx; ++i) {
      const double dx = std::max(0.0, std::abs(i * spec_cell - 2 - c.width / 2) - 0.3);
      spec_x[i] = float(std::exp(-dx * dx / (2 * 0.12 * 0.12)));
    }
  }

  float SpecAt(double x, double z) const {
    const int iz = static_cast<int>((z + 2) / spec_cell),
              ix = static_cast<int>((x + 2 + world.scene.corridor.width / 2) / spec_cell);
    if (iz < 0 || iz >= int(spec_z.size()) || ix < 0 || ix >= int(spec_x.size())) return 0.f;
    return spec_z[iz] * spec_x[ix];
  }

  // Ray direction through canvas pixel (x, y): d = d0 + x dx + y dy, with unit camera depth.
  void Rays(const CameraPose& pose, cv::Vec3d* d0, cv::Vec3d* dx, cv::Vec3d* dy) const {
    const cv::Vec3d right(pose.R(0, 0), pose.R(1, 0), pose.R(2, 0));
    const cv::Vec3d down(pose.R(0, 1), pose.R(1, 1), pose.R(2, 1));
    const cv::Vec3d fwd(pose.R(0, 2), pose.R(1, 2), pose.R(2, 2));
    *dx = right / canvas.fx;
    *dy = down / canvas.fy;
    *d0 = fwd - canvas.cx * *dx - canvas.cy * *dy;
  }

  // Canvas bounding box of a quad after clipping it to the near plane; false if unseen.
  bool QuadBounds(const CameraPose& pose, const Quad& q, int* x0, int* y0, int* x1, int* y1) const {
    cv::Vec3d pts[4] = {q.p0, q.p0 + q.u * q.lu, q.p0 + q.u * q.lu + q.v * q.lv, q.p0 + q.v * q.lv};
    cv::Vec3d cam[4];
    for (int i = 0; i < 4; ++i) cam[i] = ToCamera(pose, pts[i]);
    double bx0 = 1e9, by0 = 1e9, bx1 = -1e9, by1 = -1e9;
    bool any = false;
    auto add = [&](const cv::Vec3d& c) {
      const double x = canvas.cx + canvas.fx * c[0] / c[2], y = canvas.cy + canvas.fy * c[1] / c[2];
      bx0 = std::min(bx0, x), by0 = std::min(by0, y), bx1 = std::max(bx1, x),
      by1 = std::max(by1, y);
      any = true;
    };
    for (int i = 0; i < 4; ++i) {  // Sutherland-Hodgman against z >= kNear, one plane
      const cv::Vec3d& a = cam[i];
      const cv::Vec3d& b = cam[(i + 1) % 4];
      const bool ia = a[2] >= kNear, ib = b[2] >= kNear;
      if (ia) add(a);
      if (ia != ib) add(a + (b - a) * ((kNear - a[2]) / (b[2] - a[2])));
    }
    if (!any) return false;
    *x0 = std::max(0, static_cast<int>(std::floor(bx0)) - 1);
    *y0 = std::max(0, static_cast<int>(std::floor(by0)) - 1);
    *x1 = std::min(cw - 1, static_cast<int>(std::ceil(bx1)) + 1);
    *y1 = std::min(ch - 1, static_cast<int>(std::ceil(by1)) + 1);
    return *x0 <= *x1 && *y0 <= *y1;
  }

  FrameQuad Prepare(const Quad& q, const CameraPose& pose, const cv::Vec3d& d0, const cv::Vec3d& dx,
                    const cv::Vec3d& dy) const {
    FrameQuad f;
    const cv::Vec3d cp = pose.centre - q.p0;
    f.nd0 = float(q.n.dot(d0)), f.ndx = float(q.n.dot(dx)), f.ndy = float(q.n.dot(dy));
    f.ud0 = float(q.u.dot(d0)), f.udx = float(q.u.dot(dx)), f.udy = float(q.u.dot(dy));
    f.vd0 = float(q.v.dot(d0)), f.vdx = float(q.v.dot(dx)), f.vdy = float(q.v.dot(dy));
    f.h = float(-q.n.dot(cp));
    f.uc = float(q.u.dot(cp)), f.vc = float(q.v.dot(cp));
    f.lu = float(q.lu), f.lv = float(q.lv);
    return f;
  }

  // Rasterises quads into (depth, id, u, v); glass writes its own depth layer.
  // A quad of the floor plane (the corridor's, a room's): what a polished floor mirrors in.
  static bool OnFloor(const Quad& q) { return q.n[1] > 0.9 && std::abs(q.p0[1]) < 1e-3; }

  void Rasterise(const std::vector<Quad>& quads, const CameraPose& pose, bool glass,
                 bool skip_floor = false) {
    cv::Vec3d d0, dx, dy;
    Rays(pose, &d0, &dx, &dy);
    float* zb = glass ? glass_depth.data() : depth.data();
    int32_t* ib = glass ? glass_id.data() : gid.data();
    for (size_t qi = 0; qi < quads.size(); ++qi) {
      const Quad& q = quads[qi];
      if (skip_floor && OnFloor(q)) continue;
      const double side = q.n.dot(pose.centre - q.p0);
      if (side <= 0 && !q.two_sided) continue;  // seen from behind
      int x0, y0, x1, y1;
      if (!QuadBounds(pose, q, &x0, &y0, &x1, &y1)) continue;
      const FrameQuad f = Prepare(q, pose, d0, dx, dy);
      for (int y = y0; y <= y1; ++y) {
        const float fy = float(y);
        const float ndr = f.nd0 + fy * f.ndy, udr = f.ud0 + fy * f.udy, vdr = f.vd0 + fy * f.vdy;
        float* z = zb + size_t(y) * cw;
        for (int x = x0; x <= x1; ++x) {
          const float fx = float(x);
          const float nd = ndr + fx * f.ndx;
          const float t = f.h / nd;
          if (!(t > float(kNear) && t < z[x])) continue;
          const float u = f.uc + t * (udr + fx * f.udx);
          if (u < 0 || u > f.lu) continue;
          const float v = f.vc + t * (vdr + fx * f.vdx);
          if (v < 0 || v > f.lv) continue;
          const size_t i = size_t(y) * cw + x;
          z[x] = t;
          ib[i] = static_cast<int32_t>(qi);
          if (!glass) {
            gu[i] = u;
            gv[i] = v;
          }
        }
      }
    }
  }

  void Shade(const CameraPose& pose, cv::Mat* out) const {
    const Scene& s = world.scene;
    const float exposure = float(s.lighting.exposure) * 255.f;
    const float height = float(s.corridor.height);
    const float spec = float(s.lighting.specular_floor * s.lighting.light_power);
    cv::Vec3d d0, dx, dy;
    Rays(pose, &d0, &dx, &dy);
    const float inv_f = float(1.0 / canvas.fx);  // metres per pixel at unit depth
    const float inv_cell = float(1.0 / kCell);
    // Which side of each two-sided quad faces the camera, once per frame.
    std::vector<uint8_t> back(world.quads.size(), 0);
    for (size_t i = 0; i < world.quads.size(); ++i) {
      const Quad& q = world.quads[i];
      back[i] = q.two_sided && q.n.dot(pose.centre - q.p0) < 0;
    }
    for (int y = 0; y < ch; ++y) {
      cv::Vec3b* row = out->ptr<cv::Vec3b>(y);
      for (int x = 0; x < cw; ++x) {
        const size_t i = size_t(y) * cw + x;
        const int qi = gid[i];
        if (qi < 0) {
          row[x] = cv::Vec3b(12, 12, 12);
          continue;
        }
        const Quad& q = world.quads[qi];
        const Material& m = world.materials[q.material];
        const float u = gu[i], v = gv[i];
        const LightMap& lm = maps[qi];
        const int iu = std::min(lm.nu - 1, int(u * inv_cell));
        const int iv = std::min(lm.nv - 1, int(v * inv_cell));
        const float light = (back[qi] ? lm.back : lm.front)[size_t(iu) * lm.nv + iv];
        float t = 1.f;
        const int ti = int(m.texture);
        if (m.texture != Texture::kFlat) {
          // Texels per pixel at this depth picks the mip level.
          const float footprint = depth[i] * inv_f / texel[ti];
          int level = 0;
          for (float f = footprint; f >= 1.5f && level < kMips - 1; f *= 0.5f) ++level;
          const float inv = 1.f / (texel[ti] * float(1 << level));
          const int mask = (kTex >> level) - 1;
          const int tx = int((float(q.tex_u0) + u) * inv + 65536.f) & mask;
          const int ty = int((float(q.tex_v0) + v) * inv + 65536.f) & mask;
          t = tex[ti][level].at<float>(ty, tx);
        }
        const float lt = light * t;
        float b = m.albedo[0] * lt, g = m.albedo[1] * lt, r = m.albedo[2] * lt;
        if (spec > 0 && q.n[1] > 0.9 && q.shade == Shade::kLit) {
          // Mirror the view ray in the floor and look the lights up where it meets the ceiling.
          const cv::Vec3d d = d0 + double(x) * dx + double(y) * dy;
          if (d[1] < -1e-6) {
            const cv::Vec3d p = q.p0 + double(u) * q.u + double(v) * q.v;
            const double tc = height / -d[1];
            const float h = spec * SpecAt(p[0] + tc * d[0], p[2] + tc * d[2]) * exposure;
            b += h, g += h, r += h;
          }
        }
        row[x] = cv::Vec3b(cv::saturate_cast<uchar>(b), cv::saturate_cast<uchar>(g),
                           cv::saturate_cast<uchar>(r));
      }
    }
  }

  // Glass panes over what lies behind them: transmission plus reflections of the lights.
  void ShadeGlass(const CameraPose& pose, cv::Mat* out) const {
    const Scene& s = world.scene;
    const float exposure = float(s.lighting.exposure) * 255.f;
    cv::Vec3d d0, dx, dy;
    Rays(pose, &d0, &dx, &dy);
    for (int y = 0; y < ch; ++y) {
      cv::Vec3b* row = out->ptr<cv::Vec3b>(y);
      for (int x = 0; x < cw; ++x) {
        const size_t i = size_t(y) * cw + x;
        if (!(glass_depth[i] < depth[i])) continue;
        const Quad& q = world.glass[glass_id[i]];
        const Material& m = world.materials[q.material];
        const cv::Vec3d d = d0 + double(x) * dx + double(y) * dy;
        const cv::Vec3d p = pose.centre + double(glass_depth[i]) * d;
        const cv::Vec3d r = d - 2 * d.dot(q.n) * q.n;
        float hl = 0.f;
        if (r[1] > 1e-6) {
          const double tc = (s.corridor.height - p[1]) / r[1];
          hl = 0.8f * SpecAt(p[0] + tc * r[0], p[2] + tc * r[2]) * float(s.lighting.light_power);
        }
        const float refl = 0.10f * float(s.lighting.ambient + 0.4 * s.lighting.light_power);
        for (int c = 0; c < 3; ++c) {
          const float v = 0.72f * row[x][c] + (refl * m.albedo[c] + hl) * exposure;
          row[x][c] = cv::saturate_cast<uchar>(v);
        }
      }
    }
  }

  struct Return {
    float x, v;       // canvas pixel
    float depth;      // camera depth
    float lz, lx;     // in the laser plane
    float amplitude;  // grey levels at the stripe's centre
    bool glass;
  };

  // Where the laser sheet meets surfaces that both the laser and the camera see.
  std::vector<Return> LaserReturns(const CameraPose& pose) const {
    const Scene& s = world.scene;
    const cv::Vec3d o = pose.laser_origin, m = pose.laser_normal;
    const cv::Vec3d fw = pose.unit_forward, rt = pose.unit_right;
    struct Seg {
      cv::Vec3d a, b;
      int quad;
      bool glass;
    };
    std::vector<Seg> segs;
    auto intersect = [&](const Quad& q, int qi, bool glass) {
      // Points p0 + s u + r v with m . (p - o) = 0: alpha s + beta r + gamma = 0.
      const double al = m.dot(q.u), be = m.dot(q.v), ga = m.dot(q.p0 - o);
      std::vector<std::pair<double, double>> pts;
      auto try_s = [&](double sv) {  // fixed s, solve r
        if (std::abs(be) < 1e-12) return;
        const double r = -(al * sv + ga) / be;
        if (r >= 0 && r <= q.lv) pts.push_back({sv, r});
      };
      auto try_r = [&](double r) {
        if (std::abs(al) < 1e-12) return;
        const double sv = -(be * r + ga) / al;
        if (sv >= 0 && sv <= q.lu) pts.push_back({sv, r});
      };
      try_s(0), try_s(q.lu), try_r(0), try_r(q.lv);
      if (pts.size() < 2) return;
      std::sort(pts.begin(), pts.end());
      const auto& p = pts.front();
      const auto& r = pts.back();
      const cv::Vec3d a = q.p0 + p.first * q.u + p.second * q.v;
      const cv::Vec3d b = q.p0 + r.first * q.u + r.second * q.v;
      if (cv::norm(b - a) < 1e-4) return;
      segs.push_back({a, b, qi, glass});
    };
    for (size_t i = 0; i < world.quads.size(); ++i)
      if (world.quads[i].shade != Shade::kEmissive) intersect(world.quads[i], int(i), false);
    for (size_t i = 0; i < world.glass.size(); ++i) intersect(world.glass[i], int(i), true);

    // Polar maps around the laser: nearest opaque and nearest glass range per angle bin.
    constexpr int kBins = 2048;
    const double span = DegToRad(kLaserFanDeg);
    std::vector<float> opaque(kBins, kInf), pane(kBins, kInf);
    auto plane2d = [&](const cv::Vec3d& p) {
      const cv::Vec3d w = p - o;
      return cv::Point2d(w.dot(rt), w.dot(fw));  // (X right, Z forward)
    };
    auto bin_of = [&](double angle) { return int((angle + span) / (2 * span) * kBins); };
    for (const Seg& sg : segs) {
      const cv::Point2d a = plane2d(sg.a), b = plane2d(sg.b);
      double ta = std::atan2(a.x, a.y), tb = std::atan2(b.x, b.y);
      if (a.y <= 0 && b.y <= 0) continue;
      if (ta > tb) std::swap(ta, tb);
      if (tb - ta > kPi) continue;  // wraps behind the laser
      const int b0 = std::max(0, bin_of(ta)), b1 = std::min(kBins - 1, bin_of(tb));
      std::vector<float>& map = sg.glass ? pane : opaque;
      for (int bi = b0; bi <= b1; ++bi) {
        const double th = -span + (bi + 0.5) * 2 * span / kBins;
        const cv::Point2d dir(std::sin(th), std::cos(th));
        // Ray t * dir meets segment a + w (b - a).
        const cv::Point2d e = b - a;
        const double den = dir.x * e.y - dir.y * e.x;
        if (std::abs(den) < 1e-12) continue;
        const double t = (a.x * e.y - a.y * e.x) / den;
        if (t > 0) map[bi] = std::min(map[bi], float(t));
      }
    }

    std::vector<Return> out;
    const double laser_power = s.rig.laser_power;
    for (const Seg& sg : segs) {
      cv::Vec3d ca = ToCamera(pose, sg.a), cb = ToCamera(pose, sg.b);
      cv::Vec3d wa = sg.a, wb = sg.b;
      if (ca[2] < 0.05 && cb[2] < 0.05) continue;
      if (ca[2] < 0.05 || cb[2] < 0.05) {  // clip to the near plane
        const double f = (0.05 - ca[2]) / (cb[2] - ca[2]);
        const cv::Vec3d cn = ca + f * (cb - ca), wn = wa + f * (wb - wa);
        if (ca[2] < 0.05)
          ca = cn, wa = wn;
        else
          cb = cn, wb = wn;
      }
      const double xa = canvas.cx + canvas.fx * ca[0] / ca[2];
      const double xb = canvas.cx + canvas.fx * cb[0] / cb[2];
      const int c0 = std::max(0, int(std::ceil(std::min(xa, xb))));
      const int c1 = std::min(cw - 1, int(std::floor(std::max(xa, xb))));
      const Quad& q = sg.glass ? world.glass[sg.quad] : world.quads[sg.quad];
      const Material& mat = world.materials[q.material];
      const cv::Vec3d dc = cb - ca;
      for (int x = c0; x <= c1; ++x) {
        const double den = canvas.fx * dc[0] - (x - canvas.cx) * dc[2];
        if (std::abs(den) < 1e-12) continue;
        const double lam =
            std::clamp(((x - canvas.cx) * ca[2] - canvas.fx * ca[0]) / den, 0.0, 1.0);
        const cv::Vec3d c = ca + lam * dc;
        const double v = canvas.cy + canvas.fy * c[1] / c[2];
        const int vy = int(std::lround(v));
        if (vy < 0 || vy >= ch) continue;
        const size_t i = size_t(vy) * cw + x;
        const float z = float(c[2]);
        if (sg.glass) {
          if (!(std::abs(glass_depth[i] - z) < 0.01f + 0.01f * z && z < depth[i])) continue;
        } else if (!(gid[i] == sg.quad || std::abs(depth[i] - z) < 0.01f + 0.01f * z)) {
          continue;
        }
        const cv::Point2d l = plane2d(wa + lam * (wb - wa));
        const double range = std::hypot(l.x, l.y), th = std::atan2(l.x, l.y);
        if (l.y <= 0 || std::abs(th) >= span || range > kLaserMaxRange) continue;
        const int bi = std::clamp(bin_of(th), 0, kBins - 1);
        // The stripe exists only where the sheet reaches the surface unobstructed.
        const float tol = 0.01f + 0.004f * float(range);
        if (float(range) > opaque[bi] + tol) continue;
        double amp = 255.0 * laser_power * mat.laser_gain * mat.albedo[2] / (1.0 + range / 1.5);
        amp *= std::cos(th) * std::cos(th);
        if (!sg.glass && pane[bi] < float(range) - tol) amp *= 0.85;  // through glass
        if (sg.glass) amp *= 0.3;
        out.push_back({float(x), float(v), z, float(l.y), float(l.x), float(amp), sg.glass});
      }
    }
    return out;
  }

  void DrawStripe(const std::vector<Return>& returns, cv::Mat* img) const {
    constexpr float kSigma = 1.1f;  // px: optics and the sheet's thickness
    for (const Return& r : returns) {
      const int y0 = std::max(0, int(std::floor(r.v - 3 * kSigma)));
      const int y1 = std::min(ch - 1, int(std::ceil(r.v + 3 * kSigma)));
      const int x = int(r.x);
      for (int y = y0; y <= y1; ++y) {
        const float d = (float(y) - r.v) / kSigma;
        const float a = r.amplitude * std::exp(-0.5f * d * d);
        cv::Vec3b& px = img->at<cv::Vec3b>(y, x);
        px[2] = cv::saturate_cast<uchar>(px[2] + a);
        px[1] = cv::saturate_cast<uchar>(px[1] + 0.16f * a);
        px[0] = cv::saturate_cast<uchar>(px[0] + 0.10f * a);
      }
    }
  }

  void FillLaserTruth(const std::vector<Return>& returns, LaserTruth* t) const {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    t->row.assign(k.width, nan);
    t->z_m.assign(k.width, nan);
    t->x_m.assign(k.width, nan);
    // The nearest opaque return per canvas column.
    std::vector<const Return*> best(cw, nullptr);
    for (const Return& r : returns) {
      if (r.glass) continue;
      const Return*& b = best[int(r.x)];
      if (!b || r.depth < b->depth) b = &r;
    }
    if (mx == 0 && my == 0) {
      for (int x = 0; x < k.width; ++x)
        if (best[x]) t->row[x] = best[x]->v, t->z_m[x] = best[x]->lz, t->x_m[x] = best[x]->lx;
      return;
    }
    // Distorted output: map neighbouring canvas returns and interpolate per output column.
    for (int x = 0; x + 1 < cw; ++x) {
      const Return* a = best[x];
      const Return* b = best[x + 1];
      if (!a || !b || std::abs(a->v - b->v) > 3 || std::abs(a->depth - b->depth) > 0.1f * a->depth)
        continue;
      const cv::Point2d pa = Distort(k, {double(a->x) - mx, double(a->v) - my});
      const cv::Point2d pb = Distort(k, {double(b->x) - mx, double(b->v) - my});
      for (int ox = int(std::ceil(std::min(pa.x, pb.x)));
           ox <= int(std::floor(std::max(pa.x, pb.x))); ++ox) {
        if (ox < 0 || ox >= k.width || pb.x == pa.x) continue;
        const float w = float((ox - pa.x) / (pb.x - pa.x));
        t->row[ox] = float(pa.y + w * (pb.y - pa.y));
        t->z_m[ox] = a->lz + w * (b->lz - a->lz);
        t->x_m[ox] = a->lx + w * (b->lx - a->lx);
      }
    }
  }

  void FillObjectTruth(const CameraPose& pose, std::vector<ObjectTruth>* out) const {
    const Scene& s = world.scene;
    const cv::Vec3d fwd(pose.R(0, 2), pose.R(1, 2), pose.R(2, 2));
    cv::Point2d fh(fwd[0], fwd[2]);
    fh /= std::max(1e-9, std::hypot(fh.x, fh.y));
    for (const WorldObject& o : world.objects) {
      ObjectTruth t;
      t.kind = o.kind;
      t.index = o.index;
      t.label = o.label;
      t.width_m = o.width;
      if (o.kind == ObjectKind::kDoor) {
        t.type = ToString(s.doors[o.index].kind);
        t.wall = ToString(o.wall);
      } else if (o.kind == ObjectKind::kJunction) {
        t.type = "junction";
        t.wall = ToString(o.wall);
      } else {
        t.type = ToString(s.traps[o.index].kind);
        t.wall = s.traps[o.index].kind == TrapKind::kStoreDoor ? "free" : ToString(o.wall);
      }
      // Corners as seen: the image-left jamb is the one whose bottom projects further left.
      cv::Point2d px[4];
      bool front[4];
      for (int i = 0; i < 4; ++i) {
        const cv::Vec3d c = ToCamera(pose, o.corners[i]);
        front[i] = c[2] > 0.01;
        px[i] = front[i] ? Distort(k, {k.cx + k.fx * c[0] / c[2], k.cy + k.fy * c[1] / c[2]})
                         : cv::Point2d(std::numeric_limits<double>::quiet_NaN(), 0);
      }
      const cv::Vec3d c0 = ToCamera(pose, o.corners[0]), c1 = ToCamera(pose, o.corners[1]);
      const bool swap = c0[0] / std::max(0.01, c0[2]) > c1[0] / std::max(0.01, c1[2]);
      t.left_bottom = px[swap ? 1 : 0], t.right_bottom = px[swap ? 0 : 1];
      t.left_top = px[swap ? 2 : 3], t.right_top = px[swap ? 3 : 2];
      // Bounding box: the near-clipped outline, sampled so distortion bends it correctly.
      double bx0 = 1e9, by0 = 1e9, bx1 = -1e9, by1 = -1e9;
      for (int e = 0; e < 4; ++e)
        for (int j = 0; j < 16; ++j) {
          const cv::Vec3d w = o.corners[e] + (o.corners[(e + 1) % 4] - o.corners[e]) * (j / 16.0);
          const cv::Vec3d c = ToCamera(pose, w);
          if (c[2] < 0.05) continue;
          const cv::Point2d p = Distort(k, {k.cx + k.fx * c[0] / c[2], k.cy + k.fy * c[1] / c[2]});
          bx0 = std::min(bx0, p.x), by0 = std::min(by0, p.y), bx1 = std::max(bx1, p.x),
          by1 = std::max(by1, p.y);
        }
      if (bx1 > bx0) {
        const cv::Rect2d r(cv::Point2d(bx0, by0), cv::Point2d(bx1, by1));
        t.bbox = r & cv::Rect2d(0, 0, k.width, k.height);
      }
      // Visible fraction: samples over the opening, each in front, in frame and unhidden.
      int seen = 0, total = 0;
      for (int a = 0; a < 10; ++a)
        for (int b = 0; b < 14; ++b) {
          ++total;
          const cv::Vec3d w = o.corners[0] + (o.corners[1] - o.corners[0]) * ((a + 0.5) / 10) +
                              (o.corners[3] - o.corners[0]) * ((b + 0.5) / 14);
          const cv::Vec3d c = ToCamera(pose, w);
          if (c[2] < 0.05) continue;
          const cv::Point2d u(canvas.cx + canvas.fx * c[0] / c[2],
                              canvas.cy + canvas.fy * c[1] / c[2]);
          const cv::Point2d d = Distort(k, {u.x - mx, u.y - my});
          if (d.x < 0 || d.y < 0 || d.x > k.width - 1 || d.y > k.height - 1) continue;
          const int ix = std::clamp(int(std::lround(u.x)), 0, cw - 1);
          const int iy = std::clamp(int(std::lround(u.y)), 0, ch - 1);
          if (depth[size_t(iy) * cw + ix] >= float(c[2]) - 0.03f - 0.01f * float(c[2])) ++seen;
        }
      t.visible_fraction = total ? double(seen) / total : 0;
      if (t.visible_fraction == 0) t.bbox = cv::Rect2d();
      const cv::Vec3d mid = (o.corners[0] + o.corners[1]) * 0.5 - pose.centre;
      t.distance_m = std::hypot(mid[0], mid[2]);
      const double cross = fh.y * mid[0] - fh.x * mid[2], dot = fh.x * mid[0] + fh.y * mid[2];
      t.bearing_deg = RadToDeg(std::atan2(-cross, dot));
      out->push_back(t);
    }
  }

  void Sensor(const RenderRequest& req, cv::Mat* img) const {
    const Scene& s = world.scene;
    cv::GaussianBlur(*img, *img, cv::Size(3, 3), 0.6);  // lens and demosaicing softness
    if (mx || my) {
      cv::Mat out;
      cv::remap(*img, out, map1, map2, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      *img = out;
    }
    if (s.camera.motion_blur) {
      const double exp_s = s.camera.exposure_s;
      // Panning smears along rows; driving forward zooms about the principal point.
      const double pan_px = DegToRad(std::abs(req.pan_rate_deg_s)) * exp_s * k.fx;
      if (pan_px >= 1.5) {
        const int n = std::max(3, int(std::lround(pan_px)) | 1);
        cv::blur(*img, *img, cv::Size(n, 1));
      }
      const double zoom = req.chair.speed * exp_s / 3.0;  // against a typical 3 m depth
      if (zoom * k.width / 2 >= 0.75) {
        const double sc = 1 + zoom;
        const cv::Matx23d a(sc, 0, (1 - sc) * k.cx, 0, sc, (1 - sc) * k.cy);
        cv::Mat z;
        cv::warpAffine(*img, z, a, img->size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        cv::addWeighted(*img, 0.5, z, 0.5, 0, *img);
      }
    }
    if (!noise_pos.empty()) {
      // A laser-on and a laser-off frame of the same pose are two exposures: their noise differs.
      const size_t i =
          static_cast<size_t>(req.frame * 5 + 3 + (req.rig.laser_on ? 4 : 0)) % noise_pos.size();
      cv::add(*img, noise_pos[i], *img);
      cv::subtract(*img, noise_neg[(i + 3) % noise_neg.size()], *img);
    }
    if (s.camera.jpeg_quality > 0) {
      std::vector<uchar> buf;
      cv::imencode(".jpg", *img, buf, {cv::IMWRITE_JPEG_QUALITY, s.camera.jpeg_quality});
      *img = cv::imdecode(buf, cv::IMREAD_COLOR);
    }
  }

  // The scene as its reflection in the floor shows it: the camera mirrored in the floor plane
  // (centre and every axis with y negated) sees, without the floor, what the real camera sees
  // reflected in it, pixel for pixel.
  cv::Mat RenderMirror(const CameraPose& pose) {
    CameraPose m = pose;
    m.centre[1] = -m.centre[1];
    for (int j = 0; j < 3; ++j) m.R(1, j) = -m.R(1, j);
    std::fill(depth.begin(), depth.end(), kInf);
    std::fill(gid.begin(), gid.end(), -1);
    Rasterise(world.quads, m, false, true);
    cv::Mat img(ch, cw, CV_8UC3);
    Shade(m, &img);
    return img;
  }

  void BlendMirror(const cv::Mat& mirror, cv::Mat* img) const {
    const float r = float(world.scene.lighting.floor_mirror);
    for (int y = 0; y < ch; ++y) {
      cv::Vec3b* row = img->ptr<cv::Vec3b>(y);
      const cv::Vec3b* mr = mirror.ptr<cv::Vec3b>(y);
      for (int x = 0; x < cw; ++x) {
        const int qi = gid[size_t(y) * cw + x];
        if (qi < 0 || !OnFloor(world.quads[size_t(qi)])) continue;
        for (int c = 0; c < 3; ++c)
          row[x][c] = cv::saturate_cast<uchar>((1 - r) * row[x][c] + r * mr[x][c]);
      }
    }
  }

  cv::Mat Render(const RenderRequest& req, FrameTruth* truth) {
    cv::Mat mirror;
    if (world.scene.lighting.floor_mirror > 0) mirror = RenderMirror(req.pose);
    std::fill(depth.begin(), depth.end(), kInf);
    std::fill(gid.begin(), gid.end(), -1);
    Rasterise(world.quads, req.pose, false);
    if (!world.glass.empty()) {
      std::fill(glass_depth.begin(), glass_depth.end(), kInf);
      Rasterise(world.glass, req.pose, true);
    }
    cv::Mat img(ch, cw, CV_8UC3);
    Shade(req.pose, &img);
    if (!mirror.empty()) BlendMirror(mirror, &img);
    if (!world.glass.empty()) ShadeGlass(req.pose, &img);
    std::vector<Return> returns;
    if (req.rig.laser_on) {
      returns = LaserReturns(req.pose);
      DrawStripe(returns, &img);
    }
    if (truth) {
      truth->chair = req.chair;
      truth->rig = req.rig;
      truth->frame = req.frame;
      truth->objects.clear();
      FillObjectTruth(req.pose, &truth->objects);
      truth->laser = LaserTruth();
      if (req.rig.laser_on) FillLaserTruth(returns, &truth->laser);
    }
    Sensor(req, &img);
    return img;
  }
};

Renderer::Renderer(const World& world) : impl_(std::make_unique<Impl>(world)) {}
Renderer::~Renderer() = default;
cv::Mat Renderer::Render(const RenderRequest& request, FrameTruth* truth) {
  return impl_->Render(request, truth);
}
const Intrinsics& Renderer::intrinsics() const { return impl_->k; }
const World& Renderer::world() const { return impl_->world; }

}  // namespace lintel::sim
