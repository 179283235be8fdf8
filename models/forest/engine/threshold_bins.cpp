#include "models/forest/engine/threshold_bins.hpp"

#include "models/forest/engine/cpu_features.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define HF_BINS_AVX512 1
#endif

namespace hf::forest {

namespace {
void portable_range(const float* r, std::size_t begin, std::size_t count, const float* t, std::size_t nt,
                    std::uint32_t* bins) {
  for (std::size_t i = begin; i < count; ++i) {
    std::uint32_t bin = 0;
    for (std::size_t q = 0; q < nt; ++q) bin += t[q] <= r[i];
    bins[i] = bin;
  }
}

#ifdef HF_BINS_AVX512
__attribute__((target("avx512f"))) std::size_t avx512_range(const float* r, std::size_t count, const float* t,
                                                            std::size_t nt, std::uint32_t* bins) {
  const std::size_t n = count & ~std::size_t{15};
  const __m512i one = _mm512_set1_epi32(1);
  for (std::size_t i = 0; i < n; i += 16) {
    const __m512 v = _mm512_loadu_ps(r + i);
    __m512i b = _mm512_setzero_si512();
    for (std::size_t q = 0; q < nt; ++q) b = _mm512_mask_add_epi32(b, _mm512_cmp_ps_mask(_mm512_set1_ps(t[q]), v, _CMP_LE_OQ), b, one);
    _mm512_storeu_si512(bins + i, b);
  }
  return n;
}

#endif
}  // namespace

void threshold_bins_portable(const float* responses, std::size_t count, const float* thresholds,
                             std::size_t threshold_count, std::uint32_t* bins) {
  portable_range(responses, 0, count, thresholds, threshold_count, bins);
}

void threshold_bins(const float* responses, std::size_t count, const float* thresholds, std::size_t threshold_count,
                    std::uint32_t* bins) {
  std::size_t done = 0;
#ifdef HF_BINS_AVX512
  if (cpu_has_avx512f()) done = avx512_range(responses, count, thresholds, threshold_count, bins);
#endif
  portable_range(responses, done, count, thresholds, threshold_count, bins);
}

}  // namespace hf::forest
