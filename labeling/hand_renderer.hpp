#pragma once
// Renders the skinned hand for a Camera by ray casting: a depth image (z along the optical axis, mm),
// a part-label image (datasets/hand_parts.hpp values; background where no ray hits) and, on
// request, per-pixel unit normals and hit triangle ids.
//
// One HandRenderer owns one RayScene: set_pose() skins the mesh straight into the scene's vertex
// buffer and refits the BVH. Rays are cast only inside the hand's projected bounding box, in 4x4
// pixel blocks (one 16-lane packet each) that some triangle's projected bounding box touches; on
// request (RenderSettings::pixel_coverage) only for pixels whose centre lies inside (or within
// kCoverageMarginPx of) a triangle's projection. A ray can hit a triangle only there, so either way
// the depth is exactly what casting every pixel gives. Packets are spread over OpenMP threads only
// when the caller is not already in a parallel region. A renderer is used by one thread at a time
// (it keeps per-frame scratch).
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"
#include "datasets/frame.hpp"
#include "labeling/ray_scene.hpp"
#include "models/hand/hand_kinematics.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace hf::labeling {

// Half-open pixel rectangle [u0, u1) x [v0, v1).
struct PixelBox {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  bool empty() const { return u1 <= u0 || v1 <= v0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(u1 - u0) * (v1 - v0); }
};

struct RenderSettings {
  PacketWidth packet_width = PacketWidth::k16;
  bool normals = false;       // fill RenderedFrame::normals
  bool triangle_ids = false;  // fill RenderedFrame::triangle_ids
  bool restrict_to_hand_box = true;  // false casts every pixel (the baseline the benchmark compares with)
  int box_margin_px = 1;
  // false: one packet per 4x4 block any triangle's bounding box touches; true: additionally test
  // each pixel centre against the projected triangles and cast only covered pixels (fewer rays,
  // but on this mesh the test costs more than the rays it saves: hf-label bench, packet16_hand_*
  // figures), so the default is the block culling.
  bool pixel_coverage = false;
  // With pixel_coverage: true packs the covered pixels 16 to a packet (fewer, wider packets, slower
  // in Embree than compact ones); false keeps one 4x4 packet per block, uncovered lanes inactive.
  bool compact_lanes = false;
  double max_depth_mm = 20000.0;
};

struct RenderedFrame {
  datasets::DepthImage depth;       // valid where a ray hit the hand
  datasets::PartLabelImage parts;   // part per pixel, kBackgroundLabel where no hit
  std::vector<float> normals;       // 3 per pixel (camera frame, unit, facing the camera); 0 where no hit
  std::vector<std::int32_t> triangle_ids;  // hit triangle per pixel, -1 where no hit
  PixelBox region;                  // the pixels rays were cast for
  PixelBox normals_box;             // normals are 0 outside it (render: region; scene geometry grows it)
  std::size_t rays_cast = 0;
};

class HandRenderer {
 public:
  explicit HandRenderer(std::shared_ptr<const hand::HandKinematics> kinematics);

  const hand::HandKinematics& kinematics() const { return *kinematics_; }
  const hand::HandRig& rig() const { return kinematics_->rig(); }
  // Poses the hand: forward kinematics, skinning into the vertex buffer, BVH refit.
  void set_pose(const hand::HandPose& pose);
  const hand::HandPose& pose() const { return pose_; }
  const hand::RigTransforms& joint_transforms() const { return world_; }
  // Posed vertex v (mm).
  Eigen::Vector3f vertex(int v) const;

  // Bounding box of the posed mesh's projection, grown by margin_px and clipped to the image; the
  // whole image when part of the mesh lies behind the camera.
  PixelBox projected_box(const datasets::Camera& camera, int margin_px) const;
  // Nearest and farthest posed vertex depth (mm).
  std::pair<float, float> depth_range_mm() const;

