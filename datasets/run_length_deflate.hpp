#pragma once
// A zlib stream (RFC 1950 around one RFC 1951 dynamic-Huffman block) made for images that are mostly
// runs: every run of a repeated byte becomes one literal and matches at distance 1 (RFC 1951 §3.2.5,
// lengths 3..258), every other byte a literal, and one Huffman code per stream is built from the
// symbols' counts (§3.2.7, code lengths limited to 15 bits, the code-length code to 7). No window
// search: the cost is one pass over the runs and one over the symbols, so a 320x240 depth frame whose
// hand covers a tenth of the pixels codes several times faster than a general deflate, into a stream
// every inflater (zlib, libdeflate, HDF5's deflate filter, h5py) reads. Used for the dataset pack's
// image chunks (datasets/dataset_pack.hpp, labeling/README.md for the measured speed and size).
#include <cstdint>
#include <span>
#include <vector>

namespace hf::datasets {

// Replaces `out` with the zlib stream of `in` (out's capacity is reused from call to call).
void run_length_zlib(std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out);

}  // namespace hf::datasets
