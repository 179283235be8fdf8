#include "labeling/depth_noise.hpp"

#include "datasets/core/error.hpp"
#include "datasets/hand_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <fmt/format.h>
#include <numbers>

namespace hf::labeling {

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
  throw core::Error(fmt::format("noise: unknown model '{}' (known: tof, structured_light, none)", model));
}

std::string default_noise_model(const datasets::Camera& c) { return c.name == "nyu" ? "structured_light" : "tof"; }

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
    if (!(p >= 0 && p <= 1)) throw core::Error(fmt::format("noise: {} = {} is not a probability", name, p));
  };
  prob(grazing_drop_probability, "grazing_drop_probability");
  prob(edge_drop_probability, "edge_drop_probability");
  prob(flying_pixel_probability, "flying_pixel_probability");
  prob(dropout_probability, "dropout_probability");
  if (sigma_base_mm < 0 || sigma_quadratic_mm < 0) throw core::Error("noise: sigma_base_mm and sigma_quadratic_mm must be >= 0");
  if (quantisation_mm < 0 || disparity_step_px < 0 || baseline_mm <= 0)
    throw core::Error("noise: quantisation_mm and disparity_step_px must be >= 0 and baseline_mm > 0");
  if (grazing_angle_deg <= 0 || grazing_angle_deg > 90) throw core::Error("noise: grazing_angle_deg must lie in (0, 90]");
  if (edge_jump_mm <= 0) throw core::Error("noise: edge_jump_mm must be > 0");
}

