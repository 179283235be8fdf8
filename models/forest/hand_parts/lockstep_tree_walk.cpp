#include "models/forest/hand_parts/lockstep_tree_walk.hpp"

#include "models/forest/engine/cpu_features.hpp"

#include <cstddef>
#include <limits>
#include <type_traits>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HF_LOCKSTEP_AVX512 1
// GCC 12 reports the deliberately undefined pass-through operand inside its own AVX-512 headers
// (_mm512_undefined_*) as maybe-uninitialized when they are inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace hf::forest {

namespace {
using Node = SplitNode<DepthDifferenceFeature>;
static_assert(std::is_standard_layout_v<Node> && sizeof(Node) % 4 == 0, "node records are gathered 4 bytes at a time");
constexpr int kNodeWords = sizeof(Node) / 4;  // 7: the record stride of the gathers, in 4-byte words
static_assert(kNodeWords == 7, "the kernel multiplies by 7 as (n << 3) - n");
// Word offsets of the fields in a record (the gathers' base pointers).
constexpr std::size_t word(std::size_t byte_offset) { return byte_offset / 4; }
constexpr std::size_t kUdx = word(offsetof(Node, feature) + offsetof(DepthDifferenceFeature, u_dx_px_m));
constexpr std::size_t kUdy = word(offsetof(Node, feature) + offsetof(DepthDifferenceFeature, u_dy_px_m));
constexpr std::size_t kVdx = word(offsetof(Node, feature) + offsetof(DepthDifferenceFeature, v_dx_px_m));
constexpr std::size_t kVdy = word(offsetof(Node, feature) + offsetof(DepthDifferenceFeature, v_dy_px_m));
constexpr std::size_t kThreshold = word(offsetof(Node, threshold));
constexpr std::size_t kChild = word(offsetof(Node, child));
}  // namespace

bool lockstep_walk_fits(const TreeTable<DepthDifferenceFeature>& tree) {
  return tree.split_count() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / kNodeWords);
}

#ifdef HF_LOCKSTEP_AVX512
bool lockstep_walk_available() { return cpu_has_avx512f(); }

namespace {
struct Lanes {
  std::int32_t node[16], pixel[16], cx[16], cy[16];
  float scale_x[16], scale_y[16];
};

__attribute__((target("avx512f"), always_inline)) inline __m512i probe_depth(__m512 dx, __m512 dy, __m512 scale_x,
                                                                            __m512 scale_y,
                                                                            __m512i cx, __m512i cy, __m512i w,
                                                                            __m512i h, const std::uint16_t* crop,
                                                                            __mmask16 active, __m512i background) {
  const __m512 bias = _mm512_set1_ps(65536.5f);
  const __m512i unbias = _mm512_set1_epi32(65536);
  const __m512i px = _mm512_add_epi32(cx, _mm512_sub_epi32(_mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(dx, scale_x), bias)), unbias));
  const __m512i py = _mm512_add_epi32(cy, _mm512_sub_epi32(_mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(dy, scale_y), bias)), unbias));
  const __mmask16 inside = active & _mm512_cmplt_epu32_mask(px, w) & _mm512_cmplt_epu32_mask(py, h);
  const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(py, w), px);
  // 32 bits at crop + 2 index: the low half is the depth (ProbeImage keeps one element past its crop).
  const __m512i v = _mm512_mask_i32gather_epi32(background, inside, index, crop, 2);
  return _mm512_and_si512(v, _mm512_set1_epi32(0xffff));
}
}  // namespace

