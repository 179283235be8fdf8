#include "datasets/run_length_deflate.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <libdeflate.h>
#include <utility>

namespace hf::datasets {

namespace {
constexpr int kLitLenSymbols = 286;  // RFC 1951 §3.2.5: literals 0..255, end of block 256, lengths 257..285
constexpr int kEndOfBlock = 256;
constexpr int kMaxCodeBits = 15;     // §3.2.7
constexpr int kMaxCodeLengthBits = 7;
constexpr std::uint32_t kMatchFlag = 1u << 16;  // a token: a literal byte, or kMatchFlag | length

// §3.2.5: the length symbol of each match length 3..258, its extra bits and their value.
struct LengthCode {
  std::uint16_t symbol = 0;
  std::uint8_t extra_bits = 0;
  std::uint8_t extra_value = 0;
};
constexpr std::array<LengthCode, 259> make_length_codes() {
  constexpr std::array<int, 28> base = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23,
                                        27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227};
  constexpr std::array<int, 28> extra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5};
  std::array<LengthCode, 259> t{};
  for (int c = 0; c < 28; ++c)
    for (int len = base[c]; len < base[c] + (1 << extra[c]) && len < 258; ++len)
      t[len] = {static_cast<std::uint16_t>(257 + c), static_cast<std::uint8_t>(extra[c]), static_cast<std::uint8_t>(len - base[c])};
  t[258] = {285, 0, 0};  // 258 has its own symbol (284 with all extra bits set is not used)
  return t;
}
constexpr std::array<LengthCode, 259> kLengthCodes = make_length_codes();

// §3.2.7: the order in which the code-length code's lengths are stored.
constexpr std::array<int, 19> kCodeLengthOrder = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// Huffman code lengths for `freq` of at most `limit` bits: the two-queue Huffman construction; when
// it is too deep, the counts are halved (kept non-zero) and the code rebuilt, which flattens it. A
// lone symbol gets a partner of length 1 so that the code is complete (every inflater accepts it).
void huffman_lengths(std::span<const std::uint32_t> freq, int limit, std::span<std::uint8_t> lens) {
  std::fill(lens.begin(), lens.end(), std::uint8_t{0});
  std::vector<std::uint32_t> f(freq.begin(), freq.end());
  std::vector<std::pair<std::uint64_t, int>> leaves;
  std::vector<std::uint64_t> weight;
  std::vector<int> parent, depth;
  for (;;) {
    leaves.clear();
    for (int s = 0; s < static_cast<int>(f.size()); ++s)
      if (f[s] > 0) leaves.emplace_back(f[s], s);
    if (leaves.empty()) return;
    if (leaves.size() == 1) {
      lens[leaves[0].second] = 1;
      lens[leaves[0].second == 0 ? 1 : 0] = 1;
      return;
    }
    std::sort(leaves.begin(), leaves.end());
    const int m = static_cast<int>(leaves.size());
    weight.assign(2 * m - 1, 0);
    parent.assign(2 * m - 1, 0);
    depth.assign(2 * m - 1, 0);
    for (int k = 0; k < m; ++k) weight[k] = leaves[k].first;
    int next_leaf = 0, next_inner = m;
    for (int node = m; node < 2 * m - 1; ++node) {
      const auto pick = [&] {
        if (next_leaf < m && (next_inner >= node || weight[next_leaf] <= weight[next_inner])) return next_leaf++;
        return next_inner++;
      };
      const int a = pick(), b = pick();
      weight[node] = weight[a] + weight[b];
      parent[a] = parent[b] = node;
    }
    int deepest = 0;
    for (int k = 2 * m - 3; k >= 0; --k) {
      depth[k] = depth[parent[k]] + 1;
      if (k < m) deepest = std::max(deepest, depth[k]);
    }
    if (deepest <= limit) {
      for (int k = 0; k < m; ++k) lens[leaves[k].second] = static_cast<std::uint8_t>(depth[k]);
      return;
    }
    for (std::uint32_t& x : f)
      if (x > 0) x = (x >> 1) | 1u;
  }
}

