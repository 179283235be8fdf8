#include "models/hand/forearm_mesh.hpp"

#include <cmath>
#include <numbers>

namespace hf::hand {

void append_forearm(HandRig& rig, const RigLoadOptions::Forearm& s) {
  const Eigen::Vector3d wrist = rig.bind_position_mm(rig::kWrist);
  const Eigen::Vector3d axis = (wrist - rig.bind_position_mm(rig::joint(2, 1))).normalized();
  Eigen::Vector3d lateral = rig.bind_position_mm(rig::joint(1, 1)) - rig.bind_position_mm(rig::joint(4, 1));
  const double mcp_span_mm = lateral.norm();
  lateral = (lateral - lateral.dot(axis) * axis).normalized();
  const Eigen::Vector3d dorsal = axis.cross(lateral).normalized();
  const double half_w = 0.5 * (s.wrist_width_mm > 0 ? s.wrist_width_mm : 0.95 * mcp_span_mm);
  const double half_t = 0.5 * (s.wrist_thickness_mm > 0 ? s.wrist_thickness_mm : 0.65 * 2 * half_w);

  SkinnedMesh& m = rig.mesh;
  const int first = m.vertex_count();
  const int rings = s.length_segments + 1, around = s.ring_segments;
  const int nv = rings * around + 2;  // + two cap centres
  m.vertices_mm.conservativeResize(3, first + nv);
  m.normals.conservativeResize(3, first + nv);
  for (int r = 0; r < rings; ++r) {
    const double t = static_cast<double>(r) / (rings - 1);
    const double along = -s.overlap_mm + t * (s.length_mm + s.overlap_mm);
    const double scale = 1.0 + (s.taper - 1.0) * std::max(0.0, along) / s.length_mm;
    for (int a = 0; a < around; ++a) {
      const double phi = 2.0 * std::numbers::pi * a / around;
      const double cw = std::cos(phi) * half_w * scale, sd = std::sin(phi) * half_t * scale;
      const int v = first + r * around + a;
      m.vertices_mm.col(v) = wrist + along * axis + cw * lateral + sd * dorsal;
      // Normal of an ellipse (x/a, y/b) direction.
      m.normals.col(v) = (std::cos(phi) / half_w * lateral + std::sin(phi) / half_t * dorsal).normalized();
    }
  }
  const int near_c = first + rings * around, far_c = near_c + 1;
  m.vertices_mm.col(near_c) = wrist - s.overlap_mm * axis;
  m.normals.col(near_c) = -axis;
  m.vertices_mm.col(far_c) = wrist + s.length_mm * axis;
  m.normals.col(far_c) = axis;

  const int first_tri = m.triangle_count();
  const int nt = 2 * (rings - 1) * around + 2 * around;
  m.triangles.conservativeResize(3, first_tri + nt);
  int t = first_tri;
  // Winding: (v01 - v00) x (v11 - v00) lies along d(phi) x axis, the outward normal; the caps
  // face -axis (near) and +axis (far).
  for (int r = 0; r + 1 < rings; ++r)
    for (int a = 0; a < around; ++a) {
      const int b = (a + 1) % around;
      const int v00 = first + r * around + a, v01 = first + r * around + b;
      const int v10 = first + (r + 1) * around + a, v11 = first + (r + 1) * around + b;
      m.triangles.col(t++) << v00, v01, v11;
      m.triangles.col(t++) << v00, v11, v10;
    }
  for (int a = 0; a < around; ++a) {
    const int b = (a + 1) % around;
    m.triangles.col(t++) << near_c, first + b, first + a;
    m.triangles.col(t++) << far_c, first + (rings - 1) * around + a, first + (rings - 1) * around + b;
  }
  for (int v = 0; v < nv; ++v) {
    m.bone.push_back({rig::kWrist, -1, -1, -1});
    m.weight.push_back({1.0, 0.0, 0.0, 0.0});
  }
  m.triangle_part.resize(first_tri + nt, datasets::part_id(datasets::HandPart::kForearm));
}

}  // namespace hf::hand
