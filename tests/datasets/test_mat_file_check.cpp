// The MAT structure check: the fuzzer's timeout and out-of-memory inputs, hand-built Level-5 files
// (stored and big-endian variables, impossible sizes, deep nesting) and corrupt zlib streams, each
// through the public readers.
#include "datasets/core/error.hpp"

#include "datasets/mat_file.hpp"
#include "datasets/mat_file_check.hpp"
#include "datasets/nyu_labels.hpp"
#include "tests/datasets/error_of.hpp"
#include "tests/datasets/loader_fixtures.hpp"

#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hf::datasets {

namespace {
using test::error_of;

// The regression inputs live beside the fuzz target so that every fuzz run replays them.
std::filesystem::path fuzz_corpus() {
  return std::filesystem::path(__FILE__).parent_path().parent_path() / "fuzz" / "corpus" / "mat_file";
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Builds Level-5 MAT files byte by byte, in either byte order.
struct Mat5Writer {
  bool little_endian = true;

  std::string u32(std::uint32_t v) const {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[little_endian ? i : 3 - i] = static_cast<char>((v >> (8 * i)) & 0xff);
    return s;
  }
  std::string f64(double v) const {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    std::string s(8, '\0');
    for (int i = 0; i < 8; ++i) s[little_endian ? i : 7 - i] = static_cast<char>((bits >> (8 * i)) & 0xff);
    return s;
  }
  // A data element: tag (type, byte count), the data, padding to 8 bytes.
  std::string element(std::uint32_t type, const std::string& data, std::uint32_t declared_bytes) const {
    std::string s = u32(type) + u32(declared_bytes) + data;
    return s + std::string((8 - data.size() % 8) % 8, '\0');
  }
  std::string element(std::uint32_t type, const std::string& data) const {
    return element(type, data, static_cast<std::uint32_t>(data.size()));
  }
  // A miMATRIX: array flags (class), dimensions, name, then `body`.
  std::string matrix(std::uint32_t cls, const std::vector<std::uint32_t>& dims, const std::string& name,
                     const std::string& body) const {
    std::string d;
    for (std::uint32_t x : dims) d += u32(x);
    return element(14, element(6, u32(cls) + u32(0)) + element(5, d) + element(1, name) + body);
  }
  std::string doubles(const std::vector<double>& values) const {
    std::string s;
    for (double v : values) s += f64(v);
    return element(9, s);
  }
  // A miCOMPRESSED element holding `inner` as one stored deflate block (RFC 1950/1951), with
  // its Adler-32, big-endian as zlib writes it.
  std::string compressed(const std::string& inner) const {
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : inner) {
      a = (a + c) % 65521;
      b = (b + a) % 65521;
    }
    const std::uint32_t adler = b << 16 | a;
    const auto n = static_cast<std::uint16_t>(inner.size());
    std::string z = {'\x78', '\x01', '\x01', static_cast<char>(n & 0xff), static_cast<char>(n >> 8),
                     static_cast<char>(~n & 0xff), static_cast<char>((~n >> 8) & 0xff)};
    z += inner;
    for (int i = 3; i >= 0; --i) z += static_cast<char>((adler >> (8 * i)) & 0xff);
    return u32(15) + u32(static_cast<std::uint32_t>(z.size())) + z;
  }
  std::string file(const std::string& elements) const {
    std::string header = "MATLAB 5.0 MAT-file, written by the handforge tests";
    header.resize(124, ' ');
    header += little_endian ? std::string("\x00\x01IM", 4) : std::string("\x01\x00MI", 4);
    return header + elements;
  }
};

constexpr std::uint32_t kCell = 1, kDouble = 6;
}  // namespace

