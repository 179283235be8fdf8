// The loader on hostile files: every corruption is an hfrt::Error with a status and a message
// (through the C API an error code and the message), never a crash or an out-of-bounds read
// (the sanitized test and the fuzz target run the same loader under ASan + UBSan).
#include "hand_built_forest.hpp"
#include "models/runtime/export/hand_part_forest_export.hpp"
#include "models/runtime/handforge_runtime.h"
#include "models/runtime/handforge_runtime.hpp"

#include <cstring>
#include <gtest/gtest.h>

namespace hf::runtime {

namespace {
void put_u32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>(v >> (8 * i));
}
void put_u64(std::string& b, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<char>(v >> (8 * i));
}
std::uint64_t get_u64(const std::string& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}
// Byte offset of the body of section `index` (the table entry's offset field).
std::size_t section_offset(const std::string& b, int index) { return get_u64(b, hfrt::kHeaderBytes + 24 * index + 8); }

// The status and message of loading `bytes`; kOk when it loads.
std::pair<hfrt::Status, std::string> load(const std::string& bytes) {
  try {
    (void)hfrt::Model::from_memory(bytes.data(), bytes.size());
    return {hfrt::Status::kOk, ""};
  } catch (const hfrt::Error& e) {
    return {e.status(), e.what()};
  }
}

void expect_error(const std::string& bytes, hfrt::Status status, const std::string& words) {
  const auto [s, message] = load(bytes);
  EXPECT_EQ(static_cast<int>(s), static_cast<int>(status)) << message;
  EXPECT_NE(message.find(words), std::string::npos) << message;
}
}  // namespace

TEST(RuntimeLoader, TheHandBuiltFileLoadsWithItsTables) {
  const std::string b = testing::hand_built_runtime_bytes();
  const hfrt::Model m = hfrt::Model::from_memory(b.data(), b.size());
  EXPECT_EQ(m.class_count(), 17);
  EXPECT_EQ(m.tree_count(), 2u);
  EXPECT_EQ(m.leaf_count(), 6u);
  EXPECT_FALSE(m.training_camera().present);
  EXPECT_EQ(m.provenance_json(), "{\"test\":true}");
}

TEST(RuntimeLoader, EveryTruncationIsAFormatError) {
  const std::string b = testing::hand_built_runtime_bytes();
  for (std::size_t n = 0; n < b.size(); ++n) {
    const auto [s, message] = load(b.substr(0, n));
    ASSERT_EQ(static_cast<int>(s), static_cast<int>(hfrt::Status::kFormat)) << n << " bytes: " << message;
    ASSERT_FALSE(message.empty());
  }
}

TEST(RuntimeLoader, WrongMagicVersionOrKindIsRefused) {
  const std::string good = testing::hand_built_runtime_bytes();
  std::string b = good;
  b[0] = 'X';
  expect_error(b, hfrt::Status::kFormat, "wrong magic");
  b = good, put_u32(b, 8, 2);
  expect_error(b, hfrt::Status::kVersion, "format version 2");
  b = good, put_u32(b, 12, 7);
  expect_error(b, hfrt::Status::kVersion, "model kind 7");
  b = good, put_u32(b, 16, 96);
  expect_error(b, hfrt::Status::kFormat, "header size");
  b = good + "extra";
  expect_error(b, hfrt::Status::kFormat, "truncated?");
}

TEST(RuntimeLoader, OffsetsPastTheEndAreFormatErrors) {
  const std::string good = testing::hand_built_runtime_bytes();
  std::string b = good;
  put_u64(b, hfrt::kHeaderBytes + 8, good.size() - 4);  // section 0 starts 4 bytes before the end
  expect_error(b, hfrt::Status::kFormat, "runs past the end");
  b = good, put_u64(b, hfrt::kHeaderBytes + 8, ~std::uint64_t{0});
  expect_error(b, hfrt::Status::kFormat, "runs past the end");
  b = good, put_u64(b, 40, good.size() + 1);  // provenance offset
  expect_error(b, hfrt::Status::kFormat, "provenance");
  b = good, put_u64(b, 32, ~std::uint64_t{0} - 3);  // section table offset
  expect_error(b, hfrt::Status::kFormat, "section table");
}

TEST(RuntimeLoader, CountsThatOverflowAreFormatErrors) {
  const std::string good = testing::hand_built_runtime_bytes();
  std::string b = good;
  put_u32(b, 20, 0xffffffffu);  // section count
  expect_error(b, hfrt::Status::kFormat, "section table");
  b = good, put_u32(b, section_offset(good, 2), 0xffffffffu);  // leaf count
  expect_error(b, hfrt::Status::kFormat, "leaves");
  b = good, put_u32(b, section_offset(good, 2) + 4, 0xfffffff0u);  // entry count
  expect_error(b, hfrt::Status::kFormat, "leaves");
  b = good, put_u32(b, section_offset(good, 1) + 8, 0xffffffffu);  // split count of tree 0
  expect_error(b, hfrt::Status::kFormat, "trees");
  b = good, put_u32(b, section_offset(good, 0) + 4, 0xffffffffu);  // tree count
  expect_error(b, hfrt::Status::kFormat, "tree count");
}

