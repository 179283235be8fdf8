#include "labeling/hand_renderer.hpp"

#include "datasets/error.hpp"

#include <algorithm>
#include <cmath>

namespace hf {

HandRenderer::HandRenderer(std::shared_ptr<const HandKinematics> kinematics)
    : kinematics_(std::move(kinematics)),
      scene_(kinematics_->rig().mesh.vertex_count(), kinematics_->rig().mesh.triangles) {
  set_pose(kinematics_->rest_pose());
}

void HandRenderer::set_pose(const HandPose& pose) {
  pose_ = pose;
  kinematics_->forward(pose_, world_);
  kinematics_->skin_matrices(pose_, world_, skin_);
  kinematics_->skin_into(skin_, scene_.vertices(), RayScene::kVertexStride);
  scene_.commit();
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

PixelBox HandRenderer::projected_box(const Camera& c, int margin_px) const {
  const PixelBox whole{0, 0, c.width_px, c.height_px};
  const float* p = scene_.vertices();
  const float fx = static_cast<float>(c.fx_px), fy = static_cast<float>(c.fy_px);
  const float cx = static_cast<float>(c.cx_px), cy = static_cast<float>(c.cy_px);
  const float ysign = c.y_up ? -1.0f : 1.0f;
  float umin = std::numeric_limits<float>::max(), vmin = umin, umax = std::numeric_limits<float>::lowest(), vmax = umax;
  for (int v = 0; v < scene_.vertex_count(); ++v) {
    const float* q = p + v * RayScene::kVertexStride;
    if (q[2] <= 1.0f) return whole;  // part of the mesh at or behind the camera plane
    const float u = cx + fx * q[0] / q[2], w = cy + ysign * fy * q[1] / q[2];
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    vmin = std::min(vmin, w);
    vmax = std::max(vmax, w);
  }
  // Pixel (u, v) is the ray through the integer coordinates, so the box spans floor..ceil.
  PixelBox b;
  b.u0 = std::clamp(static_cast<int>(std::floor(umin)) - margin_px, 0, c.width_px);
  b.v0 = std::clamp(static_cast<int>(std::floor(vmin)) - margin_px, 0, c.height_px);
  b.u1 = std::clamp(static_cast<int>(std::ceil(umax)) + 1 + margin_px, 0, c.width_px);
  b.v1 = std::clamp(static_cast<int>(std::ceil(vmax)) + 1 + margin_px, 0, c.height_px);
  return b;
}

std::vector<std::uint8_t> HandRenderer::occupied_blocks(const Camera& c, const PixelBox& box) const {
  const int rows = (box.v1 - box.v0 + 3) / 4, cols = (box.u1 - box.u0 + 3) / 4;
  const int n = scene_.vertex_count();
  const float* p = scene_.vertices();
  const float fx = static_cast<float>(c.fx_px), fy = static_cast<float>(c.fy_px);
  const float cx = static_cast<float>(c.cx_px), cy = static_cast<float>(c.cy_px);
  const float ysign = c.y_up ? -1.0f : 1.0f;
  std::vector<float> uv(2 * static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const float* q = p + v * RayScene::kVertexStride;
    if (q[2] <= 1.0f) return std::vector<std::uint8_t>(static_cast<std::size_t>(rows) * cols, 1);  // behind the camera
    uv[2 * v] = cx + fx * q[0] / q[2];
    uv[2 * v + 1] = cy + ysign * fy * q[1] / q[2];
  }
  // A ray can only hit a triangle inside the triangle's projected bounding box: mark the 4x4 pixel
  // blocks each box touches (one pixel of margin for rounding), and cast rays only there.
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(rows) * cols, 0);
  const Eigen::Matrix3Xi& tri = rig().mesh.triangles;
  for (int t = 0; t < tri.cols(); ++t) {
    float umin = uv[2 * tri(0, t)], umax = umin, vmin = uv[2 * tri(0, t) + 1], vmax = vmin;
    for (int k = 1; k < 3; ++k) {
      umin = std::min(umin, uv[2 * tri(k, t)]);
      umax = std::max(umax, uv[2 * tri(k, t)]);
      vmin = std::min(vmin, uv[2 * tri(k, t) + 1]);
      vmax = std::max(vmax, uv[2 * tri(k, t) + 1]);
    }
    const int c0 = std::max(0, (static_cast<int>(std::floor(umin)) - 1 - box.u0) / 4);
    const int c1 = std::min(cols - 1, (static_cast<int>(std::ceil(umax)) + 1 - box.u0) / 4);
    const int r0 = std::max(0, (static_cast<int>(std::floor(vmin)) - 1 - box.v0) / 4);
    const int r1 = std::min(rows - 1, (static_cast<int>(std::ceil(vmax)) + 1 - box.v0) / 4);
    for (int r = r0; r <= r1; ++r)
      for (int col = c0; col <= c1; ++col) occ[static_cast<std::size_t>(r) * cols + col] = 1;
  }
  return occ;
}

int fill_block_packet(const Camera& c, const PixelBox& box, int u0, int v0, float t_far, RayPacket& p) {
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
    p.t_far[i] = t_far;
    n += in;
  }
  return n;
}

RenderedFrame HandRenderer::render(const Camera& c, const RenderSettings& s) const {
  if (c.width_px <= 0 || c.height_px <= 0) throw Error("render: the camera has no image size");
  RenderedFrame out;
  out.depth = DepthImage(c.width_px, c.height_px);
  out.parts.width_px = c.width_px;
  out.parts.height_px = c.height_px;
  const std::size_t n = static_cast<std::size_t>(c.width_px) * c.height_px;
  out.parts.labels.assign(n, kBackgroundLabel);
  if (s.normals) out.normals.assign(3 * n, 0.0f);
  if (s.triangle_ids) out.triangle_ids.assign(n, -1);
  out.region = s.restrict_to_hand_box ? projected_box(c, s.box_margin_px) : PixelBox{0, 0, c.width_px, c.height_px};
  if (out.region.empty()) return out;
  const PixelBox box = out.region;
  const int block_rows = (box.v1 - box.v0 + 3) / 4, block_cols = (box.u1 - box.u0 + 3) / 4;
  const std::vector<std::uint8_t> occupied = s.restrict_to_hand_box ? occupied_blocks(c, box) : std::vector<std::uint8_t>{};
  const float t_far = static_cast<float>(s.max_depth_mm);
  const auto& tri_part = rig().mesh.triangle_part;
  std::size_t rays = 0;
#pragma omp parallel for schedule(dynamic, 2) reduction(+ : rays)
  for (int br = 0; br < block_rows; ++br) {
    RayPacket p;
    const int v0 = box.v0 + 4 * br;
    for (int bc = 0; bc < block_cols; ++bc) {
      if (!occupied.empty() && !occupied[static_cast<std::size_t>(br) * block_cols + bc]) continue;
      const int u0 = box.u0 + 4 * bc;
      rays += fill_block_packet(c, box, u0, v0, t_far, p);
      scene_.intersect(p, s.packet_width);
      for (int i = 0; i < RayPacket::kLanes; ++i) {
        if (!p.active[i] || p.triangle[i] < 0) continue;
        const int u = u0 + i % 4, v = v0 + i / 4;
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
  }
  out.rays_cast = rays;
  return out;
}

}  // namespace hf
