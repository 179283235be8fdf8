#include "models/cdo/body_shape.hpp"

#include <algorithm>
#include <cmath>

namespace hf::cdo {

namespace {
// A unit vector perpendicular to u.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& u) {
  const Eigen::Vector3d t = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return u.cross(t).normalized();
}
Eigen::Vector3d on_sphere(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& p, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d d = p - centre;
  const double n = d.norm();
  return centre + radius * (n > 1e-12 ? Eigen::Vector3d(d / n) : fallback);
}
}  // namespace

WorldCapsule place(const CapsuleShape& s, const RigidBody& body) {
  return {body.to_world(s.a_local_mm), body.to_world(s.b_local_mm), s.radius_a_mm, s.radius_b_mm};
}

Eigen::Vector3d closest_surface_point(const WorldCapsule& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d axis = c.b_mm - c.a_mm;
  const double length = axis.norm();
  const double dr = c.radius_a_mm - c.radius_b_mm;
  if (length <= std::abs(dr) + 1e-9) {  // one sphere holds the other: the hull is the larger sphere
    const bool a_larger = dr >= 0;
    return on_sphere(a_larger ? c.a_mm : c.b_mm, a_larger ? c.radius_a_mm : c.radius_b_mm, p, Eigen::Vector3d::UnitZ());
  }
  const Eigen::Vector3d u = axis / length;
  const Eigen::Vector3d q = p - c.a_mm;
  const double x = q.dot(u);
  Eigen::Vector3d radial = q - x * u;
  double y = radial.norm();
  const Eigen::Vector3d e_r = y > 1e-12 ? Eigen::Vector3d(radial / y) : any_perpendicular(u);
  const double sin_b = dr / length, cos_b = std::sqrt(1 - sin_b * sin_b);
  const double k = x * cos_b - y * sin_b;
  if (k <= 0) return on_sphere(c.a_mm, c.radius_a_mm, p, -u);
  if (k >= length * cos_b) return on_sphere(c.b_mm, c.radius_b_mm, p, u);
  const double m = x * sin_b + y * cos_b;  // (x, y)·n
  const double sx = x - (m - c.radius_a_mm) * sin_b, sy = y - (m - c.radius_a_mm) * cos_b;
  return c.a_mm + sx * u + sy * e_r;
}

Eigen::Vector3d closest_surface_point(const BoxShape& box, const RigidBody& body, const Eigen::Vector3d& p) {
  const Eigen::Matrix3d frame = body.rotation() * box.axes_local;
  const Eigen::Vector3d centre = body.to_world(box.centre_local_mm);
  Eigen::Vector3d q = frame.transpose() * (p - centre);
  const Eigen::Vector3d& h = box.half_extent_mm;
  const bool inside = (q.cwiseAbs().array() <= h.array()).all();
  if (!inside) {
    q = q.cwiseMax(-h).cwiseMin(h);
  } else {
    int face = 0;
    double depth = h[0] - std::abs(q[0]);
    for (int k = 1; k < 3; ++k)
      if (h[k] - std::abs(q[k]) < depth) depth = h[k] - std::abs(q[k]), face = k;
    q[face] = q[face] >= 0 ? h[face] : -h[face];
  }
  return centre + frame * q;
}

Eigen::Vector3d closest_surface_point(const BodyShape& shape, const RigidBody& body, const Eigen::Vector3d& p) {
  if (const auto* c = std::get_if<CapsuleShape>(&shape)) return closest_surface_point(place(*c, body), p);
  return closest_surface_point(std::get<BoxShape>(shape), body, p);
}

Eigen::Vector3d closest_visible_surface_point(const WorldCapsule& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d axis = c.b_mm - c.a_mm;
  const double length = axis.norm();
  const Eigen::Vector3d u = length > 1e-9 ? Eigen::Vector3d(axis / length) : Eigen::Vector3d::UnitZ();
  const double t = length > 1e-9 ? std::clamp((p - c.a_mm).dot(u), 0.0, length) : 0.0;
  const Eigen::Vector3d foot = c.a_mm + t * u;
  if (foot.norm() < 1e-9) return closest_surface_point(c, p);
  const Eigen::Vector3d view = foot.normalized();
  Eigen::Vector3d w = length > 1e-9 ? Eigen::Vector3d(view - view.dot(u) * u) : view;
  if (w.norm() < 1e-6) return closest_surface_point(c, p);  // the axis along the view ray: every side faces it alike
  w.normalize();
  const double behind = (p - c.a_mm).dot(w);
  return closest_surface_point(c, behind > 0 ? Eigen::Vector3d(p - 2 * behind * w) : p);
}

Eigen::Vector3d closest_visible_surface_point(const BoxShape& box, const RigidBody& body, const Eigen::Vector3d& p) {
  const Eigen::Matrix3d frame = body.rotation() * box.axes_local;
  const Eigen::Vector3d centre = body.to_world(box.centre_local_mm);
  if (centre.norm() < 1e-9) return closest_surface_point(box, body, p);
  const Eigen::Vector3d view = frame.transpose() * centre.normalized();
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(view[i]) > std::abs(view[k])) k = i;
  const Eigen::Vector3d q = frame.transpose() * (p - centre);
  if (q[k] * view[k] <= 0) return closest_surface_point(box, body, p);  // on the camera side of the mid-plane
  return closest_surface_point(box, body, Eigen::Vector3d(p - 2 * q[k] * frame.col(k)));
}

Eigen::Vector3d closest_visible_surface_point(const BodyShape& shape, const RigidBody& body, const Eigen::Vector3d& p) {
  if (const auto* c = std::get_if<CapsuleShape>(&shape)) return closest_visible_surface_point(place(*c, body), p);
  return closest_visible_surface_point(std::get<BoxShape>(shape), body, p);
}

Aabb bounding_box(const WorldCapsule& c) {
  const Eigen::Vector3d ra = Eigen::Vector3d::Constant(c.radius_a_mm), rb = Eigen::Vector3d::Constant(c.radius_b_mm);
  return {(c.a_mm - ra).cwiseMin(c.b_mm - rb), (c.a_mm + ra).cwiseMax(c.b_mm + rb)};
}

}  // namespace hf::cdo