TEST(RuntimeLoader, ReferencesOutsideTheTablesAreFormatErrors) {
  const std::string good = testing::hand_built_runtime_bytes();
  const std::size_t trees = section_offset(good, 1), nodes = trees + 2 * hfrt::kTreeEntryBytes;
  std::string b = good;
  put_u32(b, nodes + 20, 0);  // node 0's left child is node 0: a cycle
  expect_error(b, hfrt::Status::kFormat, "out of range");
  b = good, put_u32(b, nodes + 24, static_cast<std::uint32_t>(-1 - 3));  // leaf 3 of a 3-leaf tree
  expect_error(b, hfrt::Status::kFormat, "out of range");
  b = good, put_u32(b, trees + 12, 5);  // tree 0's leaves at 5..8 of 6
  expect_error(b, hfrt::Status::kFormat, "outside the leaf table");
  b = good, put_u32(b, nodes, 0x7fc00000u);  // a NaN offset
  expect_error(b, hfrt::Status::kFormat, "not finite");
  const std::size_t leaves = section_offset(good, 2);
  b = good, put_u32(b, leaves + 8, 1000);  // leaf 0's first entry
  expect_error(b, hfrt::Status::kFormat, "spans entries outside");
  b = good, put_u32(b, section_offset(good, 3) + 8, 17);  // joint 0's part a
  expect_error(b, hfrt::Status::kFormat, "refers to a part");
}

TEST(RuntimeLoader, EveryFlippedByteLoadsOrIsAnError) {
  const std::string good = testing::hand_built_runtime_bytes();
  std::vector<std::uint16_t> depth(32 * 24, 0);
  for (int v = 6; v < 18; ++v)
    for (int u = 8; u < 24; ++u) depth[v * 32 + u] = static_cast<std::uint16_t>(400 + 3 * u);
  const double centre[3] = {0, 0, 450};
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string b = good;
    b[i] = static_cast<char>(b[i] ^ 0xff);
    try {
      const hfrt::Model m = hfrt::Model::from_memory(b.data(), b.size());
      (void)m.label(depth.data(), 32, 24, {30, 30, 16, 12, false}, centre);
    } catch (const hfrt::Error& e) {
      ASSERT_NE(e.status(), hfrt::Status::kOk);
      ASSERT_GT(std::strlen(e.what()), 0u);
    }
  }
}

TEST(RuntimeCApi, ErrorsAreCodesWithMessages) {
  std::string b = testing::hand_built_runtime_bytes();
  char message[256];
  hfrt_model* model = nullptr;
  ASSERT_EQ(hfrt_model_load_memory(b.data(), b.size(), &model, message, sizeof message), HFRT_OK);
  EXPECT_EQ(hfrt_model_class_count(model), 17);
  EXPECT_EQ(hfrt_model_needs_hand_centre(model), 0);
  EXPECT_EQ(hfrt_model_training_camera(model, nullptr), 0);
  hfrt_result* result = nullptr;
  const hfrt_intrinsics camera{30, 30, 16, 12, 0};
  EXPECT_EQ(hfrt_label_u16(model, nullptr, 32, 24, &camera, nullptr, &result, message, sizeof message), HFRT_ERROR_ARGUMENT);
  EXPECT_STREQ(message, "label: null depth image");
  std::vector<std::uint16_t> depth(32 * 24, 500);
  EXPECT_EQ(hfrt_label_u16(model, depth.data(), 0, 24, &camera, nullptr, &result, message, sizeof message), HFRT_ERROR_ARGUMENT);
  const hfrt_intrinsics no_focal{0, 30, 16, 12, 0};
  EXPECT_EQ(hfrt_label_u16(model, depth.data(), 32, 24, &no_focal, nullptr, &result, message, sizeof message), HFRT_ERROR_ARGUMENT);
  ASSERT_EQ(hfrt_label_u16(model, depth.data(), 32, 24, &camera, nullptr, &result, message, sizeof message), HFRT_OK);
  EXPECT_EQ(hfrt_result_pixel_count(result), 32u * 24);
  EXPECT_NE(hfrt_result_labels(result), nullptr);
  double xyz[3];
  EXPECT_EQ(hfrt_result_joint(result, 0, xyz), 1);
  EXPECT_EQ(hfrt_result_joint(result, 21, xyz), 0);
  hfrt_result_free(result);
  hfrt_model_free(model);

  b[0] = 'X';
  EXPECT_EQ(hfrt_model_load_memory(b.data(), b.size(), &model, message, sizeof message), HFRT_ERROR_FORMAT);
  EXPECT_NE(std::strstr(message, "wrong magic"), nullptr);
  char tiny[8];
  EXPECT_EQ(hfrt_model_load_memory(b.data(), b.size(), &model, tiny, sizeof tiny), HFRT_ERROR_FORMAT);
  EXPECT_EQ(std::strlen(tiny), 7u);  // cut to the buffer, NUL-terminated
  EXPECT_EQ(hfrt_model_load_file("/nonexistent/model.hfrt", &model, message, sizeof message), HFRT_ERROR_IO);
  EXPECT_STREQ(hfrt_status_name(HFRT_ERROR_VERSION), "version");
}

TEST(RuntimeReader, ARadiusModelNeedsAHandCentre) {
  forest::HandPartForest f = testing::hand_built_forest();
  forest::LabellingSettings l = effective_labelling(f, {});
  l.segmentation.strategy = segmentation::HandRegionStrategy::kJointRadius;
  l.segmentation.radius_mm = 100;
  const std::string b = hand_part_forest_runtime_bytes(f, l, forest::MeanShiftSettings{}, std::nullopt, "{}");
  const hfrt::Model m = hfrt::Model::from_memory(b.data(), b.size());
  const std::vector<float> depth(16 * 16, 400.0f);
  try {
    (void)m.label(depth.data(), 16, 16, {30, 30, 8, 8, false});
    FAIL() << "labelled without a hand centre";
  } catch (const hfrt::Error& e) {
    EXPECT_EQ(e.status(), hfrt::Status::kArgument);
    EXPECT_NE(std::string(e.what()).find("hand centre"), std::string::npos);
  }
  const double centre[3] = {0, 0, 400};
  EXPECT_GT(m.label(depth.data(), 16, 16, {30, 30, 8, 8, false}, centre).pixel.size(), 0u);
}

}  // namespace hf::runtime
