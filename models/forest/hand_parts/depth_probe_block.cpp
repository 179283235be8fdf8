#include "models/forest/hand_parts/depth_probe_block.hpp"

#include "models/forest/engine/cpu_features.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HF_PROBE_AVX512 1
// GCC 12 reports the deliberately undefined pass-through operand inside its own AVX-512 headers
// (_mm512_undefined_*) as maybe-uninitialized when they are inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace hf::forest {

void DepthProbeBlock::resize(std::size_t n) {
  crop.resize(n), cx.resize(n), cy.resize(n), width.resize(n), height.resize(n), scale_x.resize(n), scale_y.resize(n);
  depth_mm.resize(n);
}

void DepthProbeBlock::set(std::size_t i, const ProbeImage& image, int x, int y) { set(i, image, x, y, image.at(x, y)); }

void DepthProbeBlock::set(std::size_t i, const ProbeImage& image, int x, int y, std::uint16_t d) {
  background_mm = image.background_mm();
  crop[i] = image.crop_data();
  cx[i] = x - image.crop_x0(), cy[i] = y - image.crop_y0();
  width[i] = image.crop_width(), height[i] = image.crop_height();
  depth_mm[i] = static_cast<float>(d);
  const ProbeScale s = probe_scale(depth_mm[i], image.ratios());  // the expression of depth_difference_mm
  scale_x[i] = s.x, scale_y[i] = s.y;
}

std::size_t DepthProbeBlock::memory_bytes() const {
  return crop.capacity() * sizeof(void*) + (cx.capacity() + cy.capacity() + width.capacity() + height.capacity()) * 4 +
         (scale_x.capacity() + scale_y.capacity() + depth_mm.capacity()) * 4;
}

namespace {
// ProbeImage::at on the block's crop at offset (dx, dy) px·m from pixel i.
inline float probe(const DepthProbeBlock& b, std::size_t i, float dx, float dy) {
  const int px = b.cx[i] + round_offset_px(dx * b.scale_x[i]), py = b.cy[i] + round_offset_px(dy * b.scale_y[i]);
  const bool inside = static_cast<unsigned>(px) < static_cast<unsigned>(b.width[i]) &&
                      static_cast<unsigned>(py) < static_cast<unsigned>(b.height[i]);
  return static_cast<float>(inside ? b.crop[i][static_cast<std::size_t>(py) * b.width[i] + px] : b.background_mm);
}

void portable_range(const DepthDifferenceFeature& f, const DepthProbeBlock& b, std::size_t begin, float* out) {
  const std::size_t n = b.size();
  if (f.v_dx_px_m == 0.0f && f.v_dy_px_m == 0.0f) {  // unary: the second probe is the pixel itself
    for (std::size_t i = begin; i < n; ++i) out[i] = probe(b, i, f.u_dx_px_m, f.u_dy_px_m) - b.depth_mm[i];
    return;
  }
  for (std::size_t i = begin; i < n; ++i)
    out[i] = probe(b, i, f.u_dx_px_m, f.u_dy_px_m) - probe(b, i, f.v_dx_px_m, f.v_dy_px_m);
}

#ifdef HF_PROBE_AVX512
// Sixteen pixels per step. The offset arithmetic is round_offset_px's, lane by lane (multiply, add
// the bias, truncate, remove the bias: this file is compiled without contraction into FMA, so the
// products round as in the scalar code); the crop bounds become a mask; the two depth reads are
// masked gathers of 32 bits at crop + 2 (py width + px), of which the low 16 bits are the depth
// (ProbeImage keeps one element past its crop, so the upper half is always readable).
struct Lanes16 {
  __m512 scale_x, scale_y;
  __m512i cx, cy, w, h, crop_lo, crop_hi;
};

__attribute__((target("avx512f"), always_inline)) inline __m512 probe16(const Lanes16& l, float dx, float dy,
                                                                        __m256i background) {
  const __m512 bias = _mm512_set1_ps(65536.5f);
  const __m512i unbias = _mm512_set1_epi32(65536);
  const __m512i ox = _mm512_sub_epi32(_mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(dx), l.scale_x), bias)), unbias);
  const __m512i oy = _mm512_sub_epi32(_mm512_cvttps_epi32(_mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(dy), l.scale_y), bias)), unbias);
  const __m512i px = _mm512_add_epi32(l.cx, ox), py = _mm512_add_epi32(l.cy, oy);
  const __mmask16 inside = _mm512_cmplt_epu32_mask(px, l.w) & _mm512_cmplt_epu32_mask(py, l.h);
  const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(py, l.w), px);
  const __m512i addr_lo =
      _mm512_add_epi64(l.crop_lo, _mm512_slli_epi64(_mm512_cvtepi32_epi64(_mm512_castsi512_si256(index)), 1));
  const __m512i addr_hi =
      _mm512_add_epi64(l.crop_hi, _mm512_slli_epi64(_mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64(index, 1)), 1));
  const __m256i lo = _mm512_mask_i64gather_epi32(background, static_cast<__mmask8>(inside), addr_lo, nullptr, 1);
  const __m256i hi = _mm512_mask_i64gather_epi32(background, static_cast<__mmask8>(inside >> 8), addr_hi, nullptr, 1);
  const __m512i depth = _mm512_and_si512(_mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1), _mm512_set1_epi32(0xffff));
  return _mm512_cvtepi32_ps(depth);
}

__attribute__((target("avx512f"))) void avx512_range(const DepthDifferenceFeature& f, const DepthProbeBlock& b,
                                                     float* out, std::size_t* done) {
  const std::size_t n = b.size() & ~std::size_t{15};
  const __m256i background = _mm256_set1_epi32(b.background_mm);
  const bool unary = f.v_dx_px_m == 0.0f && f.v_dy_px_m == 0.0f;
  for (std::size_t i = 0; i < n; i += 16) {
    Lanes16 l;
    l.scale_x = _mm512_loadu_ps(b.scale_x.data() + i), l.scale_y = _mm512_loadu_ps(b.scale_y.data() + i);
    l.cx = _mm512_loadu_si512(b.cx.data() + i), l.cy = _mm512_loadu_si512(b.cy.data() + i);
    l.w = _mm512_loadu_si512(b.width.data() + i), l.h = _mm512_loadu_si512(b.height.data() + i);
    l.crop_lo = _mm512_loadu_si512(b.crop.data() + i), l.crop_hi = _mm512_loadu_si512(b.crop.data() + i + 8);
    const __m512 a = probe16(l, f.u_dx_px_m, f.u_dy_px_m, background);
    const __m512 c = unary ? _mm512_loadu_ps(b.depth_mm.data() + i) : probe16(l, f.v_dx_px_m, f.v_dy_px_m, background);
    _mm512_storeu_ps(out + i, _mm512_sub_ps(a, c));
  }
  *done = n;
}

#endif
}  // namespace

void depth_differences_portable(const DepthDifferenceFeature& f, const DepthProbeBlock& block, float* out) {
  portable_range(f, block, 0, out);
}

void depth_differences(const DepthDifferenceFeature& f, const DepthProbeBlock& block, float* out) {
  std::size_t done = 0;
#ifdef HF_PROBE_AVX512
  if (cpu_has_avx512f()) avx512_range(f, block, out, &done);
#endif
  portable_range(f, block, done, out);
}

}  // namespace hf::forest
