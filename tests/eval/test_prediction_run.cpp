// The prediction driver: call order for stateful and stateless predictors, the same bytes on any
// thread count, and a round trip of the hand-part forest through predictions, text and label pack.
#include "eval/predict/prediction_run.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/hand_parts.hpp"
#include "datasets/community_format.hpp"
#include "datasets/ground_truth.hpp"
#include "eval/predict/predictor_registry.hpp"
#include "eval/prediction_file.hpp"
#include "predict_fixtures.hpp"
#include "tests/models/forest/toy_hand_pack.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <omp.h>
#include <sstream>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;

// Records every call; predicts joint 0 of the data's layout at (frame index, 0, 500) mm.
class RecordingPredictor final : public predict::Predictor {
 public:
  explicit RecordingPredictor(bool stateful) : stateful_(stateful) {}
  std::string method() const override { return "recording"; }
  nlohmann::json config() const override { return {{"stateful", stateful_}}; }
  std::uint64_t seed() const override { return 3; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout& data_layout) const override { return data_layout; }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return stateful_; }
  void begin_sequence(const std::string& sequence) override { calls.push_back("begin " + sequence); }
  predict::FramePrediction predict(const datasets::Frame& frame, std::size_t index) override {
    if (stateful_) calls.push_back(frame.id);
    predict::FramePrediction p;
    p.joints = datasets::JointPositions(frame.layout->size() + joint_count_offset);
    if (p.joints.size() > 0) p.joints.set(0, Eigen::Vector3d(static_cast<double>(index), 0, 500));
    p.figures["seen"] = 1;
    p.record = {{"index", index}};
    return p;
  }
  void finish(const std::vector<nlohmann::json>& r, const core::Provenance& provenance) override {
    records = r;
    finished_with = provenance;
  }

  std::vector<std::string> calls;
  std::vector<nlohmann::json> records;
  core::Provenance finished_with;
  int joint_count_offset = 0;

 private:
  bool stateful_;
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

predict::PredictionOutputs outputs_in(const fs::path& dir, bool labels) {
  fs::create_directories(dir);
  predict::PredictionOutputs out;
  out.predictions = dir / "pred.h5";
  out.text = dir / "pred.txt";
  if (labels) out.labels = dir / "labels.h5";
  return out;
}

std::unique_ptr<predict::Predictor> forest_predictor(const fs::path& model, const std::string& flags) {
  const predict::PredictorFamily& family = predict::predictor_family_for_model(model);
  CLI::App app;
  const std::unique_ptr<predict::PredictorFactory> factory = family.make_factory();
  factory->add_flags(app);
  app.parse(flags, false);
  return factory->create(model);
}

struct ThreadCount {
  explicit ThreadCount(int n) : saved(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved); }
  int saved;
};

TEST(PredictionRun, StatefulPredictorSeesBeginSequenceAtEachNewSequenceAndFramesInOrder) {
  const fs::path pack = fs::temp_directory_path() / "sequences.h5";
  testing::write_sequence_pack(pack, {"a", "a", "b", "b", "b", "a"});
  const ThreadCount two(2);
  RecordingPredictor p(true);
  const predict::PredictionSummary s = predict::run_prediction(p, predict::open_pack_input({pack}), outputs_in(fs::temp_directory_path() / "stateful", false));
  EXPECT_EQ(p.calls, (std::vector<std::string>{"begin a", "f0", "f1", "begin b", "f2", "f3", "f4", "begin a", "f5"}));
  EXPECT_EQ(s.frames, 6u);
  EXPECT_EQ(s.figures.at("seen"), 6u);
}

