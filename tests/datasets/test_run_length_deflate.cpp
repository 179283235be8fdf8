#include "datasets/run_length_deflate.hpp"

#include <cstdint>
#include <gtest/gtest.h>
#include <libdeflate.h>
#include <random>
#include <vector>
#include <zlib.h>

namespace hf::datasets {

namespace {
// Inflated by zlib (the library HDF5's deflate filter and h5py use) and by libdeflate (the pack
// reader's): both must give the input back, and zlib must find the Adler-32 right.
void expect_round_trip(const std::vector<std::uint8_t>& in, const char* what) {
  std::vector<std::uint8_t> z;
  run_length_zlib(in, z);
  ASSERT_GE(z.size(), 6u) << what;
  std::vector<std::uint8_t> back(in.size() + 1);
  uLongf len = static_cast<uLongf>(back.size());
  ASSERT_EQ(uncompress(back.data(), &len, z.data(), static_cast<uLong>(z.size())), Z_OK) << what;
  back.resize(len);
  EXPECT_EQ(back, in) << what;
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  std::vector<std::uint8_t> back2(in.size());
  std::size_t len2 = 0;
  EXPECT_EQ(libdeflate_zlib_decompress(d, z.data(), z.size(), back2.data(), back2.size(), &len2), LIBDEFLATE_SUCCESS) << what;
  libdeflate_free_decompressor(d);
  EXPECT_EQ(len2, in.size()) << what;
  EXPECT_EQ(back2, in) << what;
}
}  // namespace

TEST(RunLengthDeflate, EdgeCasesRoundTrip) {
  expect_round_trip({}, "empty");
  expect_round_trip({7}, "one byte");
  expect_round_trip({0, 0}, "two zeros");
  expect_round_trip({0, 0, 0, 0}, "one literal and a match of 3");
  expect_round_trip({1, 2, 3, 4, 5, 6, 7, 8}, "no runs");
  // Runs around the longest match (258) and its remainders of 1 and 2 (literals, not matches).
  for (const std::size_t run : {3u, 257u, 258u, 259u, 260u, 261u, 262u, 517u, 518u, 519u, 100000u}) {
    std::vector<std::uint8_t> v(run, 200);
    v.push_back(3);
    v.insert(v.end(), run, 0);
    expect_round_trip(v, "runs");
  }
}

TEST(RunLengthDeflate, AnyBytesRoundTrip) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> v(200000);
  for (auto& b : v) b = static_cast<std::uint8_t>(rng());
  expect_round_trip(v, "uniform bytes (every literal)");
  // Runs of random lengths of a few values: the shape of a depth frame's planes.
  std::vector<std::uint8_t> w;
  while (w.size() < 300000) w.insert(w.end(), 1 + rng() % 700, static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : 0));
  expect_round_trip(w, "runs of random lengths");
}

// Fibonacci counts make a Huffman code as deep as there are symbols (here 30 > 15 bits): the
// encoder must flatten it to 15 bits and still give a valid stream.
TEST(RunLengthDeflate, DeepCodesAreLimited) {
  std::vector<std::uint8_t> v;
  std::uint64_t a = 1, b = 1;
  for (int s = 0; s < 30; ++s) {
    for (std::uint64_t k = 0; k < a; ++k) v.push_back(static_cast<std::uint8_t>(s % 2 ? s : 255 - s));
    const std::uint64_t c = a + b;
    a = b;
    b = c;
    if (v.size() > 3000000) break;
  }
  // Alternate the values so that they are literals, not runs.
  std::vector<std::uint8_t> mixed;
  std::size_t lo = 0, hi = v.size();
  while (lo < hi) {
    mixed.push_back(v[lo++]);
    if (lo < hi) mixed.push_back(v[--hi]);
  }
  expect_round_trip(mixed, "Fibonacci counts");
}

// Known size: a mostly-empty 320x240 plane codes to a few hundred bytes, far below its 76,800.
TEST(RunLengthDeflate, EmptyPlanesCodeSmall) {
  std::vector<std::uint8_t> plane(320 * 240, 0);
  std::vector<std::uint8_t> z;
  run_length_zlib(plane, z);
  EXPECT_LT(z.size(), 400u);  // 297 matches of 258 at ~2 bits each, the code tables, the trailer
  for (int v = 100; v < 140; ++v)
    for (int u = 150; u < 180; ++u) plane[v * 320 + u] = static_cast<std::uint8_t>(u * 7 + v);
  run_length_zlib(plane, z);
  EXPECT_LT(z.size(), 1600u);  // 1,200 near-uniform literals of about 8 bits, the runs, the code tables
  expect_round_trip(plane, "hand patch");
}

}  // namespace hf::datasets
