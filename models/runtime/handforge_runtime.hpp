#pragma once
// handforge runtime reader: loads a model exported by `hf-export` (docs/runtime_format.md) and
// labels depth images with it, predicting what `hf-predict --model` predicts with the model it was
// exported from: the same per-pixel part labels and posteriors bit for bit, the same joints.
//
// Single header, C++17, the standard library only (and on x86-64 with GCC or Clang the compiler's
// own <immintrin.h>, for the AVX-512 walk chosen at run time): copy this file into any program. The C API
// over it is handforge_runtime.h (implemented in handforge_runtime_c.cpp, which includes nothing
// else either). Errors are hfrt::Error exceptions carrying a Status and a one-line message; a
// hostile or truncated file is an Error, never an out-of-bounds read.
//
// Bit-identical results need the toolchain's floating-point rounding: compile without contraction
// into fused multiply-add (the default for x86-64 without -march; with -march=native or on
// AArch64 add -ffp-contract=off).
//
// The stages of label(), in order (each cites the toolchain file whose arithmetic it repeats):
//   1. the hand mask (hand_segmentation.cpp): every valid pixel, or those within the model's
//      segment radius of a given hand centre;
//   2. the probe image (probe_image.cpp): whole-millimetre depths of the hand, background elsewhere;
//   3. Eq. (4) of Shotton et al., the averaged tree posterior per hand pixel (hand_part_forest.cpp),
//      with the probe offsets rescaled from the training camera to the frame's (issue 9);
//   4. the argmax (Eq. 5), over the depth-gated posterior filter when the model has one
//      (posterior_filter.cpp, frame_labelling.cpp);
//   5. per-part mean shift over the Eq. (4) posteriors (part_mean_shift.cpp);
//   6. the part-to-joint regressor (part_joint_regressor.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>  // the compiler's own intrinsics; the AVX-512 walk is chosen at run time
#define HFRT_AVX512_WALK 1
#endif

namespace hfrt {

enum class Status : int {
  kOk = 0,
  kIo = 1,          // the file cannot be opened or read
  kFormat = 2,      // not a runtime model, or its tables do not fit together
  kVersion = 3,     // a format version or model kind this reader does not know
  kArgument = 4,    // a bad argument to label() (image size, intrinsics, missing hand centre)
  kOutOfMemory = 5,
};

class Error : public std::runtime_error {
 public:
  Error(Status status, const std::string& message) : std::runtime_error(message), status_(status) {}
  Status status() const { return status_; }