namespace {

// Depth in steps, rounded to the nearest step (halves up), times step. Only positive depths are kept
// (a result <= 0 becomes invalid), so non-positive inputs may map to 0. In float: x + 0.5 may round
// within one float ulp (~1e-5 mm at hand depths) of a half step, which no sensor model can tell apart,
// and the conversions to and from double sat on the per-pixel dependency chain.
float quantise(float x_steps, float step) {
  if (!(x_steps < 0x1p30f)) return x_steps * step;  // steps far below a float's resolution of the depth
  return x_steps > 0 ? static_cast<float>(static_cast<std::int32_t>(x_steps + 0.5f)) * step : 0.0f;
}

// The noise of one frame. `ray_x[u]`, `ray_y[v]` give pixel (u, v)'s view ray (ray_x, ray_y, 1)
// (Camera::ray_direction) for the grazing test.
void apply_noise(const DepthNoiseSettings& s, const datasets::Camera& c, const float* ray_x, const float* ray_y, core::FrameRandomStream& frame_rng,
                 datasets::DepthImage& depth, datasets::PartLabelImage* parts) {
  if (s.model == "none") return;
  const int w = depth.width(), h = depth.height();
  // Only the box around the valid pixels is visited, and only it is kept noise-free for the edge and
  // flying-pixel tests (0 = no reading, as in DepthImage). memchr / memrchr: most rows are empty.
  // Each row's span of valid pixels [span_begin, span_end) is kept for the visit below (the box of a
  // diagonal forearm is mostly empty); no row changes before it is visited.
  int u0 = w, u1 = 0, v0 = h, v1 = 0;
  const std::span<const std::uint8_t> mask = depth.valid_mask();
  thread_local std::vector<int> span_begin, span_end;  // scratch reused by the thread across frames
  span_begin.assign(static_cast<std::size_t>(h), 0);
  span_end.assign(static_cast<std::size_t>(h), 0);
  for (int v = 0; v < h; ++v) {
    const std::uint8_t* row = mask.data() + static_cast<std::size_t>(v) * w;
    const void* first = std::memchr(row, 1, static_cast<std::size_t>(w));
    if (!first) continue;
    const void* last = memrchr(row, 1, static_cast<std::size_t>(w));
    span_begin[v] = static_cast<int>(static_cast<const std::uint8_t*>(first) - row);
    span_end[v] = static_cast<int>(static_cast<const std::uint8_t*>(last) - row) + 1;
    u0 = std::min(u0, span_begin[v]);
    u1 = std::max(u1, span_end[v]);
    v0 = std::min(v0, v);
    v1 = v + 1;
  }
  if (u1 <= u0) return;
  // The clean depth of the box grown by one pixel on every side: 0 where the image has no reading,
  // kOutside beyond the image border (a neighbour that does not exist is neither missing nor far).
  constexpr float kOutside = -1.0f;
  const int pw = (u1 - u0) + 2, ph = (v1 - v0) + 2;
  thread_local std::vector<float> clean;  // scratch reused by the thread across frames
  clean.resize(static_cast<std::size_t>(pw) * ph);
  const float* depth_rows = depth.depth_mm().data();
  // Every cell is written once: image rows are copied, cells beyond the image border set to kOutside.
  for (int pv = 0; pv < ph; ++pv) {
    const int v = v0 - 1 + pv;
    float* row = clean.data() + static_cast<std::size_t>(pv) * pw;
    if (v < 0 || v >= h) {
      std::fill_n(row, pw, kOutside);
      continue;
    }
    const int a = std::max(0, u0 - 1), b = std::min(w, u1 + 1);
    if (a > u0 - 1) row[0] = kOutside;
    if (b < u1 + 1) row[pw - 1] = kOutside;
    std::memcpy(row + (a - u0 + 1), depth_rows + static_cast<std::size_t>(v) * w + a, sizeof(float) * static_cast<std::size_t>(b - a));
  }
  // A local pointer: the thread_local vector's members could alias the image writes below, which
  // would make the compiler reload them on every read.
  const float* const clean_px = clean.data();
  const bool sl = s.model == "structured_light";
  // Grazing: the surface normal n (from the clean depth's own gradient, below) and the view ray d
  // are more than the limit apart when |n.d| < cos(limit) |n| |d|, compared squared.
  const float cos_grazing = static_cast<float>(std::cos(s.grazing_angle_deg * std::numbers::pi / 180.0));
  const float cos2_grazing = cos_grazing * cos_grazing;
  const bool grazing = s.grazing_drop_probability > 0;
  // The view ray's x and y change per pixel step (1/fx, +-1/fy), from the tables themselves.
  const float x_step = w > 1 ? ray_x[1] - ray_x[0] : 0.0f, y_step = h > 1 ? ray_y[1] - ray_y[0] : 0.0f;
  const std::uint64_t dropout = core::FrameRandomStream::threshold53(s.dropout_probability);
  const std::uint64_t grazing_drop = core::FrameRandomStream::threshold53(s.grazing_drop_probability);
  const std::uint64_t edge_drop = core::FrameRandomStream::threshold53(s.edge_drop_probability);
  const std::uint64_t flying = core::FrameRandomStream::threshold53(s.flying_pixel_probability);
  const bool any_dropout = s.dropout_probability > 0;
  const float edge_jump = static_cast<float>(s.edge_jump_mm), spread = static_cast<float>(s.flying_pixel_spread_mm);
  const float sigma_base = static_cast<float>(s.sigma_base_mm), sigma_quadratic = static_cast<float>(s.sigma_quadratic_mm);
  const double sl_step_per_mm2 = s.disparity_step_px / (c.fx_px * s.baseline_mm);
  const float tof_step = static_cast<float>(s.quantisation_mm), tof_steps_per_mm = tof_step > 0 ? 1.0f / tof_step : 0.0f;
  std::uint8_t* labels = parts ? parts->labels.data() : nullptr;
  // A local copy of the generator: the label and mask writes go through byte pointers, which may
  // alias anything, so the caller's generator would be reloaded and stored around every draw.
  core::FrameRandomStream rng = frame_rng;
  auto relabel = [&](int u, int v, std::uint8_t l) {
    if (labels) labels[static_cast<std::size_t>(v) * w + u] = l;
  };
  for (int v = v0; v < v1; ++v) {
    const float* mid = clean_px + static_cast<std::size_t>(v - v0 + 1) * pw + 1 - u0;  // mid[u] = clean depth at (u, v)
    const float* up = mid - pw;
    const float* down = mid + pw;
    const float ry = ray_y[v];
    for (int u = span_begin[v], ub = span_end[v]; u < ub; ++u) {
      const float z = mid[u];
      if (!(z > 0)) continue;
      if (any_dropout && rng.bernoulli53(dropout)) {
        depth.invalidate(u, v);
        relabel(u, v, datasets::kBackgroundLabel);
        continue;
      }
      const float zr = mid[u + 1], zl = mid[u - 1], zd = down[u], zu = up[u];
      if (grazing) {
        // The measured surface's normal from back-projected neighbours P = z d, d = (x, y, 1): central
        // differences where both neighbours are within edge_jump_mm, otherwise one-sided towards the
        // neighbour nearer in depth (the side of the same surface: a steep surface's steps exceed the
        // jump on both sides alike); a pixel with no valid neighbour in u or in v is not tested.
        // Along u, the tangent is T_u = du d + a e_x (du the depth difference, a the summed neighbour
        // depths times the ray's x step per pixel); along v, T_v = dv d + b e_y. Their cross product
        // is n = (-du b, -a dv, du b x + a dv y + a b), with n.d = a b: the angle to the ray passes the
        // limit when (a b)^2 < cos^2(limit) |n|^2 |d|^2.
        bool r_ok = zr > 0, l_ok = zl > 0, d_ok = zd > 0, u_ok = zu > 0;
        if (r_ok && l_ok && std::max(std::abs(zr - z), std::abs(zl - z)) > edge_jump)
          (std::abs(zr - z) <= std::abs(zl - z) ? l_ok : r_ok) = false;
        if (d_ok && u_ok && std::max(std::abs(zd - z), std::abs(zu - z)) > edge_jump)
          (std::abs(zd - z) <= std::abs(zu - z) ? u_ok : d_ok) = false;
        if ((r_ok || l_ok) && (d_ok || u_ok)) {
          const float du = (r_ok ? zr : z) - (l_ok ? zl : z);
          const float a = ((r_ok ? zr : 0.0f) + (l_ok ? zl : 0.0f)) * x_step;
          const float dv = (d_ok ? zd : z) - (u_ok ? zu : z);
          const float b = ((d_ok ? zd : 0.0f) + (u_ok ? zu : 0.0f)) * y_step;
          const float rx = ray_x[u];
          const float p = du * b, q = a * dv, r = a * b;
          const float m = p * rx + q * ry + r;
          const float n2 = p * p + q * q + m * m, d2 = rx * rx + ry * ry + 1.0f;
          if (r * r < cos2_grazing * n2 * d2 && rng.bernoulli53(grazing_drop)) {
            depth.invalidate(u, v);
            relabel(u, v, datasets::kBackgroundLabel);
            continue;
          }
        }
      }
      // Largest jump to a farther 4-neighbour (a missing neighbour counts as the far side).
      float far_jump = 0;
      bool far_missing = false;
      for (const float zz : {zr, zl, zd, zu}) {
        far_missing |= zz == 0.0f;
        far_jump = std::max(far_jump, zz > 0 ? zz - z : 0.0f);
      }
      float zn = z;
      if (far_missing || far_jump > edge_jump) {
        if (rng.bernoulli53(edge_drop)) {
          depth.invalidate(u, v);
          relabel(u, v, datasets::kBackgroundLabel);
          continue;
        }
        if (rng.bernoulli53(flying)) {
          const float reach = far_jump > edge_jump ? far_jump : spread;
          zn = z + static_cast<float>(rng.uniform(0.15, 0.85)) * reach;
          relabel(u, v, datasets::kUnlabelledLabel);
        }
      }
      const float zm = zn * 1e-3f;
      zn += (sigma_base + sigma_quadratic * zm * zm) * rng.fast_normal();
      if (sl) {  // the depth step of one disparity step grows with z^2
        const float step = static_cast<float>(static_cast<double>(zn) * zn * sl_step_per_mm2);
        if (step > 0) zn = quantise(zn / step, step);
      } else if (tof_step > 0) {
        zn = quantise(zn * tof_steps_per_mm, tof_step);
      }
      if (zn > 0) depth.set(u, v, zn);
      else depth.invalidate(u, v);
    }
  }
  frame_rng = rng;
}

}  // namespace

