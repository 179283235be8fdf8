#include "labeling/hand_renderer.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <omp.h>

namespace hf::labeling {

HandRenderer::HandRenderer(std::shared_ptr<const hand::HandKinematics> kinematics)
    : kinematics_(std::move(kinematics)),
      scene_(kinematics_->rig().mesh.vertex_count(), kinematics_->rig().mesh.triangles) {
  // The first commit builds the BVH on the rest (open, flat) hand; every later pose refits it.
  // Building on a grasp or a fist instead costs rays/s (hf-label bench, synthetic poses): the open
  // hand's tree keeps fingers apart, which refitting preserves.
  set_pose(kinematics_->rest_pose());
}

void HandRenderer::set_pose(const hand::HandPose& pose) {
  pose_ = pose;
  kinematics_->forward(pose_, world_);
  kinematics_->skin_matrices(pose_, world_, skin_);
  kinematics_->skin_into(skin_, scene_.vertices(), RayScene::kVertexStride);
  scene_.commit();
  ++pose_generation_;  // invalidates the cached projection
  posed_ = true;
}

Eigen::Vector3f HandRenderer::vertex(int v) const {
  const float* p = scene_.vertices() + static_cast<std::ptrdiff_t>(v) * RayScene::kVertexStride;
  return {p[0], p[1], p[2]};
}

std::pair<float, float> HandRenderer::depth_range_mm() const {
  const float* p = scene_.vertices();
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (int v = 0; v < scene_.vertex_count(); ++v) {
    const float z = p[v * RayScene::kVertexStride + 2];
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return {lo, hi};
}

PixelBox HandRenderer::projected_box(const datasets::Camera& c, int margin_px) const {
  const PixelBox whole{0, 0, c.width_px, c.height_px};
  if (!project_vertices(c)) return whole;  // part of the mesh at or behind the camera plane
  float umin = std::numeric_limits<float>::max(), vmin = umin, umax = std::numeric_limits<float>::lowest(), vmax = umax;
  for (std::size_t k = 0; k < uv_.size(); k += 2) {
    umin = std::min(umin, uv_[k]);
    umax = std::max(umax, uv_[k]);
    vmin = std::min(vmin, uv_[k + 1]);
    vmax = std::max(vmax, uv_[k + 1]);
  }
  // Pixel (u, v) is the ray through the integer coordinates, so the box spans floor..ceil.
  PixelBox b;
  b.u0 = std::clamp(static_cast<int>(std::floor(umin)) - margin_px, 0, c.width_px);
  b.v0 = std::clamp(static_cast<int>(std::floor(vmin)) - margin_px, 0, c.height_px);
  b.u1 = std::clamp(static_cast<int>(std::ceil(umax)) + 1 + margin_px, 0, c.width_px);
  b.v1 = std::clamp(static_cast<int>(std::ceil(vmax)) + 1 + margin_px, 0, c.height_px);
  return b;
}

std::vector<std::uint8_t> HandRenderer::occupied_blocks(const datasets::Camera& c, const PixelBox& box) const {
  std::vector<std::uint8_t> occ;
  mark_occupied_blocks(c, box, occ);
  return occ;
}

namespace {
// floor and ceil to int without a libm call (std::floor is a function call without SSE4.1, and
// this runs four times per triangle per frame); exact for |x| < 2^31.
int floor_int(float x) {
  const int i = static_cast<int>(x);
  return i - (static_cast<float>(i) > x);
}
int ceil_int(float x) {
  const int i = static_cast<int>(x);
  return i + (static_cast<float>(i) < x);
}

// The pixel centres (integer coordinates) within m of the bounding box of the projected triangle
// (a, b, q), clipped to `box`: the only pixels whose rays can hit it. Empty when there are none.
PixelBox centres_near(const float* a, const float* b, const float* q, const PixelBox& box, float m) {
  PixelBox r;
  r.u0 = std::max(box.u0, ceil_int(std::min(std::min(a[0], b[0]), q[0]) - m));
  r.u1 = std::min(box.u1, floor_int(std::max(std::max(a[0], b[0]), q[0]) + m) + 1);
  r.v0 = std::max(box.v0, ceil_int(std::min(std::min(a[1], b[1]), q[1]) - m));
  r.v1 = std::min(box.v1, floor_int(std::max(std::max(a[1], b[1]), q[1]) + m) + 1);
  return r;
}
}  // namespace

void HandRenderer::mark_occupied_blocks(const datasets::Camera& c, const PixelBox& box, std::vector<std::uint8_t>& occ) const {
  const int rows = (box.v1 - box.v0 + 3) / 4, cols = (box.u1 - box.u0 + 3) / 4;
  if (!project_vertices(c)) {  // part of the mesh at or behind the camera: every block
    occ.assign(static_cast<std::size_t>(rows) * cols, 1);
    return;
  }
  // A pixel's ray can only hit a triangle whose projection holds the pixel centre (integer
  // coordinates), up to float rounding in the projection and in Embree's test (~1e-4 px; the margin
  // is kCoverageMarginPx). Per triangle: the pixel centres inside its margin-grown bounding box and
  // the 4x4 blocks they fall in; rays are cast only in marked blocks. Growing the box by a whole
  // pixel casts more packets that hit nothing; testing each block against the triangle's edges as
  // well casts fewer but costs more instructions than it saves in Embree, where a packet that misses
  // everything is cheap (README.md, Performance: the callgrind comparison).
  occ.assign(static_cast<std::size_t>(rows) * cols, 0);
  const Eigen::Matrix3Xi& tri = rig().mesh.triangles;
  const float* uv = uv_.data();
  const int* idx = tri.data();
  const float m = kCoverageMarginPx;
  for (int t = 0; t < tri.cols(); ++t, idx += 3) {
    const PixelBox near = centres_near(uv + 2 * idx[0], uv + 2 * idx[1], uv + 2 * idx[2], box, m);
    if (near.empty()) continue;  // no pixel centre near the triangle
    const int c0 = (near.u0 - box.u0) / 4, c1 = (near.u1 - 1 - box.u0) / 4;
    // A triangle spans one or two blocks each way: a plain loop, not a memset call per row.
    for (int r = (near.v0 - box.v0) / 4; r <= (near.v1 - 1 - box.v0) / 4; ++r) {
      std::uint8_t* row = occ.data() + static_cast<std::size_t>(r) * cols;
      for (int col = c0; col <= c1; ++col) row[col] = 1;
    }
  }
}

int fill_block_packet(const datasets::Camera& c, const PixelBox& box, int u0, int v0, float t_far, RayPacket& p) {
  int n = 0;
  const float fx = static_cast<float>(c.fx_px), fy = static_cast<float>(c.fy_px);
  const float cx = static_cast<float>(c.cx_px), cy = static_cast<float>(c.cy_px);
  const float ysign = c.y_up ? -1.0f : 1.0f;
  for (int i = 0; i < RayPacket::kLanes; ++i) {
    const int u = u0 + i % 4, v = v0 + i / 4;
    const bool in = u >= box.u0 && u < box.u1 && v >= box.v0 && v < box.v1;
    p.active[i] = in;
    p.org_x[i] = p.org_y[i] = p.org_z[i] = 0.0f;
    // Direction with z = 1 (Camera::ray_direction in float): the hit distance is the depth.
    p.dir_x[i] = (static_cast<float>(u) - cx) / fx;
    p.dir_y[i] = ysign * (static_cast<float>(v) - cy) / fy;
    p.dir_z[i] = 1.0f;
    p.t[i] = t_far;
    n += in;
  }
  return n;
}

namespace {
// render()'s ray list holds pixels as (v << 16) | u rather than v * width + u: recovering u and v
// from the latter took an integer division per lane when filling a packet and another per hit when
// writing it; -1 is an inactive lane.
constexpr int kPackShift = 16;
std::int32_t pack_pixel(int u, int v) { return (v << kPackShift) | u; }
int packed_u(std::int32_t e) { return e & ((1 << kPackShift) - 1); }
int packed_v(std::int32_t e) { return e >> kPackShift; }

// Fills a packet with the rays of up to 16 packed pixels; lane i is pixels[i], lanes from `count` on
// and entries < 0 are inactive (they repeat an active ray so that the packet stays tight).
// dir_x[u] and dir_y[v] hold the same float expressions as fill_block_packet, computed once per
// column and row: a pixel's ray does not depend on its packet.
int fill_packed_packet(const float* dir_x, const float* dir_y, const std::int32_t* pixels, int count, float t_far,
                       RayPacket& p) {
  std::int32_t fallback = -1;  // inactive lanes repeat an active ray so that the packet stays tight
  for (int i = 0; i < count && fallback < 0; ++i) fallback = pixels[i];
  int active = 0;
  for (int i = 0; i < RayPacket::kLanes; ++i) {
    const bool on = i < count && pixels[i] >= 0;
    const std::int32_t e = on ? pixels[i] : std::max(fallback, 0);
    p.active[i] = on;
    active += on;
    p.org_x[i] = p.org_y[i] = p.org_z[i] = 0.0f;
    p.dir_x[i] = dir_x[packed_u(e)];
    p.dir_y[i] = dir_y[packed_v(e)];
    p.dir_z[i] = 1.0f;
    p.t[i] = t_far;
  }
  return active;
}
}  // namespace

bool HandRenderer::project_vertices(const datasets::Camera& c) const {
  // One projection per pose and camera, shared by the box, the block culling and the coverage test.
  if (projection_pose_ == pose_generation_ && projection_camera_ == c) return projection_ok_;
  const int n = scene_.vertex_count();
  const float* p = scene_.vertices();
  const float fx = static_cast<float>(c.fx_px), fy = static_cast<float>(c.fy_px);
  const float cx = static_cast<float>(c.cx_px), cy = static_cast<float>(c.cy_px);
  const float ysign = c.y_up ? -1.0f : 1.0f;
  uv_.resize(2 * static_cast<std::size_t>(n));
  projection_ok_ = true;
  for (int v = 0; v < n && projection_ok_; ++v) {
    const float* q = p + v * RayScene::kVertexStride;
    projection_ok_ = q[2] > 1.0f;
    const float inv_z = 1.0f / q[2];
    uv_[2 * v] = cx + fx * q[0] * inv_z;
    uv_[2 * v + 1] = cy + ysign * fy * q[1] * inv_z;
  }
  projection_pose_ = pose_generation_;
  projection_camera_ = c;
  return projection_ok_;
}

void HandRenderer::cover_pixels(const PixelBox& box, std::vector<std::uint8_t>& mask) const {
  const int bw = box.u1 - box.u0;
  mask.assign(static_cast<std::size_t>(box.area()), 0);
  const Eigen::Matrix3Xi& tri = rig().mesh.triangles;
  const float m = kCoverageMarginPx;
  for (int t = 0; t < tri.cols(); ++t) {
    const float* pa = uv_.data() + 2 * tri(0, t);
    const float* pb = uv_.data() + 2 * tri(1, t);
    const float* pq = uv_.data() + 2 * tri(2, t);
    const float ax = pa[0], ay = pa[1], bx = pb[0], by = pb[1], qx = pq[0], qy = pq[1];
    const PixelBox near = centres_near(pa, pb, pq, box, m);
    if (near.empty()) continue;
    const int u0 = near.u0, u1 = near.u1 - 1, v0 = near.v0, v1 = near.v1 - 1;  // inclusive
    // A triangle whose grown box holds one pixel centre covers it (the box is within the margin of
    // the triangle only when the triangle is that small: mark it; the ray decides).
    if (u0 == u1 && v0 == v1) {
      mask[static_cast<std::size_t>(v0 - box.v0) * bw + (u0 - box.u0)] = 1;
      continue;
    }
    // Edge functions e_i(p) = cross(edge_i, p - start_i), signed so that the inside is positive; a
    // centre counts when it lies inside or within m of every edge line (e_i >= -m |edge_i|). On a
    // pixel row each e_i is linear in u, so the covered centres form one interval per row, found
    // from the three bounds (a scanline instead of an edge test per pixel of the box).
    // A (nearly) edge-on triangle has no reliable inside: all its box's pixels count.
    const float xs[3] = {ax, bx, qx}, ys[3] = {ay, by, qy};
    const float area2 = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax);
    float dx[3], dy[3], lim[3], longest = 1e-6f;
    for (int e = 0; e < 3; ++e) {
      dx[e] = xs[(e + 1) % 3] - xs[e];
      dy[e] = ys[(e + 1) % 3] - ys[e];
      const float len = std::sqrt(dx[e] * dx[e] + dy[e] * dy[e]);
      lim[e] = -m * len;
      longest = std::max(longest, len);
    }
    const bool edge_on = std::abs(area2) <= 1e-3f * longest;
    const float sgn = area2 >= 0 ? 1.0f : -1.0f;
    for (int v = v0; v <= v1; ++v) {
      std::uint8_t* row = mask.data() + static_cast<std::size_t>(v - box.v0) * bw - box.u0;
      const float py = static_cast<float>(v);
      float lo = static_cast<float>(u0), hi = static_cast<float>(u1);
      if (!edge_on) {
        for (int e = 0; e < 3; ++e) {
          // sgn * (dx (py - y) - dy (u - x)) >= lim  <=>  slope * u >= rhs
          const float slope = -sgn * dy[e];
          const float rhs = lim[e] - sgn * (dx[e] * (py - ys[e]) + dy[e] * xs[e]);
          if (slope > 0) lo = std::max(lo, rhs / slope);
          else if (slope < 0) hi = std::min(hi, rhs / slope);
          else if (rhs > 0) hi = lo - 1;  // a horizontal edge with the row outside it
        }
      }
      if (lo > hi) continue;
      const int a = std::max(u0, ceil_int(lo)), b = std::min(u1, floor_int(hi));
      if (a <= b) std::memset(row + a, 1, static_cast<std::size_t>(b - a + 1));
    }
  }
}

std::vector<std::uint8_t> HandRenderer::covered_pixels(const datasets::Camera& c, const PixelBox& box) const {
  std::vector<std::uint8_t> mask;
  if (box.empty() || !project_vertices(c)) return mask;
  cover_pixels(box, mask);
  return mask;
}

void HandRenderer::recycle_normals(RenderedFrame& frame) const {
  if (frame.normals.empty()) return;
  normals_pool_ = std::move(frame.normals);
  frame.normals = {};
  pool_box_ = frame.normals_box;
  pool_width_px_ = frame.depth.empty() ? frame.parts.width_px : frame.depth.width();
}

void HandRenderer::prepare_directions(const datasets::Camera& c) const {
  if (directions_camera_ == c && !dir_x_.empty()) return;
  const float fx = static_cast<float>(c.fx_px), fy = static_cast<float>(c.fy_px);
  const float cx = static_cast<float>(c.cx_px), cy = static_cast<float>(c.cy_px);
  const float ysign = c.y_up ? -1.0f : 1.0f;
  dir_x_.resize(static_cast<std::size_t>(c.width_px));
  dir_y_.resize(static_cast<std::size_t>(c.height_px));
  for (int u = 0; u < c.width_px; ++u) dir_x_[u] = (static_cast<float>(u) - cx) / fx;
  for (int v = 0; v < c.height_px; ++v) dir_y_[v] = ysign * (static_cast<float>(v) - cy) / fy;
  directions_camera_ = c;
}

void HandRenderer::build_ray_list(const datasets::Camera& c, const RenderSettings& s, const PixelBox& box) const {
  const int block_rows = (box.v1 - box.v0 + 3) / 4, block_cols = (box.u1 - box.u0 + 3) / 4;
  // The rays to cast, as pixel indices in 4x4-block order (block rows top to bottom, blocks left to
  // right, lanes row-major inside a block), so that 16 consecutive ones are neighbours.
  const bool per_pixel = s.restrict_to_hand_box && s.pixel_coverage && project_vertices(c);
  std::vector<std::uint8_t>& occupied = occupied_;
  occupied.clear();
  if (s.restrict_to_hand_box && !per_pixel) mark_occupied_blocks(c, box, occupied);
  if (per_pixel) cover_pixels(box, mask_);
  const int bw = box.u1 - box.u0;
  pixels_.clear();
  for (int br = 0; br < block_rows; ++br) {
    const int v0 = box.v0 + 4 * br;
    for (int bc = 0; bc < block_cols; ++bc) {
      if (!occupied.empty() && !occupied[static_cast<std::size_t>(br) * block_cols + bc]) continue;
      const int u0 = box.u0 + 4 * bc;
      const std::size_t first = pixels_.size();
      if (!per_pixel) {
        // One packet per block, lanes outside the box inactive; a block's first pixel is always
        // inside the box, so the packet is never empty.
        pixels_.resize(first + RayPacket::kLanes);
        std::int32_t* lane = pixels_.data() + first;
        for (int i = 0; i < RayPacket::kLanes; ++i) {
          const int u = u0 + i % 4, v = v0 + i / 4;
          lane[i] = u < box.u1 && v < box.v1 ? pack_pixel(u, v) : -1;
        }
        continue;
      }
      bool any = false;
      for (int i = 0; i < RayPacket::kLanes; ++i) {
        const int u = u0 + i % 4, v = v0 + i / 4;
        const bool in = u < box.u1 && v < box.v1 &&
                        (!per_pixel || mask_[static_cast<std::size_t>(v - box.v0) * bw + (u - box.u0)]);
        any |= in;
        if (in) pixels_.push_back(pack_pixel(u, v));
        else if (!s.compact_lanes) pixels_.push_back(-1);  // lane i stays pixel i of the block
      }
      if (!any) pixels_.resize(first);  // no pixel of the block can be hit
      // Without compaction, or without per-pixel coverage, a packet is one block.
      else if (!per_pixel || !s.compact_lanes)
        while ((pixels_.size() - first) % RayPacket::kLanes != 0) pixels_.push_back(-1);
    }
  }
}

std::vector<RayPacket> HandRenderer::ray_packets(const datasets::Camera& c, const RenderSettings& s) const {
  const PixelBox box = s.restrict_to_hand_box ? projected_box(c, s.box_margin_px) : PixelBox{0, 0, c.width_px, c.height_px};
  std::vector<RayPacket> packets;
  if (box.empty()) return packets;
  build_ray_list(c, s, box);
  prepare_directions(c);
  const float t_far = static_cast<float>(s.max_depth_mm);
  for (std::size_t first = 0; first < pixels_.size(); first += RayPacket::kLanes) {
    RayPacket p;
    const int count = static_cast<int>(std::min<std::size_t>(RayPacket::kLanes, pixels_.size() - first));
    if (fill_packed_packet(dir_x_.data(), dir_y_.data(), pixels_.data() + first, count, t_far, p) > 0) packets.push_back(p);
  }
  return packets;
}

RenderedFrame HandRenderer::render(const datasets::Camera& c, const RenderSettings& s) const {
  if (c.width_px <= 0 || c.height_px <= 0) throw core::Error("render: the camera has no image size");
  if (c.width_px >= (1 << kPackShift) || c.height_px >= (1 << 15))
    throw core::Error("render: camera '" + c.name + "' is larger than 65535 x 32767 pixels");
  RenderedFrame out;
  out.depth = datasets::DepthImage(c.width_px, c.height_px);
  out.parts.width_px = c.width_px;
  out.parts.height_px = c.height_px;
  const std::size_t n = static_cast<std::size_t>(c.width_px) * c.height_px;
  out.parts.labels.assign(n, datasets::kBackgroundLabel);
  if (s.normals) {
    if (normals_pool_.size() == 3 * n && pool_width_px_ == c.width_px) {
      // The recycled buffer is 0 outside its last frame's box: clearing that box zeroes it all.
      out.normals = std::move(normals_pool_);
      for (int v = pool_box_.v0; v < pool_box_.v1 && !pool_box_.empty(); ++v)
        std::fill_n(out.normals.begin() + 3 * (static_cast<std::ptrdiff_t>(v) * c.width_px + pool_box_.u0),
                    3 * (pool_box_.u1 - pool_box_.u0), 0.0f);
    } else {
      out.normals.assign(3 * n, 0.0f);
    }
    normals_pool_ = {};
  }
  if (s.triangle_ids) out.triangle_ids.assign(n, -1);
  out.region = s.restrict_to_hand_box ? projected_box(c, s.box_margin_px) : PixelBox{0, 0, c.width_px, c.height_px};
  out.normals_box = out.region;
  if (out.region.empty()) return out;
  build_ray_list(c, s, out.region);
  prepare_directions(c);
  const float* dir_x = dir_x_.data();
  const float* dir_y = dir_y_.data();
  const float t_far = static_cast<float>(s.max_depth_mm);
  const auto& tri_part = rig().mesh.triangle_part;
  const std::int32_t* pixels = pixels_.data();
  const long long packets = static_cast<long long>((pixels_.size() + RayPacket::kLanes - 1) / RayPacket::kLanes);
  std::size_t rays = 0;
  // Inside a caller's parallel region (one renderer per thread, frames in parallel) this loop runs
  // on the calling thread without opening a region of its own.
#pragma omp parallel for schedule(dynamic, 8) reduction(+ : rays) if (!omp_in_parallel() && packets >= 64)
  for (long long pk = 0; pk < packets; ++pk) {
    RayPacket p;
    const std::size_t first = static_cast<std::size_t>(pk) * RayPacket::kLanes;
    const int count = static_cast<int>(std::min<std::size_t>(RayPacket::kLanes, pixels_.size() - first));
    const int active = fill_packed_packet(dir_x, dir_y, pixels + first, count, t_far, p);
    if (active == 0) continue;
    rays += static_cast<std::size_t>(active);
    scene_.intersect(p, s.packet_width);
    for (int i = 0; i < count; ++i) {
      if (pixels[first + i] < 0 || p.triangle[i] < 0) continue;
      const int u = packed_u(pixels[first + i]), v = packed_v(pixels[first + i]);
      const std::size_t k = static_cast<std::size_t>(v) * c.width_px + u;
      out.depth.set(u, v, p.t[i]);
      out.parts.labels[k] = tri_part[p.triangle[i]];
      if (s.triangle_ids) out.triangle_ids[k] = p.triangle[i];
      if (s.normals) {
        Eigen::Vector3f nrm(p.normal_x[i], p.normal_y[i], p.normal_z[i]);
        const Eigen::Vector3f d(p.dir_x[i], p.dir_y[i], p.dir_z[i]);
        if (nrm.dot(d) > 0) nrm = -nrm;  // face the camera whichever way the triangle winds
        nrm.normalize();
        out.normals[3 * k] = nrm.x();
        out.normals[3 * k + 1] = nrm.y();
        out.normals[3 * k + 2] = nrm.z();
      }
    }
  }
  out.rays_cast = rays;
  return out;
}

}  // namespace hf::labeling
