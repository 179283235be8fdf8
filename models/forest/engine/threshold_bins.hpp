#pragma once
// The trainer's binning step: for each response, the number of candidate thresholds (ascending)
// it reaches, bin = #{q : threshold[q] <= r}; threshold q then sends bins 0..q to the left. Counted
// without branches (a binary search over a dozen thresholds mispredicts on almost every sample):
// sixteen responses against one threshold per AVX-512 compare when the CPU has it (checked at run
// time), else one response at a time. Both give the same bins.
#include <cstddef>
#include <cstdint>

namespace hf::forest {

void threshold_bins(const float* responses, std::size_t count, const float* thresholds, std::size_t threshold_count,
                    std::uint32_t* bins);
void threshold_bins_portable(const float* responses, std::size_t count, const float* thresholds,
                             std::size_t threshold_count, std::uint32_t* bins);

}  // namespace hf::forest