// The fuzzer's artifacts: each took 35-94 s and 250 MB under ASan (matio allocated 1.6 GB per
// cell from a corrupt character tag) or asked for gigabytes (Level 4 headers). Each is now an
// error naming the file and, where the header is read, the variable and the cell at fault.
TEST(MatFileCheck, FuzzerArtifactsAreOneLineErrorsNamingTheFile) {
  const std::filesystem::path dir = fuzz_corpus();
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"oom-2da0d0bc11df74fed62551386151b7f921cce60b", "not a MAT file of Level 5 (no 128-byte Level-5 header)"},
      {"oom-c289ce262886b21d763786c2467870b49d821343", "not a MAT file of Level 5 (no 128-byte Level-5 header)"},
      // Level-5 version bytes with a broken 'MI' marker: matio read it as Level 4 and allocated 745 MB.
      {"oom-3e4b90f6c78a1b137ae32688a0258a1ba01dde3e", "not a MAT file of Level 5 (no 128-byte Level-5 header)"},
      {"timeout-23a267967e77d3b9e68e8f9718ce21438368c8c1",
       "variable 'joint_names' (element 0), cell 2: the character data element declares 6488068 bytes, 8 are left in "
       "the array"},
      {"timeout-5f2b8476701d4b784b8156b4e3356d4ab0452253",
       "variable 'joint_names' (element 0), cell 11: the character data element declares 7077892 bytes, 8 are left in "
       "the array"},
      {"timeout-ca021d387ed90335750d4bffdd087988bfb2f63f",
       "variable 'joint_names' (element 0), cell 11: the character data element declares 7077892 bytes, 8 are left in "
       "the array"},
  };
  for (const auto& [name, message] : expected) {
    const std::filesystem::path path = dir / name;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(error_of([&] { NyuLabels labels(path); }), path.string() + ": " + message);
    EXPECT_EQ(error_of([&] { MatFile mat(path); }), path.string() + ": " + message);
  }
  // The seed the fuzzer mutated them from still loads.
  const NyuLabels seed(dir / "nyu_shaped.mat");
  EXPECT_EQ(seed.frame_count(), 2u);
  EXPECT_EQ(seed.joint_names().size(), 36u);
}

TEST(MatFileCheck, StoredVariablesInEitherByteOrderAreRead) {
  test::TempDir dir("mat_check_stored");
  for (const bool little : {true, false}) {
    Mat5Writer w{little};
    const auto path = dir / (little ? "le.mat" : "be.mat");
    const std::string cells = w.element(14, "") + w.matrix(kDouble, {1, 1}, "", w.doubles({7.5}));
    test::write_text(path, w.file(w.matrix(kDouble, {2, 3}, "a", w.doubles({1, 2, 3, 4, 5, 6})) +
                                  w.matrix(kCell, {1, 2}, "c", cells)));
    EXPECT_NO_THROW(check_mat_file_structure(path));
    const MatFile mat(path);
    EXPECT_EQ(mat.variable_names(), (std::vector<std::string>{"a", "c"}));
    const MatArray a = mat.read_array("a");
    EXPECT_EQ(a.dims, (std::vector<std::size_t>{2, 3}));
    EXPECT_EQ(a.data[a.offset({1, 2})], 6.0);
  }
}

TEST(MatFileCheck, ImpossibleSizesAreRefusedBeforeMatioReads) {
  test::TempDir dir("mat_check_sizes");
  const Mat5Writer w;
  auto error_for = [&](const std::string& name, const std::string& elements) {
    const auto path = dir / name;
    test::write_text(path, w.file(elements));
    return error_of([&] { MatFile m(path); }).substr(path.string().size());
  };
  // A 10^12-element array with one value.
  EXPECT_EQ(error_for("huge.mat", w.matrix(kDouble, {1000000, 1000000}, "x", w.doubles({1}))),
            ": variable 'x' (element 0): real part of shape 1000000x1000000 holds 8 bytes of 8-byte values, expected "
            "1000000000000 values");
  // A data tag that claims more than its array holds.
  EXPECT_EQ(error_for("tag.mat", w.matrix(kDouble, {1, 1}, "x", w.element(9, w.f64(1), 4000000000u))),
            ": variable 'x' (element 0): the real part element declares 4000000000 bytes, 8 are left in the array");
  // A cell array claiming 10^6 cells in a few bytes.
  EXPECT_EQ(error_for("cells.mat", w.matrix(kCell, {1000, 1000}, "c", w.element(14, ""))),
            ": variable 'c' (element 0): cell array of shape 1000x1000 has 1000000 cells but only 8 bytes");
  // Cells nested 20 deep.
  std::string nested = w.matrix(kDouble, {1, 1}, "", w.doubles({1}));
  for (int i = 0; i < 20; ++i) nested = w.matrix(kCell, {1, 1}, i == 19 ? "n" : "", nested);
  EXPECT_EQ(error_for("nested.mat", nested).find(": variable 'n' (element 0), cell 0, cell 0"), 0u);
  EXPECT_NE(error_for("nested.mat", nested).find("cells or structs nest deeper than 16 levels"), std::string::npos);
  // A top-level element that is neither an array nor compressed.
  EXPECT_EQ(error_for("type.mat", w.element(9, w.f64(1))),
            ": element 0 at offset 128 has data type 9 (expected miMATRIX or miCOMPRESSED)");
}

