#include "labeling/depth_noise.hpp"

#include "datasets/error.hpp"
#include "models/hand/hand_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <fmt/format.h>
#include <numbers>

namespace hf {

DepthNoiseSettings DepthNoiseSettings::preset(const std::string& model) {
  DepthNoiseSettings s;
  s.model = model;
  if (model == "tof" || model == "none") return s;
  if (model == "structured_light") {
    s.sigma_base_mm = 0.5;
    s.sigma_quadratic_mm = 1.4;  // Khoshelham & Oude Elberink: about 1.4 mm at 1 m, growing with z^2
    s.grazing_angle_deg = 75.0;
    s.edge_drop_probability = 0.5;  // projector shadows at depth jumps
    s.flying_pixel_probability = 0.05;
    return s;
  }
  throw Error(fmt::format("noise: unknown model '{}' (known: tof, structured_light, none)", model));
}

std::string default_noise_model(const Camera& c) { return c.name == "nyu" ? "structured_light" : "tof"; }

nlohmann::json DepthNoiseSettings::to_json() const {
  return {{"model", model},
          {"sigma_base_mm", sigma_base_mm},
          {"sigma_quadratic_mm", sigma_quadratic_mm},
          {"quantisation_mm", quantisation_mm},
          {"disparity_step_px", disparity_step_px},
          {"baseline_mm", baseline_mm},
          {"grazing_angle_deg", grazing_angle_deg},
          {"grazing_drop_probability", grazing_drop_probability},
          {"edge_jump_mm", edge_jump_mm},
          {"edge_drop_probability", edge_drop_probability},
          {"flying_pixel_probability", flying_pixel_probability},
          {"flying_pixel_spread_mm", flying_pixel_spread_mm},
          {"dropout_probability", dropout_probability}};
}

void DepthNoiseSettings::validate() const {
  preset(model);
  auto prob = [](double p, const char* name) {
    if (!(p >= 0 && p <= 1)) throw Error(fmt::format("noise: {} = {} is not a probability", name, p));
  };
  prob(grazing_drop_probability, "grazing_drop_probability");
  prob(edge_drop_probability, "edge_drop_probability");
  prob(flying_pixel_probability, "flying_pixel_probability");
  prob(dropout_probability, "dropout_probability");
  if (sigma_base_mm < 0 || sigma_quadratic_mm < 0) throw Error("noise: sigma_base_mm and sigma_quadratic_mm must be >= 0");
  if (quantisation_mm < 0 || disparity_step_px < 0 || baseline_mm <= 0)
    throw Error("noise: quantisation_mm and disparity_step_px must be >= 0 and baseline_mm > 0");
  if (grazing_angle_deg <= 0 || grazing_angle_deg > 90) throw Error("noise: grazing_angle_deg must lie in (0, 90]");
  if (edge_jump_mm <= 0) throw Error("noise: edge_jump_mm must be > 0");
}

namespace {

// std::round (halves away from zero) without the libm call it is on baseline x86-64 (no SSE4.1
// roundsd): the same value bit for bit, signed zeros included; it ran once per hand pixel.
double round_half_away(double x) {
  if (!(std::abs(x) < 0x1p52)) return std::round(x);  // large, inf, nan: already integral or special
  const double t = static_cast<double>(static_cast<std::int64_t>(x));  // exact truncation here
  // Branch-free: the fraction is noise, so a branch on it would be mispredicted half the time.
  const double bump = static_cast<double>(std::abs(x - t) >= 0.5);
  return std::copysign(t + std::copysign(bump, x), x);
}

// The noise of one frame. `unit_rays` holds each pixel's unit view ray (DepthNoiseModel) or is null,
// then the ray is computed where the grazing test needs it; both give the same bits.
void apply_noise(const DepthNoiseSettings& s, const Camera& c, const double* unit_rays, const std::vector<float>& normals,
                 FrameRng& rng, DepthImage& depth, PartLabelImage* parts) {
  if (s.model == "none") return;
  const int w = depth.width(), h = depth.height();
  // Only the box around the valid pixels is visited, and only it is kept noise-free for the edge and
  // flying-pixel tests (0 = no reading, as in DepthImage). memchr / memrchr: most rows are empty.
  int u0 = w, u1 = 0, v0 = h, v1 = 0;
  const std::span<const std::uint8_t> mask = depth.valid_mask();
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* row = mask.data() + static_cast<std::size_t>(v) * w;
    const void* first = std::memchr(row, 1, static_cast<std::size_t>(w));
    if (!first) continue;
    const void* last = memrchr(row, 1, static_cast<std::size_t>(w));
    u0 = std::min(u0, static_cast<int>(static_cast<const std::uint8_t*>(first) - row));
    u1 = std::max(u1, static_cast<int>(static_cast<const std::uint8_t*>(last) - row) + 1);
    v0 = std::min(v0, v);
    v1 = v + 1;
  }
  if (u1 <= u0) return;
  const int bu0 = std::max(0, u0 - 1), bv0 = std::max(0, v0 - 1), bu1 = std::min(w, u1 + 1), bv1 = std::min(h, v1 + 1);
  const int bw = bu1 - bu0;
  // Scratch reused by the thread across frames (a frame's box is a few ten kB).
  thread_local std::vector<float> clean;
  clean.resize(static_cast<std::size_t>(bw) * (bv1 - bv0));
  const float* depth_rows = depth.depth_mm().data();
  for (int v = bv0; v < bv1; ++v)
    std::memcpy(clean.data() + static_cast<std::size_t>(v - bv0) * bw, depth_rows + static_cast<std::size_t>(v) * w + bu0,
                sizeof(float) * static_cast<std::size_t>(bw));
  // A local pointer: the thread_local vector's members could alias the image writes below, which
  // would make the compiler reload them on every read.
  const float* const clean_px = clean.data();
  auto clean_at = [=](int u, int v) { return clean_px[static_cast<std::size_t>(v - bv0) * bw + (u - bu0)]; };
  const bool sl = s.model == "structured_light";
  const double cos_grazing = std::cos(s.grazing_angle_deg * std::numbers::pi / 180.0);
  const bool grazing = !normals.empty();
  auto relabel = [&](int u, int v, std::uint8_t l) {
    if (parts) parts->labels[static_cast<std::size_t>(v) * w + u] = l;
  };
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) {
      if (!(clean_at(u, v) > 0)) continue;
      const float z = clean_at(u, v);
      if (s.dropout_probability > 0 && rng.bernoulli(s.dropout_probability)) {
        depth.invalidate(u, v);
        relabel(u, v, kBackgroundLabel);
        continue;
      }
      if (grazing) {
        const std::size_t k = 3 * (static_cast<std::size_t>(v) * w + u);
        // A zero normal (no surface was rendered there) never drops: the angle is only computed
        // for real normals; the draw below happens under the same conditions as before.
        if (normals[k + 2] != 0.0f) {
          Eigen::Vector3d ray;
          if (unit_rays) ray = Eigen::Vector3d(unit_rays[k], unit_rays[k + 1], unit_rays[k + 2]);
          else ray = c.ray_direction(u, v).normalized();
          const double cosang = -(normals[k] * ray.x() + normals[k + 1] * ray.y() + normals[k + 2] * ray.z());
          if (cosang < cos_grazing && rng.bernoulli(s.grazing_drop_probability)) {
            depth.invalidate(u, v);
            relabel(u, v, kBackgroundLabel);
            continue;
          }
        }
      }
      // Largest jump to a farther 4-neighbour (a missing neighbour counts as the far side).
      float far_jump = 0;
      bool far_missing = false;
      constexpr int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int n = 0; n < 4; ++n) {
        const int uu = u + du[n], vv = v + dv[n];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const float zz = clean_at(uu, vv);
        if (!(zz > 0)) {
          far_missing = true;
          continue;
        }
        far_jump = std::max(far_jump, zz - z);
      }
      float zn = z;
      if (far_missing || far_jump > s.edge_jump_mm) {
        if (rng.bernoulli(s.edge_drop_probability)) {
          depth.invalidate(u, v);
          relabel(u, v, kBackgroundLabel);
          continue;
        }
        if (rng.bernoulli(s.flying_pixel_probability)) {
          const float reach = far_jump > s.edge_jump_mm ? far_jump : static_cast<float>(s.flying_pixel_spread_mm);
          zn = z + static_cast<float>(rng.uniform(0.15, 0.85)) * reach;
          relabel(u, v, kUnlabelledLabel);
        }
      }
      const double zm = zn / 1000.0;
      zn += static_cast<float>(s.sigma_base_mm + s.sigma_quadratic_mm * zm * zm) * rng.fast_normal();
      const double step = sl ? zn * zn * s.disparity_step_px / (c.fx_px * s.baseline_mm) : s.quantisation_mm;
      if (step > 0) zn = static_cast<float>(round_half_away(zn / step) * step);
      if (zn > 0) depth.set(u, v, zn);
      else depth.invalidate(u, v);
    }
}

}  // namespace

