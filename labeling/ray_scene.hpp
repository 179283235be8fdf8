#pragma once
// The Embree adapter: the only header (with its .cpp) that knows about Embree. Embree 3 -> 4 changed
// the intersect signatures; everything else in handforge talks to this small interface instead.
//
// One RayScene holds one triangle mesh whose vertices change every frame while its triangles stay
// fixed (a skinned hand). The first commit() builds the BVH; later commits refit it in place
// (dynamic scene, refit build quality), so posing a hand never rebuilds the scene. A RayScene is used
// by one thread at a time; give each thread its own.
#include <Eigen/Core>
#include <cstdint>
#include <memory>

namespace hf::labeling {

// A single ray result. triangle < 0 is a miss; t is in units of the direction's length (with a
// direction whose z is 1, t is the depth along the optical axis).
struct RayHit {
  float t = 0;
  int triangle = -1;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // geometric normal, not normalised
};

// Up to 16 rays traced together (structure of arrays). `active[i]` != 0 marks lane i as in use.
// The fields up to `active` follow the layout of Embree's 16-wide ray-hit structure (checked in
// ray_scene.cpp), so that 16-wide tracing passes the packet itself instead of copying every lane in
// and out: fill org, dir and t (the far end); intersect() sets the rest. Results: triangle (-1 = miss),
// t (the hit distance; 0 on a miss) and the geometric normal (not normalised; 0 on a miss).
struct alignas(64) RayPacket {
  static constexpr int kLanes = 16;
  float org_x[kLanes], org_y[kLanes], org_z[kLanes], t_near[kLanes];
  float dir_x[kLanes], dir_y[kLanes], dir_z[kLanes], time[kLanes];
  float t[kLanes];  // in: each ray's far end; out: the hit distance
  unsigned mask[kLanes], ray_id[kLanes], flags[kLanes];
  float normal_x[kLanes], normal_y[kLanes], normal_z[kLanes];
  float bary_u[kLanes], bary_v[kLanes];
  int triangle[kLanes];
  unsigned geometry[kLanes], instance[kLanes];
  int active[kLanes];
};

// How many lanes a packet call traces at once: single rays in a loop, or Embree's 4-, 8- and 16-wide
// packet kernels.
enum class PacketWidth { k1 = 1, k4 = 4, k8 = 8, k16 = 16 };

class RayScene {
 public:
  // vertex_count vertices (filled through vertices() before the first commit) and fixed triangles.
  RayScene(int vertex_count, const Eigen::Matrix3Xi& triangles);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  static constexpr int kVertexStride = 4;  // floats per vertex (x, y, z, pad), 16-byte aligned
  // The vertex buffer, kVertexStride floats per vertex (plus Embree's required tail padding).
  float* vertices();
  const float* vertices() const;
  int vertex_count() const;
  int triangle_count() const;
  // Publishes the vertex buffer: builds the BVH the first time, refits it afterwards.
  void commit();
  // How many commits were BVH builds and how many were refits (for tests and benchmarks).
  int build_count() const;
  int refit_count() const;

  RayHit intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_far) const;
  // Traces the packet's active lanes, `width` at a time (16 lanes = one 16-wide call, two 8-wide,
  // four 4-wide or sixteen single rays).
  void intersect(RayPacket& packet, PacketWidth width = PacketWidth::k8) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::labeling