TEST(MatFileCheck, CorruptCompressedVariablesAreRefused) {
  test::TempDir dir("mat_check_zlib");
  MatVariable v{"joint_uvd", {1, 2, 36, 3}, std::vector<double>(216, 0.0), {}};
  for (std::size_t i = 0; i < v.data.size(); ++i) v.data[i] = 100.0 + static_cast<double>(i % 17);
  write_mat_file(dir / "good.mat", {v});
  const std::string good = read_bytes(dir / "good.mat");
  ASSERT_NO_THROW(check_mat_file_structure(dir / "good.mat"));
  EXPECT_EQ(MatFile(dir / "good.mat").read_array("joint_uvd").data, v.data);
  // The zlib stream of element 0 ends with its Adler-32: a wrong check value means corrupt values,
  // which matio would return without complaint.
  const std::uint32_t compressed = static_cast<unsigned char>(good[132]) | static_cast<unsigned char>(good[133]) << 8 |
                                   static_cast<unsigned char>(good[134]) << 16 |
                                   static_cast<std::uint32_t>(static_cast<unsigned char>(good[135])) << 24;
  ASSERT_EQ(good.size(), 136 + compressed);
  std::string bad = good;
  bad[135 + compressed] = static_cast<char>(bad[135 + compressed] ^ 0x01);
  test::write_text(dir / "adler.mat", bad);
  EXPECT_EQ(error_of([&] { MatFile m(dir / "adler.mat"); }),
            (dir / "adler.mat").string() +
                ": variable 'joint_uvd' (element 0): the compressed data is corrupt after 1808 inflated bytes (zlib: "
                "incorrect data check)");
  // The stream cut short inside the file (its last 6 bytes lost), the element's byte count shrunk
  // to match: the file is consistent, the variable is not.
  const std::uint32_t shorter = compressed - 6;
  bad = good.substr(0, 136 + shorter);
  for (int i = 0; i < 4; ++i) bad[132 + i] = static_cast<char>((shorter >> (8 * i)) & 0xff);
  test::write_text(dir / "short.mat", bad);
  const std::string cut = error_of([&] { NyuLabels l(dir / "short.mat"); });
  EXPECT_EQ(cut.rfind((dir / "short.mat").string() + ": variable 'joint_uvd' (element 0): ", 0), 0u) << cut;
  EXPECT_NE(cut.find("cut short"), std::string::npos) << cut;
}

TEST(MatFileCheck, HandBuiltCompressedVariables) {
  test::TempDir dir("mat_check_stored_block");
  const Mat5Writer w;
  const std::string array = w.matrix(kDouble, {1, 3}, "v", w.doubles({1.5, 2.5, 3.5}));
  test::write_text(dir / "ok.mat", w.file(w.compressed(array)));
  EXPECT_EQ(MatFile(dir / "ok.mat").read_array("v").data, (std::vector<double>{1.5, 2.5, 3.5}));
  // An array tag inside the stream that claims a gigabyte.
  std::string huge = array;
  huge.replace(4, 4, w.u32(1000000000u));
  test::write_text(dir / "huge.mat", w.file(w.compressed(huge)));
  const std::size_t stream_bytes = 2 + 5 + array.size() + 4;
  EXPECT_EQ(error_of([&] { MatFile m(dir / "huge.mat"); }),
            fmt::format("{}: element 0: compressed data of {} bytes declare an array of 1000000000 bytes (deflate "
                        "expands at most 1032:1)",
                        (dir / "huge.mat").string(), stream_bytes));
  // Bytes after the array inside the stream.
  test::write_text(dir / "extra.mat", w.file(w.compressed(array + std::string(16, '\0'))));
  EXPECT_EQ(error_of([&] { MatFile m(dir / "extra.mat"); }),
            (dir / "extra.mat").string() + ": variable 'v' (element 0): compressed data hold 16 bytes after the array");
}

TEST(MatFileCheck, RealNyuPredictionsPass) {
  const auto path = test::shared_data() / "nyu/test_predictions.mat";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no ../shared/data/nyu";
  EXPECT_NO_THROW(check_mat_file_structure(path));
}

}  // namespace hf::datasets
