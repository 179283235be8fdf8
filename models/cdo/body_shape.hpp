#pragma once
// The surface of each body, in the body's frame: a tapered capsule (the convex hull of two spheres)
// for each digit segment and a box for the palm, as models/hand/capsule_body.hpp sizes them.
//
// Closest surface point (the point-to-surface constraint of the guided-optimisation paper, §5,
// recomputed every iteration), closed form for both:
// - tapered capsule with end centres A, B (|B - A| = L) and radii r_a, r_b: in the plane of the
//   axis and the point, the side is the line tangent to both circles, with outward normal
//   n = (sin β, cos β) (axial, radial), sin β = (r_a - r_b) / L; a point whose coordinate along
//   the side, k = x cos β - y sin β, is below 0 or above L cos β is closest to sphere A or B,
//   otherwise to the side, at (x, y) - ((x, y)·n - r_a) n. Points inside use the same split.
// - box: outside, the point clamped into the box; inside, its projection on the nearest face.
//
// Camera-facing surface (`visible` below): a depth point is seen, so it lies on the half of its
// body's surface that faces the camera (the camera at the origin of the points' frame). A point
// behind that half's boundary is mirrored across it before the closest point is taken, so that its
// target is on the camera-facing half: for a capsule the boundary is the plane through the axis
// normal to the view direction's component w across the axis (w from the camera to the axis point
// nearest p), p' = p - 2((p - a)·w) w when (p - a)·w > 0; for the box, the mid-plane normal to the
// box axis most aligned with the view ray. Without it, a point inside a capsule and behind its axis
// is pulled to the far side, which moves the body towards the camera by up to a diameter: front
// points on a thin segment then hold it in front of the skin it should sit under.
#include "models/cdo/rigid_body.hpp"

#include <Eigen/Core>
#include <variant>

namespace hf::cdo {

struct CapsuleShape {
  Eigen::Vector3d a_local_mm = Eigen::Vector3d::Zero(), b_local_mm = Eigen::Vector3d::Zero();
  double radius_a_mm = 0, radius_b_mm = 0;
};

struct BoxShape {
  Eigen::Vector3d centre_local_mm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_local = Eigen::Matrix3d::Identity();  // columns: the box axes in the body frame
  Eigen::Vector3d half_extent_mm = Eigen::Vector3d::Zero();
};

using BodyShape = std::variant<CapsuleShape, BoxShape>;

// A capsule placed in the world by its body.
struct WorldCapsule {
  Eigen::Vector3d a_mm, b_mm;
  double radius_a_mm, radius_b_mm;
  double radius_at(double t) const { return radius_a_mm + t * (radius_b_mm - radius_a_mm); }  // t in [0, 1] along a -> b
};
WorldCapsule place(const CapsuleShape& shape, const RigidBody& body);

// Closed-form closest surface point (above) to p_mm, world coordinates.
Eigen::Vector3d closest_surface_point(const WorldCapsule& capsule, const Eigen::Vector3d& p_mm);
Eigen::Vector3d closest_surface_point(const BoxShape& box, const RigidBody& body, const Eigen::Vector3d& p_mm);
Eigen::Vector3d closest_surface_point(const BodyShape& shape, const RigidBody& body, const Eigen::Vector3d& p_mm);
// The closest point of the camera-facing half (above), camera at the origin.
Eigen::Vector3d closest_visible_surface_point(const WorldCapsule& capsule, const Eigen::Vector3d& p_mm);
Eigen::Vector3d closest_visible_surface_point(const BoxShape& box, const RigidBody& body, const Eigen::Vector3d& p_mm);
Eigen::Vector3d closest_visible_surface_point(const BodyShape& shape, const RigidBody& body, const Eigen::Vector3d& p_mm);
// One of the two, by `visible`.
inline Eigen::Vector3d surface_target(const BodyShape& shape, const RigidBody& body, const Eigen::Vector3d& p_mm, bool visible) {
  return visible ? closest_visible_surface_point(shape, body, p_mm) : closest_surface_point(shape, body, p_mm);
}

struct Aabb {
  Eigen::Vector3d lo_mm, hi_mm;
  bool overlaps(const Aabb& o) const { return (lo_mm.array() <= o.hi_mm.array()).all() && (o.lo_mm.array() <= hi_mm.array()).all(); }
};
Aabb bounding_box(const WorldCapsule& capsule);

}  // namespace hf::cdo