void apply_depth_noise(const DepthNoiseSettings& s, const datasets::Camera& c, core::FrameRandomStream& rng, datasets::DepthImage& depth, datasets::PartLabelImage* parts) {
  DepthNoiseModel(s, c).apply(rng, depth, parts);
}

DepthNoiseModel::DepthNoiseModel(DepthNoiseSettings settings, const datasets::Camera& camera)
    : settings_(std::move(settings)), camera_(camera) {
  if (camera_.width_px <= 0 || camera_.height_px <= 0) return;
  // Camera::ray_direction's x and y (z = 1), per column and per row.
  ray_x_.resize(static_cast<std::size_t>(camera_.width_px));
  ray_y_.resize(static_cast<std::size_t>(camera_.height_px));
  for (int u = 0; u < camera_.width_px; ++u) ray_x_[u] = static_cast<float>(camera_.ray_direction(u, 0).x());
  for (int v = 0; v < camera_.height_px; ++v) ray_y_[v] = static_cast<float>(camera_.ray_direction(0, v).y());
}

void DepthNoiseModel::apply(core::FrameRandomStream& rng, datasets::DepthImage& depth, datasets::PartLabelImage* parts) const {
  if (settings_.model == "none") return;
  if (depth.width() != camera_.width_px || depth.height() != camera_.height_px)
    throw core::Error(fmt::format("noise: depth image {}x{} does not match camera '{}' ({}x{})", depth.width(), depth.height(),
                            camera_.name, camera_.width_px, camera_.height_px));
  apply_noise(settings_, camera_, ray_x_.data(), ray_y_.data(), rng, depth, parts);
}

}  // namespace hf::labeling