// §3.2.2: canonical codes from the lengths, bit-reversed because the stream is written LSB first.
void canonical_codes(std::span<const std::uint8_t> lens, std::span<std::uint16_t> codes) {
  std::array<int, kMaxCodeBits + 1> count{};
  for (std::uint8_t l : lens)
    if (l) ++count[l];
  std::array<int, kMaxCodeBits + 2> next{};
  int code = 0;
  for (int bits = 1; bits <= kMaxCodeBits; ++bits) {
    code = (code + count[bits - 1]) << 1;
    next[bits] = code;
  }
  next[1] = 0;
  for (std::size_t s = 0; s < lens.size(); ++s) {
    const int l = lens[s];
    if (!l) continue;
    int c = next[l]++, reversed = 0;
    for (int b = 0; b < l; ++b, c >>= 1) reversed = (reversed << 1) | (c & 1);
    codes[s] = static_cast<std::uint16_t>(reversed);
  }
}

class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : p_(out) {}
  void put(std::uint32_t value, int bits) {
    acc_ |= static_cast<std::uint64_t>(value) << n_;
    n_ += bits;
    if (n_ >= 32) {
      for (int k = 0; k < 4; ++k) *p_++ = static_cast<std::uint8_t>(acc_ >> (8 * k));
      acc_ >>= 32;
      n_ -= 32;
    }
  }
  std::uint8_t* finish() {  // pads the last byte with zero bits
    for (; n_ > 0; n_ -= 8, acc_ >>= 8) *p_++ = static_cast<std::uint8_t>(acc_);
    n_ = 0;
    return p_;
  }

 private:
  std::uint8_t* p_;
  std::uint64_t acc_ = 0;
  int n_ = 0;
};

// How many bytes from `from` equal `b` (a word at a time).
std::size_t run_length(const std::uint8_t* d, std::size_t from, std::size_t n, std::uint8_t b) {
  std::size_t j = from;
  if constexpr (std::endian::native == std::endian::little) {
    const std::uint64_t pattern = 0x0101010101010101ull * b;
    for (; j + 8 <= n; j += 8) {
      std::uint64_t w;
      std::memcpy(&w, d + j, 8);
      if (const std::uint64_t x = w ^ pattern) return j + static_cast<std::size_t>(std::countr_zero(x) / 8) - from;
    }
  }
  while (j < n && d[j] == b) ++j;
  return j - from;
}
}  // namespace