void apply_depth_noise(const DepthNoiseSettings& s, const Camera& c, const std::vector<float>& normals, FrameRng& rng,
                       DepthImage& depth, PartLabelImage* parts) {
  apply_noise(s, c, nullptr, normals, rng, depth, parts);
}

DepthNoiseModel::DepthNoiseModel(DepthNoiseSettings settings, const Camera& camera)
    : settings_(std::move(settings)), camera_(camera) {
  if (settings_.model == "none" || camera_.width_px <= 0 || camera_.height_px <= 0) return;
  unit_rays_.resize(3 * static_cast<std::size_t>(camera_.width_px) * camera_.height_px);
  for (int v = 0; v < camera_.height_px; ++v)
    for (int u = 0; u < camera_.width_px; ++u) {
      const Eigen::Vector3d ray = camera_.ray_direction(u, v).normalized();
      double* out = unit_rays_.data() + 3 * (static_cast<std::size_t>(v) * camera_.width_px + u);
      out[0] = ray.x();
      out[1] = ray.y();
      out[2] = ray.z();
    }
}

void DepthNoiseModel::apply(const std::vector<float>& normals, FrameRng& rng, DepthImage& depth, PartLabelImage* parts) const {
  if (settings_.model == "none") return;
  if (depth.width() != camera_.width_px || depth.height() != camera_.height_px)
    throw Error(fmt::format("noise: depth image {}x{} does not match camera '{}' ({}x{})", depth.width(), depth.height(),
                            camera_.name, camera_.width_px, camera_.height_px));
  apply_noise(settings_, camera_, unit_rays_.data(), normals, rng, depth, parts);
}

}  // namespace hf
