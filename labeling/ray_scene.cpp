#include "labeling/ray_scene.hpp"

#include "datasets/core/error.hpp"

#include <cstddef>
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <limits>

namespace hf::labeling {

namespace {
// One Embree device for the process: creating a device starts Embree's task system, which should
// happen once, not per hand instance. "threads=1": the only builds are one small mesh's first build
// and per-frame refits, run by the thread that commits; frames are parallel through OpenMP (one
// scene per thread), and a TBB worker pool of Embree's own would only compete with those threads
// for the cores (measured: hf-label bench, synthetic frames/s on 2 threads).
RTCDevice shared_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (!d) throw core::Error(fmt::format("embree: cannot create a device (error {})", static_cast<int>(rtcGetDeviceError(nullptr))));
    return d;
  }();
  return device;
}

void check(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) throw core::Error(fmt::format("embree: {} failed (error {})", what, static_cast<int>(e)));
}

// RayPacket mirrors RTCRayHit16 field for field, so rtcIntersect16 can take it as it is.
static_assert(offsetof(RayPacket, org_x) == offsetof(RTCRayHit16, ray.org_x));
static_assert(offsetof(RayPacket, t_near) == offsetof(RTCRayHit16, ray.tnear));
static_assert(offsetof(RayPacket, dir_x) == offsetof(RTCRayHit16, ray.dir_x));
static_assert(offsetof(RayPacket, time) == offsetof(RTCRayHit16, ray.time));
static_assert(offsetof(RayPacket, t) == offsetof(RTCRayHit16, ray.tfar));
static_assert(offsetof(RayPacket, mask) == offsetof(RTCRayHit16, ray.mask));
static_assert(offsetof(RayPacket, ray_id) == offsetof(RTCRayHit16, ray.id));
static_assert(offsetof(RayPacket, flags) == offsetof(RTCRayHit16, ray.flags));
static_assert(offsetof(RayPacket, normal_x) == offsetof(RTCRayHit16, hit.Ng_x));
static_assert(offsetof(RayPacket, normal_z) == offsetof(RTCRayHit16, hit.Ng_z));
static_assert(offsetof(RayPacket, bary_u) == offsetof(RTCRayHit16, hit.u));
static_assert(offsetof(RayPacket, triangle) == offsetof(RTCRayHit16, hit.primID));
static_assert(offsetof(RayPacket, geometry) == offsetof(RTCRayHit16, hit.geomID));
static_assert(offsetof(RayPacket, instance) == offsetof(RTCRayHit16, hit.instID));
static_assert(offsetof(RayPacket, active) >= sizeof(RTCRayHit16));

// The fields Embree reads besides origin, direction and far end, and the "no hit yet" mark.
void prepare_lanes(RayPacket& p) {
  for (int i = 0; i < RayPacket::kLanes; ++i) {
    p.t_near[i] = 0.0f;
    p.time[i] = 0.0f;
    p.mask[i] = 0xFFFFFFFFu;
    p.ray_id[i] = static_cast<unsigned>(i);
    p.flags[i] = 0;
    p.geometry[i] = RTC_INVALID_GEOMETRY_ID;
  }
}

// Misses (and inactive lanes) report triangle -1, t 0 and a zero normal.
void finish_lanes(RayPacket& p) {
  for (int i = 0; i < RayPacket::kLanes; ++i) {
    const bool hit = p.active[i] && p.geometry[i] != RTC_INVALID_GEOMETRY_ID;
    p.triangle[i] = hit ? p.triangle[i] : -1;
    p.t[i] = hit ? p.t[i] : 0.0f;
    p.normal_x[i] = hit ? p.normal_x[i] : 0.0f;
    p.normal_y[i] = hit ? p.normal_y[i] : 0.0f;
    p.normal_z[i] = hit ? p.normal_z[i] : 0.0f;
  }
}

RTCIntersectContext coherent_context() {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring pixels: coherent primary rays
  return context;
}

// The narrower kernels take their own N-wide structures: lanes first..first+N-1 are copied in and out.
template <int N, typename Call>
void trace_lanes(RTCScene scene, RayPacket& p, int first, Call call) {
  alignas(64) RTCRayHitNt<N> rh;
  alignas(64) int valid[N];
  for (int i = 0; i < N; ++i) {
    const int l = first + i;
    valid[i] = p.active[l] ? -1 : 0;
    rh.ray.org_x[i] = p.org_x[l];
    rh.ray.org_y[i] = p.org_y[l];
    rh.ray.org_z[i] = p.org_z[l];
    rh.ray.dir_x[i] = p.dir_x[l];
    rh.ray.dir_y[i] = p.dir_y[l];
    rh.ray.dir_z[i] = p.dir_z[l];
    rh.ray.tnear[i] = p.t_near[l];
    rh.ray.tfar[i] = p.t[l];
    rh.ray.time[i] = p.time[l];
    rh.ray.mask[i] = p.mask[l];
    rh.ray.id[i] = static_cast<unsigned>(i);
    rh.ray.flags[i] = p.flags[l];
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context = coherent_context();
  call(valid, scene, &context, &rh);
  for (int i = 0; i < N; ++i) {
    const int l = first + i;
    p.geometry[l] = rh.hit.geomID[i];
    p.triangle[l] = static_cast<int>(rh.hit.primID[i]);
    p.t[l] = rh.ray.tfar[i];
    p.normal_x[l] = rh.hit.Ng_x[i];
    p.normal_y[l] = rh.hit.Ng_y[i];
    p.normal_z[l] = rh.hit.Ng_z[i];
  }
}
}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCGeometry geometry = nullptr;
  float* vertices = nullptr;
  int vertex_count = 0, triangle_count = 0;
  int builds = 0, refits = 0;
};