TEST(PredictionRun, FinishGetsEveryRecordInFrameOrderAndTheProvenance) {
  const fs::path pack = fs::temp_directory_path() / "sequences.h5";
  testing::write_sequence_pack(pack, std::vector<std::string>(40, "s"));
  const ThreadCount two(2);
  RecordingPredictor p(false);
  const predict::PredictionOutputs out = outputs_in(fs::temp_directory_path() / "stateless", false);
  const predict::PredictionSummary s = predict::run_prediction(p, predict::open_pack_input({pack}), out);
  EXPECT_TRUE(p.calls.empty());  // no begin_sequence for a stateless predictor
  ASSERT_EQ(p.records.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(p.records[i]["index"], i);
  EXPECT_EQ(p.finished_with.tool, "hf-predict");
  EXPECT_EQ(p.finished_with.seed, 3u);
  EXPECT_EQ(p.finished_with.config["stateful"], false);
  EXPECT_EQ(p.finished_with.config["data"]["frames"], 40);
  EXPECT_EQ(s.to_json()["seen"], 40);

  const PredictionFile pred = read_predictions(out.predictions);
  EXPECT_EQ(pred.method, "recording");
  EXPECT_EQ(pred.poses.joint_set, "icvl");
  ASSERT_EQ(pred.poses.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_EQ(pred.poses.frame_ids[i], fmt::format("f{}", i));
    EXPECT_TRUE(pred.poses.is_valid(i, 0));
    EXPECT_FALSE(pred.poses.is_valid(i, 1));
    EXPECT_EQ(pred.poses.joint(i, 0).x(), static_cast<double>(i));
  }
}

TEST(PredictionRun, ContractBreachesAndImpossibleRequestsAreClearErrors) {
  const fs::path pack = fs::temp_directory_path() / "sequences.h5";
  testing::write_sequence_pack(pack, {"a", "a"});
  RecordingPredictor p(false);
  EXPECT_THROW(predict::run_prediction(p, predict::open_pack_input({pack}), predict::PredictionOutputs{}), core::Error);  // no --out
  try {
    predict::run_prediction(p, predict::open_pack_input({pack}), outputs_in(fs::temp_directory_path() / "labels", true));
    ADD_FAILURE() << "a label pack from a family without part labels";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "--labels: recording gives no per-pixel part labels");
  }
  p.joint_count_offset = 1;
  try {
    predict::run_prediction(p, predict::open_pack_input({pack}), outputs_in(fs::temp_directory_path() / "size", false));
    ADD_FAILURE() << "joints of the wrong count";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "recording: frame f0: 17 joints where layout 'icvl' has 16");
  }
}

TEST(PredictionRun, StatelessPredictorWritesTheSameBytesOnOneAndTwoThreads) {
  const fs::path model = fs::temp_directory_path() / "forest.h5", pack = fs::temp_directory_path() / "toy.h5";
  testing::write_toy_forest(model);
  forest::testing::write_toy_hand_pack(pack, 8, 21);
  std::vector<std::string> bytes[2];
  nlohmann::json figures[2];
  for (int threads : {1, 2}) {
    const ThreadCount count(threads);
    const std::unique_ptr<predict::Predictor> p = forest_predictor(model, "--max-pixels 300 --seed 4");
    const predict::PredictionOutputs out = outputs_in(fs::temp_directory_path() / fmt::format("threads{}", threads), true);
    nlohmann::json j = predict::run_prediction(*p, predict::open_pack_input({pack}), out).to_json();
    j.erase("seconds"), j.erase("frames_per_second");
    figures[threads - 1] = j;
    bytes[threads - 1] = {read_bytes(out.predictions), read_bytes(out.text), read_bytes(out.labels)};
  }
  EXPECT_EQ(figures[0], figures[1]);
  EXPECT_EQ(figures[0]["classified_pixels"], 8 * 300);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(bytes[0][k].empty());
    EXPECT_TRUE(bytes[0][k] == bytes[1][k]) << "output " << k << " differs between 1 and 2 threads";
  }
}