void run_length_zlib(std::span<const std::uint8_t> in, std::vector<std::uint8_t>& out) {
  const std::uint8_t* d = in.data();
  const std::size_t n = in.size();
  // 1. Tokens and their counts: each byte, then the run of it that follows as matches at distance 1.
  thread_local std::vector<std::uint32_t> tokens;
  tokens.clear();
  tokens.reserve(n);
  std::array<std::uint32_t, kLitLenSymbols> freq{};
  freq[kEndOfBlock] = 1;
  for (std::size_t i = 0; i < n;) {
    const std::uint8_t b = d[i++];
    tokens.push_back(b);
    ++freq[b];
    const std::size_t run = run_length(d, i, n, b);
    std::size_t r = run;
    for (; r >= 3; r -= std::min<std::size_t>(r, 258)) {
      const std::size_t len = std::min<std::size_t>(r, 258);
      tokens.push_back(kMatchFlag | static_cast<std::uint32_t>(len));
      ++freq[kLengthCodes[len].symbol];
    }
    for (; r > 0; --r) {
      tokens.push_back(b);
      ++freq[b];
    }
    i += run;
  }
  // 2. The literal/length code; every match has distance 1, distance symbol 0 (a two-symbol code
  // of one bit each, so that it is complete).
  std::array<std::uint8_t, kLitLenSymbols> lens{};
  std::array<std::uint16_t, kLitLenSymbols> codes{};
  huffman_lengths(freq, kMaxCodeBits, lens);
  canonical_codes(lens, codes);
  int nlit = kLitLenSymbols;
  while (nlit > 257 && lens[nlit - 1] == 0) --nlit;
  constexpr int kDistSymbols = 2;
  // 3. §3.2.7: the code lengths, run-length coded with symbols 16 (repeat the previous 3-6 times),
  // 17 (3-10 zeros) and 18 (11-138 zeros), and the code-length code of them.
  std::array<std::uint8_t, kLitLenSymbols + kDistSymbols> all{};
  std::copy(lens.begin(), lens.begin() + nlit, all.begin());
  all[nlit] = all[nlit + 1] = 1;
  const int total = nlit + kDistSymbols;
  std::vector<std::pair<std::uint8_t, std::uint8_t>> cl;  // symbol, extra value
  cl.reserve(total);
  for (int i = 0; i < total;) {
    const std::uint8_t l = all[i];
    int run = 1;
    while (i + run < total && all[i + run] == l) ++run;
    int r = run;
    if (l == 0) {
      for (; r >= 11; r -= std::min(r, 138)) cl.emplace_back(18, static_cast<std::uint8_t>(std::min(r, 138) - 11));
      if (r >= 3) {
        cl.emplace_back(17, static_cast<std::uint8_t>(r - 3));
        r = 0;
      }
    } else {
      cl.emplace_back(l, 0);
      --r;
      for (; r >= 3; r -= std::min(r, 6)) cl.emplace_back(16, static_cast<std::uint8_t>(std::min(r, 6) - 3));
    }
    for (; r > 0; --r) cl.emplace_back(l, 0);
    i += run;
  }
  std::array<std::uint32_t, 19> cl_freq{};
  for (const auto& [sym, extra] : cl) ++cl_freq[sym];
  std::array<std::uint8_t, 19> cl_lens{};
  std::array<std::uint16_t, 19> cl_codes{};
  huffman_lengths(cl_freq, kMaxCodeLengthBits, cl_lens);
  canonical_codes(cl_lens, cl_codes);
  int nclen = 19;
  while (nclen > 4 && cl_lens[kCodeLengthOrder[nclen - 1]] == 0) --nclen;
  // 4. The stream: zlib header (RFC 1950: deflate, 32 kB window, check bits), one final dynamic
  // block, its end, the Adler-32 of the input big-endian. At most 15 bits per input byte.
  thread_local std::vector<std::uint8_t> scratch;  // grown, never shrunk: no zeroing per call
  if (scratch.size() < 2 * n + 1024) scratch.resize(2 * n + 1024);
  scratch[0] = 0x78;
  scratch[1] = 0x01;
  BitWriter bits(scratch.data() + 2);
  bits.put(1, 1);  // BFINAL
  bits.put(2, 2);  // BTYPE 10: dynamic Huffman codes
  bits.put(static_cast<std::uint32_t>(nlit - 257), 5);
  bits.put(kDistSymbols - 1, 5);
  bits.put(static_cast<std::uint32_t>(nclen - 4), 4);
  for (int k = 0; k < nclen; ++k) bits.put(cl_lens[kCodeLengthOrder[k]], 3);
  constexpr std::array<int, 19> kClExtraBits = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 7};
  for (const auto& [sym, extra] : cl) {
    bits.put(cl_codes[sym], cl_lens[sym]);
    if (kClExtraBits[sym]) bits.put(extra, kClExtraBits[sym]);
  }
  for (const std::uint32_t t : tokens) {
    if (t & kMatchFlag) {
      const LengthCode& lc = kLengthCodes[t & 0xffffu];
      bits.put(codes[lc.symbol], lens[lc.symbol]);
      if (lc.extra_bits) bits.put(lc.extra_value, lc.extra_bits);
      bits.put(0, 1);  // distance symbol 0: distance 1
    } else {
      bits.put(codes[t], lens[t]);
    }
  }
  bits.put(codes[kEndOfBlock], lens[kEndOfBlock]);
  std::uint8_t* end = bits.finish();
  const std::uint32_t adler = libdeflate_adler32(1, d, n);
  for (int k = 3; k >= 0; --k) *end++ = static_cast<std::uint8_t>(adler >> (8 * k));
  out.assign(scratch.data(), end);
}

}  // namespace hf::datasets