 private:
  Status status_;
};

inline constexpr unsigned char kMagic[8] = {'H', 'F', 'R', 'T', '\r', '\n', 0x1a, '\n'};
inline constexpr std::uint32_t kFormatVersion = 1;
inline constexpr std::uint32_t kHandPartForestKind = 1;
inline constexpr std::size_t kHeaderBytes = 104;
inline constexpr std::size_t kSectionEntryBytes = 24;
enum class Section : std::uint32_t { kForestSettings = 1, kTrees = 2, kLeaves = 3, kJointRegressor = 4 };
inline constexpr std::size_t kForestSettingsBytes = 72;
inline constexpr std::size_t kTreeEntryBytes = 20;
inline constexpr std::size_t kNodeBytes = 28;
inline constexpr std::size_t kLeafEntryBytes = 8;
inline constexpr std::size_t kJointEntryBytes = 24;

inline constexpr int kJointCount = 21;        // the canonical joints (wrist, then 4 per finger)
inline constexpr int kLabelledPartCount = 17;  // palm, 15 digit segments, forearm
inline constexpr std::uint8_t kBackgroundLabel = 17;
inline constexpr int kMaxClasses = 32;
inline constexpr int kMaxImageSide = 65535;  // pixel coordinates are 16-bit, as in the toolchain

// A frame's pinhole camera. uvd -> xyz (mm): x = (u - cx) d / fx, y = (v - cy) d / fy (y_up:
// (cy - v) d / fy), z = d.
struct Intrinsics {
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  bool y_up = false;
};

// The camera the model was trained on; absent for models trained before cameras were recorded
// (their probe offsets are then used as they are, on any camera).
struct TrainingCamera {
  bool present = false;
  Intrinsics intrinsics;
  std::uint32_t width_px = 0, height_px = 0;
};

// The settings hf-predict runs the model with, fixed at export.
struct LabellingSettings {
  double segment_radius_mm = 0;      // 0: every valid pixel is hand
  double filter_radius_mm = 0;       // 0: no posterior filter
  double filter_depth_gate_mm = 15;
  double bandwidth_mm = 20;
  double min_probability = 0.2;
  int mean_shift_seeds = 6;
  int mean_shift_max_iterations = 30;
  double mean_shift_tolerance_mm = 0.1;
};

struct Joint {
  double xyz_mm[3] = {0, 0, 0};
  bool valid = false;
};

struct Labelling {
  int width_px = 0, height_px = 0, class_count = 0;
  std::vector<std::uint8_t> labels;        // [height][width]: the part at hand pixels, 17 elsewhere
  std::vector<std::uint32_t> pixel;        // the hand pixels, y * width + x, ascending
  std::vector<float> posterior;            // [pixel][class_count]: Eq. (4), unfiltered
  std::vector<std::uint8_t> forest_label;  // per hand pixel, the argmax of Eq. (4) before the filter
  std::array<Joint, kLabelledPartCount> part_centres{};  // per part, the mean-shift mode
  std::array<Joint, kJointCount> joints{};                // canonical joints, xyz mm in the frame's camera
};

namespace detail {

[[noreturn]] inline void fail(Status s, const std::string& message) { throw Error(s, message); }

// Little-endian reads at checked positions of one byte range.
class Bytes {
 public:
  Bytes(const unsigned char* data, std::size_t size, std::string what) : data_(data), size_(size), what_(std::move(what)) {}
  std::size_t size() const { return size_; }
  void need(std::size_t at, std::size_t n) const {
    if (at > size_ || n > size_ - at)
      fail(Status::kFormat, what_ + ": " + std::to_string(n) + " bytes at offset " + std::to_string(at) +
                                " run past its end (" + std::to_string(size_) + " bytes)");
  }
  std::uint8_t u8(std::size_t at) const {
    need(at, 1);
    return data_[at];
  }
  std::uint32_t u32(std::size_t at) const {
    need(at, 4);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | data_[at + i];
    return v;
  }
  std::uint64_t u64(std::size_t at) const {
    need(at, 8);
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | data_[at + i];
    return v;
  }
  std::int32_t i32(std::size_t at) const {
    const std::uint32_t u = u32(at);
    std::int32_t v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  float f32(std::size_t at) const {
    const std::uint32_t u = u32(at);
    float v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  double f64(std::size_t at) const {
    const std::uint64_t u = u64(at);
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  Bytes sub(std::uint64_t at, std::uint64_t n, const std::string& what) const {
    if (at > size_ || n > size_ - at)
      fail(Status::kFormat, what_ + ": " + what + " [" + std::to_string(at) + ", +" + std::to_string(n) +
                                ") runs past the end of the file (" + std::to_string(size_) + " bytes)");
    return Bytes(data_ + at, static_cast<std::size_t>(n), what);
  }
  const unsigned char* data() const { return data_; }

 private:
  const unsigned char* data_;
  std::size_t size_;
  std::string what_;
};

// a * b + c in 64 bits, or a format error when it overflows (counts from a hostile file).
inline std::uint64_t checked_size(std::uint64_t a, std::uint64_t b, std::uint64_t c, const std::string& what) {
  if (a != 0 && b > (std::numeric_limits<std::uint64_t>::max() - c) / a)
    fail(Status::kFormat, what + ": sizes overflow");
  return a * b + c;
}

inline void require(bool ok, const std::string& message) {
  if (!ok) fail(Status::kFormat, message);
}
inline bool finite_in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// |a - b|^2 summed as Eigen sums a 3-vector's squares: (x^2 + y^2) + z^2.
inline double squared_distance(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return (dx * dx + dy * dy) + dz * dz;
}

// round_offset_px of depth_difference_feature.hpp: round half up by a positive bias and truncation.
// The clamp keeps the cast defined for any product; a probe beyond 1e9 px is off-image either way.
inline int round_offset_px(float v) { return static_cast<int>(std::min(std::max(v, -1e9f), 1e9f) + 65536.5f) - 65536; }

struct Node {
  float u_dx, u_dy, v_dx, v_dy, threshold_mm;
  std::int32_t child[2];  // >= 0: split node of the same tree; < 0: leaf -1 - ref of the tree's leaves
};

struct Tree {
  std::int32_t root = -1;
  std::uint32_t node_begin = 0, split_count = 0, leaf_offset = 0, leaf_count = 0;
};

struct LeafSpan {
  std::uint32_t first = 0, count = 0;
};

// A hand pixel as the walks read it: its position and the offset scales of Eq. (1).
struct WalkPixel {
  std::int32_t x, y;
  float sx, sy;
};

#ifdef HFRT_AVX512_WALK
static_assert(sizeof(Node) == 28 && std::is_standard_layout<Node>::value, "node records are gathered 4 bytes at a time");

inline bool avx512_available() {
  static const bool available = (__builtin_cpu_init(), __builtin_cpu_supports("avx512f"));
  return available;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
// GCC 12 reports the deliberately undefined pass-through operand inside its own AVX-512 headers
// (_mm512_undefined_*) as maybe-uninitialized when they are inlined.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// The depths at (x + round_offset_px(dx sx), y + round_offset_px(dy sy)) of sixteen lanes: the
// scalar arithmetic lane by lane (multiply, add the bias, truncate, remove the bias); off-image
// lanes read the background. A gather reads 32 bits at image + 2 index, of which the low half is
// the depth (the probe image holds one element past its end).
__attribute__((target("avx512f"), always_inline)) inline __m512i probe16(__m512 dx, __m512 dy, __m512 sx, __m512 sy, __m512i x,
                                                                         __m512i y, __m512i w, __m512i h, const std::uint16_t* image,
                                                                         __mmask16 active, __m512i background) {
  // The product and the sum with explicit round-to-nearest: opaque to the compiler, which cannot
  // contract them into one fused multiply-add (AVX-512F has FMA) as it may plain vector operations.
  constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  const __m512 bias = _mm512_set1_ps(65536.5f);
  const __m512i unbias = _mm512_set1_epi32(65536);
  const __m512 ox = _mm512_add_round_ps(_mm512_mul_round_ps(dx, sx, kNearest), bias, kNearest);
  const __m512 oy = _mm512_add_round_ps(_mm512_mul_round_ps(dy, sy, kNearest), bias, kNearest);
  const __m512i px = _mm512_add_epi32(x, _mm512_sub_epi32(_mm512_cvttps_epi32(ox), unbias));
  const __m512i py = _mm512_add_epi32(y, _mm512_sub_epi32(_mm512_cvttps_epi32(oy), unbias));
  const __mmask16 inside = active & _mm512_cmplt_epu32_mask(px, w) & _mm512_cmplt_epu32_mask(py, h);
  const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(py, w), px);
  const __m512i v = _mm512_mask_i32gather_epi32(background, inside, index, image, 2);
  return _mm512_and_si512(v, _mm512_set1_epi32(0xffff));
}

// leaf[i] = the leaf reference (< 0) that pixel i reaches in the tree of `nodes` from `root` (>= 0):
// sixteen walks in lockstep, each step gathering the lanes' node records (record index node * 7 +
// field) and their two probes; a lane that reaches a leaf takes the next pixel. The leaves are
// the scalar walk's: the same float operations, each rounded on its own (probe16).
__attribute__((target("avx512f"))) inline void lockstep_walk(const Node* nodes, std::int32_t root, const std::uint16_t* image,
                                                             int width, int height, std::uint16_t background_mm,
                                                             const WalkPixel* pixel, std::size_t count, std::int32_t* leaf) {
  std::int32_t lane_node[16], lane_pixel[16], lane_x[16], lane_y[16];
  float lane_sx[16], lane_sy[16];
  std::size_t next = 0;
  __mmask16 active = 0;
  for (int l = 0; l < 16; ++l) lane_node[l] = 0, lane_pixel[l] = 0, lane_x[l] = 0, lane_y[l] = 0, lane_sx[l] = 0, lane_sy[l] = 0;
  for (int l = 0; l < 16 && next < count; ++l) {
    const WalkPixel& p = pixel[next];
    lane_pixel[l] = static_cast<std::int32_t>(next++), lane_x[l] = p.x, lane_y[l] = p.y, lane_sx[l] = p.sx, lane_sy[l] = p.sy;
    lane_node[l] = root;
    active = static_cast<__mmask16>(active | (1u << l));
  }
  const __m512i w = _mm512_set1_epi32(width), h = _mm512_set1_epi32(height), background = _mm512_set1_epi32(background_mm);
  const float* words = reinterpret_cast<const float*>(nodes);
  const std::int32_t* child_words = reinterpret_cast<const std::int32_t*>(nodes) + 5;
  __m512i node = _mm512_loadu_si512(lane_node);
  while (active) {
    const __m512i x = _mm512_loadu_si512(lane_x), y = _mm512_loadu_si512(lane_y);
    const __m512 sx = _mm512_loadu_ps(lane_sx), sy = _mm512_loadu_ps(lane_sy);
    const __m512 zero = _mm512_setzero_ps();
    const __m512i record = _mm512_sub_epi32(_mm512_slli_epi32(node, 3), node);  // node * 7
    const __m512 udx = _mm512_mask_i32gather_ps(zero, active, record, words + 0, 4);
    const __m512 udy = _mm512_mask_i32gather_ps(zero, active, record, words + 1, 4);
    const __m512 vdx = _mm512_mask_i32gather_ps(zero, active, record, words + 2, 4);
    const __m512 vdy = _mm512_mask_i32gather_ps(zero, active, record, words + 3, 4);
    const __m512 t = _mm512_mask_i32gather_ps(zero, active, record, words + 4, 4);
    const __m512i a = probe16(udx, udy, sx, sy, x, y, w, h, image, active, background);
    const __m512i b = probe16(vdx, vdy, sx, sy, x, y, w, h, image, active, background);
    const __m512 response = _mm512_sub_ps(_mm512_cvtepi32_ps(a), _mm512_cvtepi32_ps(b));
    const __mmask16 right = static_cast<__mmask16>(~_mm512_cmp_ps_mask(response, t, _CMP_LT_OQ));
    const __m512i slot = _mm512_mask_add_epi32(record, right, record, _mm512_set1_epi32(1));
    node = _mm512_mask_i32gather_epi32(node, active, slot, child_words, 4);
    const __mmask16 done = static_cast<__mmask16>(active & _mm512_cmplt_epi32_mask(node, _mm512_setzero_si512()));
    if (!done) continue;
    _mm512_storeu_si512(lane_node, node);
    for (unsigned m = done; m; m &= m - 1) {
      const int l = __builtin_ctz(m);
      leaf[lane_pixel[l]] = lane_node[l];
      active = static_cast<__mmask16>(active & ~(1u << l));
      if (next < count) {
        const WalkPixel& p = pixel[next];
        lane_pixel[l] = static_cast<std::int32_t>(next++), lane_x[l] = p.x, lane_y[l] = p.y, lane_sx[l] = p.sx, lane_sy[l] = p.sy;
        lane_node[l] = root;
        active = static_cast<__mmask16>(active | (1u << l));
      }
    }
    node = _mm512_loadu_si512(lane_node);
  }
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

}  // namespace detail

class Model {
 public:
  // A copy of the file's bytes is not kept: the tables are decoded into the model.
  static Model from_memory(const void* data, std::size_t size) {
    if (data == nullptr && size != 0) detail::fail(Status::kArgument, "runtime model: null data");
    Model m;
    try {
      m.decode(detail::Bytes(static_cast<const unsigned char*>(data), size, "runtime model"));
    } catch (const std::bad_alloc&) {
      detail::fail(Status::kOutOfMemory, "runtime model: out of memory while loading");
    }
    return m;
  }

  static Model from_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) detail::fail(Status::kIo, path + ": cannot open");
    std::vector<unsigned char> bytes;
    try {
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::bad_alloc&) {
      detail::fail(Status::kOutOfMemory, path + ": out of memory while reading");
    }
    if (in.bad()) detail::fail(Status::kIo, path + ": read error");
    try {
      return from_memory(bytes.data(), bytes.size());
    } catch (const Error& e) {
      throw Error(e.status(), path + ": " + e.what());
    }
  }

  int class_count() const { return class_count_; }
  std::size_t tree_count() const { return trees_.size(); }
  std::size_t leaf_count() const { return leaves_.size(); }
  const TrainingCamera& training_camera() const { return camera_; }
  const LabellingSettings& settings() const { return settings_; }
  std::uint32_t background_depth_mm() const { return background_mm_; }
  // The provenance of the export and of the model, JSON text (docs/runtime_format.md).
  const std::string& provenance_json() const { return provenance_; }

  // Whether label() walks the trees with AVX-512 when the CPU has it (the default); both walks
  // reach the same leaves, the scalar one runs on any CPU.
  void set_vector_walk(bool enabled) { vector_walk_ = enabled; }

  // Labels a depth image of `width` x `height` pixels, row-major, in millimetres: 0 is an invalid
  // pixel (uint16), or any value that is not finite and > 0 (float). `hand_centre_mm` (x, y, z in
  // the frame's camera) is needed when the model segments the hand by radius
  // (settings().segment_radius_mm > 0); the toolchain takes the centre of the annotated joints.
  Labelling label(const std::uint16_t* depth_mm, int width, int height, const Intrinsics& camera,
                  const double* hand_centre_mm = nullptr) const {
    return label_impl(depth_mm, width, height, camera, hand_centre_mm);
  }
  Labelling label(const float* depth_mm, int width, int height, const Intrinsics& camera,
                  const double* hand_centre_mm = nullptr) const {
    return label_impl(depth_mm, width, height, camera, hand_centre_mm);
  }

 private:
  bool vector_walk_ = true;
  int class_count_ = 0;
  std::uint32_t background_mm_ = 10000;
  TrainingCamera camera_;
  LabellingSettings settings_;
  std::string provenance_;
  std::vector<detail::Tree> trees_;
  std::vector<detail::Node> nodes_;
  std::vector<detail::LeafSpan> leaves_;
  std::vector<float> probability_;
  std::vector<std::uint8_t> class_;
  std::array<std::int32_t, kJointCount> part_a_{}, part_b_{};
  std::array<double, kJointCount> t_{}, zeta_mm_{};

  // ---- loading -------------------------------------------------------------------------------
  void decode(const detail::Bytes& file) {
    using detail::require;
    file.need(0, kHeaderBytes);
    require(std::memcmp(file.data(), kMagic, sizeof kMagic) == 0, "runtime model: wrong magic (not an hf-export file)");
    const std::uint32_t version = file.u32(8), kind = file.u32(12);
    if (version != kFormatVersion)
      detail::fail(Status::kVersion, "runtime model: format version " + std::to_string(version) +
                                         " is not supported (this reader reads " + std::to_string(kFormatVersion) + ")");
    if (kind != kHandPartForestKind)
      detail::fail(Status::kVersion, "runtime model: model kind " + std::to_string(kind) + " is not supported (this reader reads 1, the hand-part forest)");
    require(file.u32(16) == kHeaderBytes, "runtime model: header size " + std::to_string(file.u32(16)) + ", expected 104");
    const std::uint32_t sections = file.u32(20);
    require(file.u64(24) == file.size(), "runtime model: the header states " + std::to_string(file.u64(24)) +
                                             " bytes, the file has " + std::to_string(file.size()) + " (truncated?)");
    const detail::Bytes table = file.sub(file.u64(32), detail::checked_size(sections, kSectionEntryBytes, 0, "section table"), "section table");
    const detail::Bytes prov = file.sub(file.u64(40), file.u64(48), "provenance");
    provenance_.assign(reinterpret_cast<const char*>(prov.data()), prov.size());
    decode_camera(file);

    const detail::Bytes* found[5] = {};
    std::vector<detail::Bytes> bodies;
    bodies.reserve(sections);
    for (std::uint32_t s = 0; s < sections; ++s) {
      const std::size_t e = static_cast<std::size_t>(s) * kSectionEntryBytes;
      const std::uint32_t k = table.u32(e);
      bodies.push_back(file.sub(table.u64(e + 8), table.u64(e + 16), "section " + std::to_string(s) + " (kind " + std::to_string(k) + ")"));
      if (k < 1 || k > 4) continue;  // a section kind of a later reader: not needed by this model kind
      require(found[k] == nullptr, "runtime model: section kind " + std::to_string(k) + " appears twice");
      found[k] = &bodies.back();
    }
    for (int k = 1; k <= 4; ++k) require(found[k] != nullptr, "runtime model: section kind " + std::to_string(k) + " is missing");
    decode_settings(*found[1]);
    decode_leaves(*found[3]);
    decode_trees(*found[2]);
    decode_joint_regressor(*found[4]);
  }

  void decode_camera(const detail::Bytes& file) {
    const std::uint32_t present = file.u32(56), y_up = file.u32(60);
    detail::require(present <= 1 && y_up <= 1, "runtime model: training camera flags must be 0 or 1");
    camera_.present = present == 1;
    camera_.intrinsics = {file.f64(64), file.f64(72), file.f64(80), file.f64(88), y_up == 1};
    camera_.width_px = file.u32(96), camera_.height_px = file.u32(100);
    if (camera_.present)
      detail::require(detail::finite_in(camera_.intrinsics.fx_px, 1e-3, 1e7) && detail::finite_in(camera_.intrinsics.fy_px, 1e-3, 1e7),
                      "runtime model: the training camera's focal lengths must be finite and positive");
  }

  void decode_settings(const detail::Bytes& b) {
    using detail::finite_in;
    using detail::require;
    require(b.size() == kForestSettingsBytes, "forest settings: " + std::to_string(b.size()) + " bytes, expected 72");
    const std::uint32_t classes = b.u32(0), trees = b.u32(4), background = b.u32(8), seeds = b.u32(12), iterations = b.u32(16);
    require(classes >= 1 && classes <= kMaxClasses, "forest settings: class count " + std::to_string(classes) + " outside 1..32");
    require(trees >= 1 && trees <= 100000, "forest settings: tree count " + std::to_string(trees) + " outside 1..100000");
    require(background >= 2 && background <= 65535, "forest settings: background depth " + std::to_string(background) + " outside 2..65535");
    require(seeds >= 1 && seeds <= 1000 && iterations >= 1 && iterations <= 100000, "forest settings: mean-shift seeds or iterations out of range");
    class_count_ = static_cast<int>(classes), background_mm_ = background;
    trees_.resize(trees);
    settings_.segment_radius_mm = b.f64(24), settings_.filter_radius_mm = b.f64(32), settings_.filter_depth_gate_mm = b.f64(40);
    settings_.bandwidth_mm = b.f64(48), settings_.min_probability = b.f64(56), settings_.mean_shift_tolerance_mm = b.f64(64);
    settings_.mean_shift_seeds = static_cast<int>(seeds), settings_.mean_shift_max_iterations = static_cast<int>(iterations);
    require(finite_in(settings_.segment_radius_mm, 0, 2000) && finite_in(settings_.filter_radius_mm, 0, 200) &&
                finite_in(settings_.filter_depth_gate_mm, 1e-9, 2000) && finite_in(settings_.bandwidth_mm, 1e-9, 1000) &&
                finite_in(settings_.min_probability, 0, 1) && finite_in(settings_.mean_shift_tolerance_mm, 0, 1000),
            "forest settings: a radius, gate, bandwidth, probability or tolerance is out of range");
  }

  void decode_leaves(const detail::Bytes& b) {
    using detail::require;
    const std::uint64_t L = b.u32(0), E = b.u32(4);
    require(b.size() == detail::checked_size(L, kLeafEntryBytes, 8, "leaves") + detail::checked_size(E, 5, 0, "leaves"),
            "leaves: " + std::to_string(b.size()) + " bytes do not hold " + std::to_string(L) + " leaves and " + std::to_string(E) + " entries");
    leaves_.resize(L), probability_.resize(E), class_.resize(E);
    const std::size_t prob_at = 8 + L * kLeafEntryBytes, class_at = prob_at + 4 * E;
    for (std::size_t k = 0; k < E; ++k) {
      probability_[k] = b.f32(prob_at + 4 * k), class_[k] = b.u8(class_at + k);
      require(std::isfinite(probability_[k]) && probability_[k] >= 0 && probability_[k] <= 1.0001f,
              "leaves: entry " + std::to_string(k) + " has probability outside [0, 1]");
      require(class_[k] < class_count_, "leaves: entry " + std::to_string(k) + " names class " + std::to_string(class_[k]));
    }
    for (std::size_t l = 0; l < L; ++l) {
      leaves_[l] = {b.u32(8 + l * kLeafEntryBytes), b.u32(12 + l * kLeafEntryBytes)};
      require(leaves_[l].count <= static_cast<std::uint32_t>(class_count_) && leaves_[l].first <= E && leaves_[l].count <= E - leaves_[l].first,
              "leaves: leaf " + std::to_string(l) + " spans entries outside the table");
    }
  }

  void decode_trees(const detail::Bytes& b) {
    using detail::require;
    const std::size_t T = trees_.size();
    std::uint64_t total = 0;
    for (std::size_t t = 0; t < T; ++t) {
      const std::size_t at = t * kTreeEntryBytes;
      detail::Tree& tree = trees_[t];
      tree = {b.i32(at), b.u32(at + 4), b.u32(at + 8), b.u32(at + 12), b.u32(at + 16)};
      const std::string tw = "trees: tree " + std::to_string(t);
      require(tree.node_begin == total, tw + " does not start where the previous tree ends");
      require(tree.leaf_count >= 1 && tree.leaf_offset <= leaves_.size() && tree.leaf_count <= leaves_.size() - tree.leaf_offset,
              tw + ": its leaves lie outside the leaf table");
      total += tree.split_count;
    }
    require(b.size() == detail::checked_size(T, kTreeEntryBytes, 0, "trees") + detail::checked_size(total, kNodeBytes, 0, "trees"),
            "trees: " + std::to_string(b.size()) + " bytes do not hold " + std::to_string(T) + " trees of " + std::to_string(total) + " nodes");
    nodes_.resize(total);
    const std::size_t base = T * kTreeEntryBytes;
    for (std::size_t t = 0; t < T; ++t) {
      const detail::Tree& tree = trees_[t];
      // Children point forward (breadth-first order), so every walk ends at a leaf.
      auto check_ref = [&](std::int32_t r, std::int64_t from) {
        const bool ok = r < 0 ? static_cast<std::uint32_t>(-1 - static_cast<std::int64_t>(r)) < tree.leaf_count
                              : r > from && static_cast<std::uint32_t>(r) < tree.split_count;
        require(ok, "trees: tree " + std::to_string(t) + ", node " + std::to_string(from) + ": child " + std::to_string(r) + " out of range");
      };
      check_ref(tree.root, -1);
      for (std::uint32_t i = 0; i < tree.split_count; ++i) {
        const std::size_t at = base + (static_cast<std::size_t>(tree.node_begin) + i) * kNodeBytes;
        detail::Node& n = nodes_[tree.node_begin + i];
        n = {b.f32(at), b.f32(at + 4), b.f32(at + 8), b.f32(at + 12), b.f32(at + 16), {b.i32(at + 20), b.i32(at + 24)}};
        for (float o : {n.u_dx, n.u_dy, n.v_dx, n.v_dy, n.threshold_mm})
          require(std::isfinite(o) && std::fabs(o) <= 1e6f, "trees: tree " + std::to_string(t) + ", node " + std::to_string(i) + ": offset or threshold not finite");
        check_ref(n.child[0], i);
        check_ref(n.child[1], i);
      }
    }
  }

  void decode_joint_regressor(const detail::Bytes& b) {
    using detail::require;
    require(b.size() == 8 + kJointCount * kJointEntryBytes && b.u32(0) == kJointCount,
            "joint regressor: expected 21 joints in 512 bytes");
    for (int j = 0; j < kJointCount; ++j) {
      const std::size_t at = 8 + static_cast<std::size_t>(j) * kJointEntryBytes;
      part_a_[j] = b.i32(at), part_b_[j] = b.i32(at + 4), t_[j] = b.f64(at + 8), zeta_mm_[j] = b.f64(at + 16);
      require(part_a_[j] >= 0 && part_a_[j] < kLabelledPartCount && part_b_[j] >= 0 && part_b_[j] < kLabelledPartCount,
              "joint regressor: joint " + std::to_string(j) + " refers to a part outside 0..16");
      require(std::isfinite(t_[j]) && std::isfinite(zeta_mm_[j]), "joint regressor: joint " + std::to_string(j) + " is not finite");
    }
  }

  // ---- labelling ------------------------------------------------------------------------------
  static void check_image(const void* depth, int width, int height, const Intrinsics& c) {
    if (depth == nullptr) detail::fail(Status::kArgument, "label: null depth image");
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
      detail::fail(Status::kArgument, "label: image size " + std::to_string(width) + " x " + std::to_string(height) + " outside 1..65535");
    if (!detail::finite_in(c.fx_px, 1e-3, 1e7) || !detail::finite_in(c.fy_px, 1e-3, 1e7) || !std::isfinite(c.cx_px) || !std::isfinite(c.cy_px))
      detail::fail(Status::kArgument, "label: intrinsics must be finite with focal lengths in (0, 1e7] px");
  }

  template <typename T>
  Labelling label_impl(const T* depth, int width, int height, const Intrinsics& camera, const double* hand_centre_mm) const {
    check_image(depth, width, height, camera);
    if (settings_.segment_radius_mm > 0 &&
        (hand_centre_mm == nullptr || !std::isfinite(hand_centre_mm[0]) || !std::isfinite(hand_centre_mm[1]) || !std::isfinite(hand_centre_mm[2])))
      detail::fail(Status::kArgument, "label: this model keeps the pixels within " + std::to_string(settings_.segment_radius_mm) +
                                          " mm of the hand centre: pass a finite hand centre");
    const std::size_t N = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> depth_mm(N, 0.0f);
    std::vector<std::uint8_t> valid(N, 0);
    for (std::size_t p = 0; p < N; ++p) {
      const float d = static_cast<float>(depth[p]);
      if (std::isfinite(d) && d > 0.0f) depth_mm[p] = d, valid[p] = 1;
    }
    Labelling out;
    out.width_px = width, out.height_px = height, out.class_count = class_count_;
    out.labels.assign(N, kBackgroundLabel);
    segment(depth_mm, valid, width, height, camera, hand_centre_mm, out.pixel);
    const std::vector<std::uint16_t> probe = probe_image(depth_mm, out.pixel, N);
    posteriors(probe, width, height, camera, out.pixel, out.posterior);
    const std::size_t C = static_cast<std::size_t>(class_count_);
    auto argmax_rows = [&](const std::vector<float>& posterior, std::vector<std::uint8_t>& label) {
      label.resize(out.pixel.size());
      for (std::size_t i = 0; i < out.pixel.size(); ++i) {
        const float* row = posterior.data() + i * C;
        label[i] = static_cast<std::uint8_t>(std::max_element(row, row + C) - row);  // lowest class on ties
      }
    };
    argmax_rows(out.posterior, out.forest_label);
    std::vector<std::uint8_t> label = out.forest_label;
    if (settings_.filter_radius_mm > 0 && !out.pixel.empty()) {
      std::vector<float> filtered = out.posterior;
      filter_posteriors(depth_mm, width, height, camera.fx_px, out.pixel, filtered);
      argmax_rows(filtered, label);
    }
    for (std::size_t i = 0; i < out.pixel.size(); ++i) out.labels[out.pixel[i]] = label[i];
    part_modes(out, depth_mm, camera);
    apply_joint_regressor(out);
    return out;
  }

  static void uvd_to_xyz(const Intrinsics& c, int u, int v, double d, double* xyz) {
    const double y = c.y_up ? (c.cy_px - v) * d / c.fy_px : (v - c.cy_px) * d / c.fy_px;
    xyz[0] = (u - c.cx_px) * d / c.fx_px, xyz[1] = y, xyz[2] = d;
  }

  // Stage 1 (hand_segmentation.cpp).
  void segment(const std::vector<float>& depth_mm, const std::vector<std::uint8_t>& valid, int width, int height,
               const Intrinsics& camera, const double* centre, std::vector<std::uint32_t>& pixel) const {
    const double r = settings_.segment_radius_mm, r2 = r * r;
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u) {
        const std::size_t p = static_cast<std::size_t>(v) * width + u;
        if (!valid[p]) continue;
        if (r > 0) {
          double xyz[3];
          uvd_to_xyz(camera, u, v, depth_mm[p], xyz);
          if (detail::squared_distance(xyz, centre) > r2) continue;
        }
        pixel.push_back(static_cast<std::uint32_t>(p));
      }
  }