__attribute__((target("avx512f"))) void lockstep_walk(const TreeTable<DepthDifferenceFeature>& tree, const ProbeImage& image,
                                                      const std::uint16_t* x_px, const std::uint16_t* y_px,
                                                      std::size_t count, NodeRef* leaf) {
  if (tree.root < 0) {
    for (std::size_t i = 0; i < count; ++i) leaf[i] = tree.root;
    return;
  }
  const std::uint16_t* crop = image.crop_data();
  const __m512i w = _mm512_set1_epi32(image.crop_width()), h = _mm512_set1_epi32(image.crop_height());
  const __m512i background = _mm512_set1_epi32(image.background_mm());
  Lanes lanes;
  std::size_t next = 0;
  __mmask16 active = 0;
  // Lane l takes the next pixel, starting at the root: the offset scale per axis as
  // HandPartForest::leaf_at computes it.
  auto start = [&](int l) {
    const std::size_t i = next++;
    lanes.pixel[l] = static_cast<std::int32_t>(i);
    lanes.cx[l] = x_px[i] - image.crop_x0(), lanes.cy[l] = y_px[i] - image.crop_y0();
    const ProbeScale s = probe_scale(static_cast<float>(image.at(x_px[i], y_px[i])), image.ratios());
    lanes.scale_x[l] = s.x, lanes.scale_y[l] = s.y;
    lanes.node[l] = tree.root;
    active |= static_cast<__mmask16>(1u << l);
  };
  for (int l = 0; l < 16 && next < count; ++l) start(l);
  __m512i node = _mm512_loadu_si512(lanes.node);
  // The fields of one record, as words from the start of the table: the lane's word index is
  // node * 7 (the record), each gather's base pointer adds the field.
  const float* words = reinterpret_cast<const float*>(tree.nodes.data());
  const std::int32_t* child_words = reinterpret_cast<const std::int32_t*>(tree.nodes.data()) + kChild;
  while (active) {
    const __m512i cx = _mm512_loadu_si512(lanes.cx), cy = _mm512_loadu_si512(lanes.cy);
    const __m512 scale_x = _mm512_loadu_ps(lanes.scale_x), scale_y = _mm512_loadu_ps(lanes.scale_y);
    const __m512 zero = _mm512_setzero_ps();
    const __m512i record = _mm512_sub_epi32(_mm512_slli_epi32(node, 3), node);  // node * 7
    const __m512 udx = _mm512_mask_i32gather_ps(zero, active, record, words + kUdx, 4);
    const __m512 udy = _mm512_mask_i32gather_ps(zero, active, record, words + kUdy, 4);
    const __m512 vdx = _mm512_mask_i32gather_ps(zero, active, record, words + kVdx, 4);
    const __m512 vdy = _mm512_mask_i32gather_ps(zero, active, record, words + kVdy, 4);
    const __m512 t = _mm512_mask_i32gather_ps(zero, active, record, words + kThreshold, 4);
    const __m512i a = probe_depth(udx, udy, scale_x, scale_y, cx, cy, w, h, crop, active, background);
    const __m512i b = probe_depth(vdx, vdy, scale_x, scale_y, cx, cy, w, h, crop, active, background);
    const __m512 response = _mm512_sub_ps(_mm512_cvtepi32_ps(a), _mm512_cvtepi32_ps(b));
    // child[1] (right) unless response < threshold, as SplitNode::next.
    const __mmask16 right = static_cast<__mmask16>(~_mm512_cmp_ps_mask(response, t, _CMP_LT_OQ));
    const __m512i slot = _mm512_mask_add_epi32(record, right, record, _mm512_set1_epi32(1));
    node = _mm512_mask_i32gather_epi32(node, active, slot, child_words, 4);
    const __mmask16 done = active & _mm512_cmplt_epi32_mask(node, _mm512_setzero_si512());
    if (!done) continue;
    _mm512_storeu_si512(lanes.node, node);
    for (unsigned m = done; m; m &= m - 1) {
      const int l = __builtin_ctz(m);
      leaf[lanes.pixel[l]] = lanes.node[l];
      active &= static_cast<__mmask16>(~(1u << l));
      if (next < count) start(l);
    }
    node = _mm512_loadu_si512(lanes.node);
  }
}
#else
bool lockstep_walk_available() { return false; }
void lockstep_walk(const TreeTable<DepthDifferenceFeature>&, const ProbeImage&, const std::uint16_t*, const std::uint16_t*, std::size_t,
                   NodeRef*) {}
#endif

}  // namespace hf::forest
