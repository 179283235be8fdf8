#pragma once
// Analytic depth scenes for tests, classifier negatives and the speed benchmark: planes, spheres,
// capsules (swept spheres), ellipsoids and boxes, ray-cast exactly per pixel with a z-buffer. Where
// CVAR has no clutter or touching plane, the benchmark's configurations are built from these.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace hf::labeling {

class DepthScene {
 public:
  explicit DepthScene(datasets::Camera camera, double max_depth_mm = 3000) : camera_(std::move(camera)), max_depth_mm_(max_depth_mm) {}
  void add_plane(const Eigen::Vector3d& point_mm, const Eigen::Vector3d& normal);
  void add_sphere(const Eigen::Vector3d& center_mm, double radius_mm);
  // A capsule drawn as overlapping spheres every quarter radius along the axis (exact at the
  // caps, within 1 % of the radius along the sides).
  void add_capsule(const Eigen::Vector3d& a_mm, const Eigen::Vector3d& b_mm, double radius_mm);
  // Ellipsoid with semi-axes `radii_mm` along the columns of `rotation`.
  void add_ellipsoid(const Eigen::Vector3d& center_mm, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& radii_mm);
  void add_box(const Eigen::Vector3d& min_mm, const Eigen::Vector3d& max_mm);  // axis-aligned, camera frame
  datasets::DepthImage render() const;
  const datasets::Camera& camera() const { return camera_; }

 private:
  struct Primitive {
    enum Kind { kPlane, kSphere, kEllipsoid, kBox } kind;
    Eigen::Vector3d a, b;  // plane: point, normal; sphere: centre, (r,0,0); box: min, max; ellipsoid: centre, radii
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  };
  datasets::Camera camera_;
  double max_depth_mm_;
  std::vector<Primitive> primitives_;
};

}  // namespace hf::labeling