  // Stage 2 (probe_image.cpp), over the whole image instead of the hand's bounding box: the same
  // reads, as the toolchain's crop holds background around the hand too.
  std::vector<std::uint16_t> probe_image(const std::vector<float>& depth_mm, const std::vector<std::uint32_t>& pixel, std::size_t N) const {
    // One element past the image, so that a 32-bit gather of the last pixel stays inside.
    std::vector<std::uint16_t> probe(N + 1, static_cast<std::uint16_t>(background_mm_));
    const float max_mm = static_cast<float>(background_mm_) - 1.0f;
    for (std::uint32_t p : pixel)
      probe[p] = static_cast<std::uint16_t>(std::clamp(std::lround(depth_mm[p]), 1l, static_cast<long>(max_mm)));
    return probe;
  }

  // Stage 3: Eq. (4), P(c | I, x) = 1/T sum_t P_t(c | leaf_t(x)), summed tree by tree from 0 in
  // ascending class order (the sparse leaf rows of leaf_posterior_table.hpp), then times 1/T.
  void posteriors(const std::vector<std::uint16_t>& probe, int width, int height, const Intrinsics& camera,
                  const std::vector<std::uint32_t>& pixel, std::vector<float>& out) const {
    const std::size_t C = static_cast<std::size_t>(class_count_);
    out.assign(pixel.size() * C, 0.0f);
    // The frame's focal length over the training camera's, one double division and one cast.
    const float ratio_x = camera_.present ? static_cast<float>(camera.fx_px / camera_.intrinsics.fx_px) : 1.0f;
    const float ratio_y = camera_.present ? static_cast<float>(camera.fy_px / camera_.intrinsics.fy_px) : 1.0f;
    const std::uint16_t background = static_cast<std::uint16_t>(background_mm_);
    auto at = [&](int x, int y) -> float {
      if (static_cast<unsigned>(x) >= static_cast<unsigned>(width) || static_cast<unsigned>(y) >= static_cast<unsigned>(height))
        return static_cast<float>(background);
      return static_cast<float>(probe[static_cast<std::size_t>(y) * width + x]);
    };
    // Per pixel: its position and the offset scales of Eq. (1), 1000 / I(x) times the camera ratio.
    std::vector<detail::WalkPixel> probes(pixel.size());
    for (std::size_t i = 0; i < pixel.size(); ++i) {
      const int x = static_cast<int>(pixel[i] % static_cast<std::uint32_t>(width)), y = static_cast<int>(pixel[i] / static_cast<std::uint32_t>(width));
      const float scale = 1000.0f / at(x, y);
      probes[i] = {x, y, scale * ratio_x, scale * ratio_y};
    }
    // Each tree walks a batch of pixels first (sixteen in AVX-512 lockstep when the CPU has it and
    // the gather indices fit in 32 bits, otherwise sixteen scalar walks in flight so that their
    // cache misses overlap, as the toolchain's walks); then each pixel adds the row of the leaf it
    // reached, tree after tree, so the sums run in the toolchain's order.
    constexpr std::size_t kBatch = 256, kSlots = 16;
    std::int32_t reached[kBatch];
#ifdef HFRT_AVX512_WALK
    const bool lockstep = vector_walk_ && detail::avx512_available() && probe.size() < (std::size_t{1} << 31);
#endif
    const float inv = 1.0f / static_cast<float>(trees_.size());
    for (std::size_t b0 = 0; b0 < pixel.size(); b0 += kBatch) {
      const std::size_t n = std::min(kBatch, pixel.size() - b0);
      for (const detail::Tree& tree : trees_) {
        const detail::Node* nodes = nodes_.data() + tree.node_begin;
        if (tree.root < 0) {
          std::fill(reached, reached + n, tree.root);
#ifdef HFRT_AVX512_WALK
        } else if (lockstep && tree.split_count < 0x7fffffffu / 7) {
          detail::lockstep_walk(nodes, tree.root, probe.data(), width, height, background, probes.data() + b0, n, reached);
#endif
        } else {
          struct Walk {
            std::int32_t node;
            std::size_t i;
          };
          Walk pool[kSlots];
          std::size_t active = 0, next = 0;
          while (active < kSlots && next < n) pool[active++] = {tree.root, next++};
          while (active > 0)
            for (std::size_t k = 0; k < active;) {
              Walk& w = pool[k];
              const detail::WalkPixel& p = probes[b0 + w.i];
              const detail::Node& s = nodes[w.node];
              const float a = at(p.x + detail::round_offset_px(s.u_dx * p.sx), p.y + detail::round_offset_px(s.u_dy * p.sy));
              const float b = at(p.x + detail::round_offset_px(s.v_dx * p.sx), p.y + detail::round_offset_px(s.v_dy * p.sy));
              w.node = s.child[(a - b) < s.threshold_mm ? 0 : 1];
              if (w.node >= 0) {
                ++k;
                continue;
              }
              reached[w.i] = w.node;  // a leaf: the slot takes the next pixel, or the last walk
              if (next < n)
                w = {tree.root, next++}, ++k;
              else
                w = pool[--active];
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
          const detail::LeafSpan& leaf = leaves_[tree.leaf_offset + static_cast<std::uint32_t>(-1 - reached[i])];
          float* o = out.data() + (b0 + i) * C;
          for (std::uint32_t k = leaf.first; k < leaf.first + leaf.count; ++k) o[class_[k]] += probability_[k];
        }
      }
      for (std::size_t i = b0 * C; i < (b0 + n) * C; ++i) out[i] *= inv;
    }
  }

  // Stage 4 (posterior_filter.cpp): a row pass, then a column pass, each the mean of the hand
  // pixels within r_px = round(radius f / I(x)) steps whose depth is within the gate.
  void filter_posteriors(const std::vector<float>& depth_mm, int width, int height, double focal_px,
                         const std::vector<std::uint32_t>& pixel, std::vector<float>& posterior) const {
    const std::size_t C = static_cast<std::size_t>(class_count_);
    std::vector<std::int32_t> slot(depth_mm.size(), -1);
    for (std::size_t i = 0; i < pixel.size(); ++i) slot[pixel[i]] = static_cast<std::int32_t>(i);
    std::vector<int> r_px(pixel.size());
    for (std::size_t i = 0; i < pixel.size(); ++i)
      r_px[i] = static_cast<int>(std::lround(settings_.filter_radius_mm * focal_px / std::max(1.0f, depth_mm[pixel[i]])));
    const float gate = static_cast<float>(settings_.filter_depth_gate_mm);
    auto pass = [&](bool along_rows, const std::vector<float>& in, std::vector<float>& out) {
      out.assign(in.size(), 0.0f);
      for (std::size_t i = 0; i < pixel.size(); ++i) {
        const int x = static_cast<int>(pixel[i] % static_cast<std::uint32_t>(width)), y = static_cast<int>(pixel[i] / static_cast<std::uint32_t>(width));
        const float d = depth_mm[pixel[i]];
        const int r = r_px[i];
        const int lo = along_rows ? std::max(0, x - r) : std::max(0, y - r);
        const int hi = along_rows ? std::min(width - 1, x + r) : std::min(height - 1, y + r);
        float* o = out.data() + i * C;
        int votes = 0;
        for (int k = lo; k <= hi; ++k) {
          const std::size_t q = along_rows ? static_cast<std::size_t>(y) * width + k : static_cast<std::size_t>(k) * width + x;
          const std::int32_t j = slot[q];
          if (j < 0 || std::fabs(depth_mm[q] - d) > gate) continue;
          const float* row = in.data() + static_cast<std::size_t>(j) * C;
          for (std::size_t c = 0; c < C; ++c) o[c] += row[c];
          ++votes;
        }
        const float inv = 1.0f / static_cast<float>(votes);  // >= 1: the pixel votes for itself
        for (std::size_t c = 0; c < C; ++c) o[c] *= inv;
      }
    };
    std::vector<float> rows;
    pass(true, posterior, rows);
    pass(false, rows, posterior);
  }

  struct WeightedPoint {
    double xyz_mm[3];
    double weight;
  };

  // One mean-shift ascent from x; returns the density at the mode (part_mean_shift.cpp).
  double ascend(const std::vector<WeightedPoint>& pts, double* x) const {
    const double inv_b2 = 1.0 / (settings_.bandwidth_mm * settings_.bandwidth_mm);
    for (int it = 0; it < settings_.mean_shift_max_iterations; ++it) {
      double num[3] = {0, 0, 0}, den = 0;
      for (const WeightedPoint& p : pts) {
        const double k = p.weight * std::exp(-detail::squared_distance(p.xyz_mm, x) * inv_b2);
        for (int a = 0; a < 3; ++a) num[a] += k * p.xyz_mm[a];
        den += k;
      }
      if (den <= 0) break;
      const double next[3] = {num[0] / den, num[1] / den, num[2] / den};
      const double step = std::sqrt(detail::squared_distance(next, x));
      std::copy(next, next + 3, x);
      if (step < settings_.mean_shift_tolerance_mm) break;
    }
    double density = 0;
    for (const WeightedPoint& p : pts) density += p.weight * std::exp(-detail::squared_distance(p.xyz_mm, x) * inv_b2);
    return density;
  }

  // Stage 5: per part, the highest-density mode of f_c(x) = sum_i w_ic exp(-|x - x_i|^2 / b^2),
  // w_ic = P(c | I, x_i) z_i^2 (Shotton et al. Eq. 7), from seeds spread over the weight ranking.
  void part_modes(Labelling& out, const std::vector<float>& depth_mm, const Intrinsics& camera) const {
    const std::size_t C = static_cast<std::size_t>(class_count_), n = out.pixel.size();
    std::vector<double> xyz(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const int x = static_cast<int>(out.pixel[i] % static_cast<std::uint32_t>(out.width_px)), y = static_cast<int>(out.pixel[i] / static_cast<std::uint32_t>(out.width_px));
      uvd_to_xyz(camera, x, y, depth_mm[out.pixel[i]], &xyz[3 * i]);
    }
    for (int c = 0; c < std::min(class_count_, kLabelledPartCount); ++c) {
      std::vector<WeightedPoint> pts;
      for (std::size_t i = 0; i < n; ++i) {
        const double p = out.posterior[i * C + static_cast<std::size_t>(c)];
        const double z = xyz[3 * i + 2];
        if (p >= settings_.min_probability) pts.push_back({{xyz[3 * i], xyz[3 * i + 1], z}, p * z * z * 1e-6});
      }
      if (pts.empty()) continue;
      std::vector<std::size_t> order(pts.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pts[a].weight > pts[b].weight; });
      const int seeds = std::max(1, std::min<int>(settings_.mean_shift_seeds, static_cast<int>(std::min<std::size_t>(pts.size(), 1u << 30))));
      double best = -1;
      Joint& centre = out.part_centres[static_cast<std::size_t>(c)];
      for (int k = 0; k < seeds; ++k) {
        const std::size_t start = order[static_cast<std::size_t>(k) * (pts.size() - 1) / static_cast<std::size_t>(std::max(1, seeds - 1))];
        double x[3] = {pts[start].xyz_mm[0], pts[start].xyz_mm[1], pts[start].xyz_mm[2]};
        const double density = ascend(pts, x);
        if (density > best) best = density, std::copy(x, x + 3, centre.xyz_mm);
      }
      centre.valid = true;
    }
  }