RayScene::RayScene(int vertex_count, const Eigen::Matrix3Xi& triangles) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (vertex_count <= 0 || triangles.cols() == 0) throw core::Error("ray scene: the mesh has no vertices or no triangles");
  if (triangles.size() > 0 && (triangles.minCoeff() < 0 || triangles.maxCoeff() >= vertex_count))
    throw core::Error(fmt::format("ray scene: a triangle indexes outside the {} vertices", vertex_count));
  m.device = shared_device();
  m.vertex_count = vertex_count;
  m.triangle_count = static_cast<int>(triangles.cols());
  m.scene = rtcNewScene(m.device);
  // Dynamic scene + refit geometry: a posed hand only moves its vertices, so later commits refit.
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_LOW);
  m.geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(m.geometry, RTC_BUILD_QUALITY_REFIT);
  m.vertices = static_cast<float*>(rtcSetNewGeometryBuffer(m.geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           kVertexStride * sizeof(float), vertex_count));
  auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(m.geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), m.triangle_count));
  check(m.device, "creating the mesh buffers");
  for (int t = 0; t < m.triangle_count; ++t)
    for (int k = 0; k < 3; ++k) index[3 * t + k] = static_cast<unsigned>(triangles(k, t));
  for (int i = 0; i < kVertexStride * vertex_count; ++i) m.vertices[i] = 0.0f;
  rtcAttachGeometryByID(m.scene, m.geometry, 0);
}

RayScene::~RayScene() {
  if (impl_->geometry) rtcReleaseGeometry(impl_->geometry);
  if (impl_->scene) rtcReleaseScene(impl_->scene);
}

float* RayScene::vertices() { return impl_->vertices; }
const float* RayScene::vertices() const { return impl_->vertices; }
int RayScene::vertex_count() const { return impl_->vertex_count; }
int RayScene::triangle_count() const { return impl_->triangle_count; }
int RayScene::build_count() const { return impl_->builds; }
int RayScene::refit_count() const { return impl_->refits; }

void RayScene::commit() {
  Impl& m = *impl_;
  if (m.builds > 0) rtcUpdateGeometryBuffer(m.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(m.geometry);
  rtcCommitScene(m.scene);
  check(m.device, "committing the scene");
  (m.builds == 0 ? m.builds : m.refits) += 1;
}

RayHit RayScene::intersect(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_far) const {
  RTCRayHit rh;
  rh.ray.org_x = o.x();
  rh.ray.org_y = o.y();
  rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x();
  rh.ray.dir_y = d.y();
  rh.ray.dir_z = d.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = t_far;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(impl_->scene, &context, &rh);
  RayHit out;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    out.t = rh.ray.tfar;
    out.triangle = static_cast<int>(rh.hit.primID);
    out.normal = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
  }
  return out;
}

void RayScene::intersect(RayPacket& p, PacketWidth width) const {
  RTCScene scene = impl_->scene;
  prepare_lanes(p);
  switch (width) {
    case PacketWidth::k16: {
      alignas(64) int valid[RayPacket::kLanes];
      for (int i = 0; i < RayPacket::kLanes; ++i) valid[i] = p.active[i] ? -1 : 0;
      RTCIntersectContext context = coherent_context();
      rtcIntersect16(valid, scene, &context, reinterpret_cast<RTCRayHit16*>(&p));
      break;
    }
    case PacketWidth::k8:
      for (int first = 0; first < RayPacket::kLanes; first += 8)
        trace_lanes<8>(scene, p, first, [](const int* v, RTCScene s, RTCIntersectContext* c, RTCRayHitNt<8>* r) {
          rtcIntersect8(v, s, c, reinterpret_cast<RTCRayHit8*>(r));
        });
      break;
    case PacketWidth::k4:
      for (int first = 0; first < RayPacket::kLanes; first += 4)
        trace_lanes<4>(scene, p, first, [](const int* v, RTCScene s, RTCIntersectContext* c, RTCRayHitNt<4>* r) {
          rtcIntersect4(v, s, c, reinterpret_cast<RTCRayHit4*>(r));
        });
      break;
    case PacketWidth::k1:
      for (int l = 0; l < RayPacket::kLanes; ++l) {
        if (!p.active[l]) continue;
        const RayHit h = intersect({p.org_x[l], p.org_y[l], p.org_z[l]}, {p.dir_x[l], p.dir_y[l], p.dir_z[l]}, p.t[l]);
        p.geometry[l] = h.triangle >= 0 ? 0u : RTC_INVALID_GEOMETRY_ID;
        p.triangle[l] = h.triangle;
        p.t[l] = h.t;
        p.normal_x[l] = h.normal.x();
        p.normal_y[l] = h.normal.y();
        p.normal_z[l] = h.normal.z();
      }
      break;
  }
  finish_lanes(p);
}

}  // namespace hf::labeling
