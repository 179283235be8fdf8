#pragma once
// The one percentile of the evaluator (error statistics, fingertip distributions): linear
// interpolation between the closest ranks (Hyndman & Fan 1996, definition 7; numpy's default).
// For n sorted values v and 0 <= q <= 1, with h = q (n - 1):
//   P(q) = (1 - t) v[floor h] + t v[floor h + 1],  t = h - floor h,
// so the median of an even count is exactly the mean of the middle pair (each half is scaled by
// 1/2 without rounding) and P(0), P(1) are the smallest and largest value.
#include <span>

namespace hf::eval {

// `sorted` ascending and not empty; throws hf::core::Error for an empty span or q outside [0, 1].
double percentile_of_sorted(std::span<const double> sorted, double q);

}  // namespace hf::eval