  RenderedFrame render(const datasets::Camera& camera, const RenderSettings& settings = {}) const;
  // Takes `frame`'s normals back for the next render() with normals: it then clears only the old
  // frame's normals_box instead of allocating and zeroing 3 floats per pixel.
  // The next frame's normals are the same as without recycling.
  void recycle_normals(RenderedFrame& frame) const;
  // Which 4x4 pixel blocks of `box` (row-major) any triangle's projection touches.
  std::vector<std::uint8_t> occupied_blocks(const datasets::Camera& camera, const PixelBox& box) const;
  // Per pixel of `box` (row-major, box width per row): 1 where the pixel's ray may hit the posed
  // mesh, i.e. its centre lies within kCoverageMarginPx of a projected triangle. Empty when part of
  // the mesh lies at or behind the camera plane (projection cannot bound the hits then).
  std::vector<std::uint8_t> covered_pixels(const datasets::Camera& camera, const PixelBox& box) const;
  // How far outside a projected triangle a pixel centre still counts as covered: float rounding in
  // the projection is ~1e-4 px, so this never drops a ray Embree would report as a hit.
  static constexpr float kCoverageMarginPx = 0.05f;

  // The packets render() would trace for this pose and camera (benchmarks time Embree alone on them).
  std::vector<RayPacket> ray_packets(const datasets::Camera& camera, const RenderSettings& settings = {}) const;
  // Traces the rays of `packet` through the posed hand.
  void trace(RayPacket& packet, PacketWidth width) const { scene_.intersect(packet, width); }
  std::uint8_t triangle_part(int triangle) const { return rig().mesh.triangle_part[triangle]; }
  const RayScene& scene() const { return scene_; }

 private:
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  RayScene scene_;
  hand::HandPose pose_;
  hand::RigTransforms world_, skin_;
  bool posed_ = false;
  std::uint64_t pose_generation_ = 0;  // counts set_pose() calls
  // occupied_blocks() into `occ` (scratch reused across frames).
  void mark_occupied_blocks(const datasets::Camera& camera, const PixelBox& box, std::vector<std::uint8_t>& occ) const;
  // The view-ray x per column and y per row of `camera` into dir_x_ / dir_y_ (once per camera).
  void prepare_directions(const datasets::Camera& camera) const;
  // Fills pixels_ with the rays to cast inside `box`, 16 per packet.
  void build_ray_list(const datasets::Camera& camera, const RenderSettings& settings, const PixelBox& box) const;
  // Per-frame scratch, reused so that a frame allocates only its outputs.
  mutable std::vector<float> uv_;
  mutable std::uint64_t projection_pose_ = ~0ull;  // the pose_generation_ uv_ was projected for
  mutable datasets::Camera projection_camera_;
  mutable bool projection_ok_ = false;
  mutable std::vector<std::uint8_t> mask_;
  mutable std::vector<std::uint8_t> occupied_;
  mutable std::vector<float> dir_x_, dir_y_;
  mutable datasets::Camera directions_camera_;
  mutable std::vector<float> normals_pool_;  // a recycled normals buffer, 0 outside pool_box_
  mutable PixelBox pool_box_;
  mutable int pool_width_px_ = 0;
  mutable std::vector<std::int32_t> pixels_;  // the rays to cast, (v << 16) | u, -1 = inactive lane
  // Projects the posed vertices into uv_; false when a vertex lies at or behind the camera plane.
  bool project_vertices(const datasets::Camera& camera) const;
  void cover_pixels(const PixelBox& box, std::vector<std::uint8_t>& mask) const;
};

// Fills a packet with the rays of a 4x4 pixel block at (u0, v0), clipped to `box`; lanes outside it
// are inactive. Lane i is pixel (u0 + i % 4, v0 + i / 4). Returns the number of active lanes.
int fill_block_packet(const datasets::Camera& camera, const PixelBox& box, int u0, int v0, float t_far, RayPacket& packet);

}  // namespace hf::labeling
