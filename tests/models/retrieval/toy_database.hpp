#pragma once
// A retrieval database of drawn tiny images (ellipses of assorted size, place and depth slope), with
// made-up poses and joints, for the search and file tests: no rendering needed.
#include "models/retrieval/retrieval_database.hpp"

namespace hf::retrieval::testing {

// A tiny image: an ellipse of semi-axes (a, b) px centred at (cx, cy), its depth a slope.
TinyImage ellipse_image(double cx, double cy, double a, double b, double slope);

// `entries` large entries (every one small when `small` = entries), deterministic in `seed`.
RetrievalDatabase toy_database(std::size_t entries, std::size_t small, std::uint64_t seed);

}  // namespace hf::retrieval::testing
