#include "datasets/depth_cloud.hpp"

#include "datasets/depth_image.hpp"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <vector>

namespace hf::datasets {

TEST(DepthImage, SentinelsBecomeInvalid) {
  const std::vector<std::uint16_t> raw = {500, 32001, 0, 731, 2001, 1000};
  const std::vector<std::uint16_t> invalid = {32001, 2001};
  const DepthImage img = DepthImage::from_raw(raw, 3, 2, 1.0, invalid);
  EXPECT_EQ(img.valid_count(), 3u);
  EXPECT_TRUE(img.valid(0, 0));
  EXPECT_FALSE(img.valid(1, 0));
  EXPECT_FALSE(img.valid(2, 0));
  EXPECT_FLOAT_EQ(img.depth_mm(0, 1), 731.0f);
  EXPECT_EQ(img.depth_range_mm(), std::make_pair(500.0f, 1000.0f));
}

TEST(DepthImage, ScaleAndRawRoundTrip) {
  const std::vector<std::uint16_t> raw = {5000, 0, 7315};  // 0.1 mm units (MSHD-like)
  const DepthImage img = DepthImage::from_raw(raw, 3, 1, 0.1, {});
  EXPECT_FLOAT_EQ(img.depth_mm(2, 0), 731.5f);
  const std::vector<std::uint16_t> mm = img.to_raw_mm(32001);
  EXPECT_EQ(mm[0], 500);
  EXPECT_EQ(mm[1], 32001);
  EXPECT_EQ(mm[2], 732);
}

TEST(DepthImage, ViewsAndCrops) {
  DepthImage img(4, 3);
  img.set(2, 1, 900.0f);
  const DepthView crop = img.view().crop(1, 1, 10, 10);
  EXPECT_EQ(crop.width(), 3);
  EXPECT_EQ(crop.height(), 2);
  EXPECT_TRUE(crop.valid(1, 0));
  EXPECT_FLOAT_EQ(crop.depth_mm(1, 0), 900.0f);
  EXPECT_FLOAT_EQ(crop.depth_or(0, 0, 10000.0f), 10000.0f);   // invalid pixel
  EXPECT_FLOAT_EQ(crop.depth_or(-1, 0, 10000.0f), 10000.0f);  // outside
}

TEST(DepthImage, ToPointClouds) {
  DepthImage img(3, 2);
  img.set(1, 1, 500.0f);
  img.set(2, 0, 600.0f);
  const Camera cam{100, 100, 1, 1, 3, 2, false, "toy"};
  const auto organised = to_organized_cloud(img, cam);
  EXPECT_EQ(organised->width, 3u);
  EXPECT_EQ(organised->height, 2u);
  EXPECT_FALSE(organised->is_dense);
  const auto cloud = to_point_cloud(img, cam);
  ASSERT_EQ(cloud->size(), 2u);
}

}  // namespace hf::datasets