TEST(PredictionRun, ForestRoundTripThroughPredictionsTextAndLabelPack) {
  const fs::path model = fs::temp_directory_path() / "forest.h5", pack = fs::temp_directory_path() / "toy.h5";
  testing::write_toy_forest(model);
  forest::testing::write_toy_hand_pack(pack, 4, 5);
  const std::unique_ptr<predict::Predictor> p = forest_predictor(model, "");
  const predict::PredictionOutputs out = outputs_in(fs::temp_directory_path() / "round_trip", true);
  const predict::PredictionSummary s = predict::run_prediction(*p, predict::open_pack_input({pack}), out);

  // Every valid pixel of a toy frame is hand (segment radius 0) and carries a part label.
  const datasets::DatasetPack data(pack);
  std::uint64_t valid = 0;
  for (std::size_t i = 0; i < data.size(); ++i)
    valid += data.load(i).depth.valid_count();
  EXPECT_EQ(s.classified_pixels, valid);
  EXPECT_TRUE(s.scored);
  EXPECT_TRUE(s.filtered);  // the toy forest's posterior filter
  EXPECT_EQ(s.confusion.total(), valid);
  EXPECT_EQ(s.before_filter.total(), valid);
  EXPECT_GT(s.confusion.pixel_accuracy(), 0.8);

  const PredictionFile pred = read_predictions(out.predictions);
  EXPECT_EQ(pred.method, "hand-part-rdf");
  EXPECT_EQ(pred.poses.joint_set, "icvl");  // mapped from the forest's canonical joints
  EXPECT_EQ(pred.poses.joint_count, 16);
  EXPECT_EQ(pred.provenance.tool, "hf-predict");
  EXPECT_EQ(pred.provenance.config["model"], model.string());
  EXPECT_EQ(pred.provenance.config["data"]["frames"], 4);
  ASSERT_EQ(pred.poses.size(), 4u);
  EXPECT_EQ(pred.poses.frame_ids[3], "toy/3");

  const datasets::UvdTable text = datasets::read_uvd_file(out.text, 16);
  ASSERT_EQ(text.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    for (int j = 0; j < 16; ++j) {
      EXPECT_EQ(pred.poses.is_valid(i, j), std::isfinite(text.frame(i)[3 * j])) << i << " " << j;
      if (!pred.poses.is_valid(i, j)) continue;
      const Eigen::Vector3d xyz = pred.camera.uvd_to_xyz(Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(text.frame(i) + 3 * j)));
      EXPECT_NEAR((xyz - pred.poses.joint(i, j)).norm(), 0.0, 1e-3);
    }

  const datasets::DatasetPack labels(out.labels);
  ASSERT_EQ(labels.size(), 4u);
  EXPECT_TRUE(labels.has_parts());
  EXPECT_EQ(labels.header().provenance.config, pred.provenance.config);
  // The pack's labels are the ones scored: hand pixels agree with the truth as often as the
  // confusion matrix's diagonal says.
  std::uint64_t right = 0, diagonal = 0;
  for (int c = 0; c < s.confusion.class_count(); ++c) diagonal += s.confusion.count(c, c);
  for (std::size_t i = 0; i < 4; ++i) {
    const datasets::Frame truth = data.load(i), labelled = labels.load(i);
    const auto depth = [](const datasets::Frame& f) { return std::vector<float>(f.depth.depth_mm().begin(), f.depth.depth_mm().end()); };
    EXPECT_EQ(depth(labelled), depth(truth));
    for (std::size_t px = 0; px < truth.depth.size(); ++px) {
      if (!truth.depth.valid_mask()[px]) {
        EXPECT_EQ(labelled.parts->labels[px], datasets::kBackgroundLabel);
        continue;
      }
      EXPECT_LT(labelled.parts->labels[px], datasets::kLabelledPartCount);
      right += labelled.parts->labels[px] == truth.parts->labels[px];
    }
  }
  EXPECT_EQ(right, diagonal);
}

// The shape the community's evaluation scripts read (np.loadtxt of a results file): one frame per
// line, nothing but 3 x J numbers, in the asked joint set; the names beside it in their own file.
TEST(PredictionRun, TextIsTheCommunityShapeInTheAskedJointSet) {
  const fs::path model = fs::temp_directory_path() / "forest.h5", pack = fs::temp_directory_path() / "toy.h5";
  testing::write_toy_forest(model);
  forest::testing::write_toy_hand_pack(pack, 3, 5);
  const std::unique_ptr<predict::Predictor> p = forest_predictor(model, "");
  predict::PredictionOutputs out = outputs_in(fs::temp_directory_path() / "community", false);
  out.text_joint_set = "canonical";
  out.text_frame_names = out.text.string() + ".names";
  predict::run_prediction(*p, predict::open_pack_input({pack}), out);
  std::istringstream lines(read_bytes(out.text));
  std::string line;
  int frames = 0, finite = 0;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string field;
    int count = 0;
    while (fields >> field) {
      std::size_t used = 0;
      const double v = std::stod(field, &used);  // "nan" parses too; a name would throw
      EXPECT_EQ(used, field.size()) << field;
      finite += std::isfinite(v);
      ++count;
    }
    EXPECT_EQ(count, 21 * 3) << "line " << frames + 1;
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  EXPECT_GT(finite, 0);
  EXPECT_EQ(read_bytes(out.text_frame_names), "toy/0\ntoy/1\ntoy/2\n");
  // Read back by the community reader as the canonical joint set, the joints are the HDF5 file's.
  const PredictionFile pred = read_predictions(out.predictions);
  const datasets::PoseSet canonical = datasets::to_joint_set(pred.poses, "canonical");
  const datasets::UvdTable text = datasets::read_uvd_file(out.text, 21);
  for (int j = 0; j < 21; ++j) {
    EXPECT_EQ(canonical.is_valid(1, j), std::isfinite(text.frame(1)[3 * j])) << j;
    if (!canonical.is_valid(1, j)) continue;
    const Eigen::Vector3d xyz = pred.camera.uvd_to_xyz(Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(text.frame(1) + 3 * j)));
    EXPECT_NEAR((xyz - canonical.joint(1, j)).norm(), 0.0, 1e-3) << j;
  }
  predict::PredictionOutputs orphan = outputs_in(fs::temp_directory_path() / "orphan", false);
  orphan.text.clear();
  orphan.text_joint_set = "icvl";
  EXPECT_THROW(predict::run_prediction(*p, predict::open_pack_input({pack}), orphan), core::Error);
}

}  // namespace
}  // namespace hf::eval