  // Stage 6: joint_j = m_a + t_j (m_b - m_a) + zeta_j e_z; a missing part falls back to the other,
  // two missing parts to the centre of the parts found; no part at all leaves every joint invalid.
  void apply_joint_regressor(Labelling& out) const {
    double centre[3] = {0, 0, 0};
    int parts = 0;
    for (const Joint& m : out.part_centres)
      if (m.valid) {
        for (int a = 0; a < 3; ++a) centre[a] += m.xyz_mm[a];
        ++parts;
      }
    if (parts == 0) return;
    for (double& v : centre) v /= parts;
    for (int j = 0; j < kJointCount; ++j) {
      const Joint& ma = out.part_centres[static_cast<std::size_t>(part_a_[j])];
      const Joint& mb = out.part_centres[static_cast<std::size_t>(part_b_[j])];
      const double* from = ma.valid ? ma.xyz_mm : mb.valid ? mb.xyz_mm : centre;
      Joint& joint = out.joints[static_cast<std::size_t>(j)];
      std::copy(from, from + 3, joint.xyz_mm);
      if (ma.valid && mb.valid)
        for (int a = 0; a < 3; ++a) joint.xyz_mm[a] += t_[j] * (mb.xyz_mm[a] - joint.xyz_mm[a]);
      joint.xyz_mm[2] += zeta_mm_[j];
      joint.valid = true;
    }
  }
};

}  // namespace hfrt
