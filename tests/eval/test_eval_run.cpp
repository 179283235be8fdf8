// hf-eval's run in-process: files in, summary/CSV/plots/HTML out, frame-count checks, config
// files, same input -> same bytes, and the published ICVL figures through the whole pipeline.
#include "datasets/benchmark_layouts.hpp"

#include "datasets/community_format.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/ground_truth.hpp"
#include "eval/eval_config.hpp"
#include "eval/eval_outputs.hpp"
#include "eval/eval_run.hpp"
#include "eval/eval_summary.hpp"
#include "eval/gnuplot_plots.hpp"
#include "eval/html_report.hpp"
#include "eval/prediction_file.hpp"

#include <cmath>
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Four ICVL-format frames; the prediction moves every joint 2 px in u at d = 240.99 mm, which is
// 2 mm in x through the ICVL camera (fx 240.99).
struct Fixture {
  fs::path dir, gt, pred, short_pred;
  Fixture() {
    dir = fs::temp_directory_path() / "hf_eval_run";
    fs::remove_all(dir);
    fs::create_directories(dir);
    datasets::UvdTable g, p;
    g.joint_count = p.joint_count = 16;
    for (int f = 0; f < 4; ++f) {
      g.frame_names.push_back(fmt_name(f));
      p.frame_names.push_back("");
      for (int j = 0; j < 16; ++j) {
        const double u = 100 + j, v = 80 + 2 * j, d = 240.99;
        g.uvd.insert(g.uvd.end(), {u, v, d});
        p.uvd.insert(p.uvd.end(), {u + 2, v, d});
      }
    }
    g.source_lines = p.source_lines = {1, 2, 3, 4};
    gt = dir / "labels.txt";
    pred = dir / "pred.txt";
    datasets::write_uvd_file(gt, g);
    datasets::write_uvd_file(pred, p);
    datasets::UvdTable s = p;
    s.frame_names.resize(2);
    s.uvd.resize(2 * 48);
    short_pred = dir / "short.txt";
    datasets::write_uvd_file(short_pred, s);
  }
  static std::string fmt_name(int f) {
    return fmt::format("test_seq_{}/image_000{}.png", f < 2 ? 1 : 2, f);
  }
  EvalConfig config() const {
    EvalConfig c;
    c.dataset = "icvl";
    c.gt = {gt};
    c.methods = {MethodSpec{"mine", pred, std::nullopt, "", ""}};
    c.out = dir / "out";
    return c;
  }
};

TEST(EvalRun, TwoMillimetresEverywhere) {
  const Fixture fx;
  const EvalRun run = run_evaluation(fx.config());
  ASSERT_EQ(run.methods.size(), 1u);
  EXPECT_NEAR(run.methods[0].frame_mean_error.mean_mm, 2.0, 1e-12);
  EXPECT_EQ(run.methods[0].per_sequence.size(), 2u);
  EXPECT_DOUBLE_EQ(run.methods[0].max_error_success.fraction_at(3.0), 1.0);  // 2 mm up to rounding
  EXPECT_DOUBLE_EQ(run.methods[0].max_error_success.fraction_at(1.0), 0.0);
}

TEST(EvalRun, FrameCountMismatchIsAnErrorUnlessRestricted) {
  const Fixture fx;
  EvalConfig c = fx.config();
  c.methods = {MethodSpec{"short", fx.short_pred, std::nullopt, "", ""}};
  try {
    run_evaluation(c);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("2 predicted frames but 4 ground-truth frames"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fx.short_pred.string()), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  c.methods[0].frames = parse_frame_range("2:4", "test");
  const EvalRun run = run_evaluation(c);
  EXPECT_EQ(run.methods[0].frames, (FrameRange{2, 4}));
  ASSERT_EQ(run.methods[0].per_sequence.size(), 1u);
  EXPECT_EQ(run.methods[0].per_sequence[0].name, "test_seq_2");
  c.methods[0].frames = parse_frame_range("0:3", "test");
  EXPECT_THROW(run_evaluation(c), core::Error);
}

// A published file of camera-frame xyz (an image name and 48 values per line, like the community
// collection's CVPR18_ICVL_denseReg_ori.txt) is refused as uvd, scored right with format xyz.
TEST(EvalRun, XyzTextIsRefusedAsUvdAndScoredWithItsFormat) {
  const Fixture fx;
  const datasets::Camera cam = datasets::icvl_camera();
  datasets::UvdTable p = datasets::read_uvd_file(fx.pred, 16);
  for (std::size_t k = 0; k < p.uvd.size(); k += 3) {
    const Eigen::Vector3d xyz = cam.uvd_to_xyz(Eigen::Vector3d(p.uvd[k], p.uvd[k + 1], p.uvd[k + 2]));
    for (int a = 0; a < 3; ++a) p.uvd[k + a] = xyz[a];
  }
  for (std::size_t f = 0; f < p.size(); ++f) p.frame_names[f] = Fixture::fmt_name(static_cast<int>(f));
  const fs::path xyz_file = fx.dir / "xyz.txt";
  datasets::write_uvd_file(xyz_file, p);
  EvalConfig c = fx.config();
  c.methods = {MethodSpec{"dense", xyz_file, std::nullopt, "", ""}};
  try {
    run_evaluation(c);
    FAIL() << "xyz read as uvd was scored";
  } catch (const core::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(xyz_file.string()), std::string::npos) << m;
    EXPECT_NE(m.find("--pred-format dense=xyz"), std::string::npos) << m;
  }
  c.methods[0].text_format = "xyz";
  EXPECT_NEAR(run_evaluation(c).methods[0].frame_mean_error.mean_mm, 2.0, 1e-9);
  c.methods[0].text_format = "uvd";  // asked for explicitly: scored as given (and far off)
  EXPECT_GT(run_evaluation(c).methods[0].frame_mean_error.mean_mm, 100.0);
  c.methods[0].text_format = "xyz";
  c.methods[0].file = fx.pred;  // u, v, d read as xyz are still numbers; the format is the user's word
  EXPECT_GT(run_evaluation(c).methods[0].frame_mean_error.mean_mm, 100.0);
}

TEST(EvalRun, ConfigMethodFormatIsChecked) {
  const Fixture fx;
  std::ofstream(fx.dir / "fmt.toml") << "dataset = \"icvl\"\n[[method]]\nname = \"a\"\nfile = \"pred.txt\"\nformat = \"xyz\"\n";
  EXPECT_EQ(read_eval_config(fx.dir / "fmt.toml").methods.at(0).text_format, "xyz");
  std::ofstream(fx.dir / "bad.toml") << "dataset = \"icvl\"\n[[method]]\nname = \"a\"\nfile = \"pred.txt\"\nformat = \"xzy\"\n";
  try {
    read_eval_config(fx.dir / "bad.toml");
    FAIL() << "bad format accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("format"), std::string::npos) << e.what();
  }
}

TEST(EvalRun, MalformedPredictionLineNamesFileAndLine) {
  const Fixture fx;
  std::ofstream(fx.dir / "broken.txt") << bytes(fx.pred) << "1 2 3\n";
  EvalConfig c = fx.config();
  c.methods = {MethodSpec{"broken", fx.dir / "broken.txt", std::nullopt, "", ""}};
  try {
    run_evaluation(c);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find((fx.dir / "broken.txt").string() + ":5:"), std::string::npos) << e.what();
  }
}

TEST(EvalRun, VisibilityThatCoversNoGroundTruthFrameIsAnError) {
  const Fixture fx;
  fs::create_directories(fx.dir / "P1");
  std::ofstream(fx.dir / "P1" / "visible_fingertips.txt") << "000000_depth.png 1 1 1 1 1\n";
  EvalConfig c = fx.config();
  c.visibility = {fx.dir / "P1" / "visible_fingertips.txt"};
  try {
    run_evaluation(c);
    FAIL() << "accuracy from 0 tips was reported";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), fmt::format("--visibility {}: covers none of the 4 ground-truth frames (frame ids like '{}')",
                                       c.visibility[0].string(), Fixture::fmt_name(0)).c_str());
  }
}

TEST(EvalConfig, OutOfRangeNumbersNameTheKeyAndTheRange) {
  const Fixture fx;
  const auto error = [&](const std::string& text) {
    std::ofstream(fx.dir / "range.toml") << text;
    try {
      read_eval_config(fx.dir / "range.toml");
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string at = (fx.dir / "range.toml").string() + ":1: setting ";
  EXPECT_EQ(error("fingertip_radius_mm = -1.0\n"), at + "'fingertip_radius_mm' must be in (0, 200], not -1");
  EXPECT_EQ(error("[thresholds]\nstep_mm = nan\n"), (fx.dir / "range.toml").string() + ":2: setting 'thresholds.step_mm' must be in (0, 1000], not nan");
  EXPECT_EQ(error("[thresholds]\nmax_mm = 1e9\n"), (fx.dir / "range.toml").string() + ":2: setting 'thresholds.max_mm' must be in [0, 1000], not 1000000000");
}

TEST(EvalRun, OutputsAreCompleteAndReproducible) {
  const Fixture fx;
  EvalConfig c = fx.config();
  c.plots = gnuplot_available();
  const core::Provenance prov{"hf-eval", "0.1.0", "test", 0, c.to_json()};
  const EvalOutputs a = write_evaluation_outputs(run_evaluation(c), prov, c.out);
  for (const char* f : {"summary.json", "max_error_success.csv", "mean_error_success.csv", "joint_success.csv",
                        "per_joint_mean_error.csv", "per_sequence.csv", "per_frame_error_mine.csv", "report.html"})
    EXPECT_TRUE(fs::exists(c.out / f)) << f;
  const nlohmann::json& s = a.summary;
  const nlohmann::json& m = s["methods"]["mine"];
  EXPECT_NEAR(m["mean_error_mm"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(m["per_joint_mean_mm"]["thumb_tip"].get<double>(), 2.0, 1e-12);
  ASSERT_EQ(m["max_error_success"].size(), 81u);
  EXPECT_EQ(m["max_error_success"][3], (nlohmann::json{3.0, 1.0}));
  EXPECT_EQ(m["max_error_success"][1], (nlohmann::json{1.0, 0.0}));
  EXPECT_EQ(s["provenance"]["tool"], "hf-eval");
  const std::string summary = bytes(c.out / "summary.json"), curve = bytes(c.out / "max_error_success.csv");
  write_evaluation_outputs(run_evaluation(c), prov, c.out);
  EXPECT_EQ(bytes(c.out / "summary.json"), summary);
  EXPECT_EQ(bytes(c.out / "max_error_success.csv"), curve);
  const std::string html = bytes(c.out / "report.html");
  EXPECT_NE(html.find("<td>mine</td>"), std::string::npos);
  if (!c.plots) GTEST_SKIP() << "gnuplot is not installed: plots not checked";
  for (const char* f : {"per_joint_error", "max_error_success", "mean_error_success", "joint_success", "per_frame_error_mine"}) {
    const std::string png = bytes(c.out / (std::string(f) + ".png")), svg = bytes(c.out / (std::string(f) + ".svg"));
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
    EXPECT_GT(png.size(), 5000u) << f;
    EXPECT_NE(svg.find("<svg"), std::string::npos) << f;
    EXPECT_FALSE(fs::exists(c.out / (std::string(f) + ".png.tmp")));
  }
  EXPECT_NE(html.find("data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // PNGs embedded
}

TEST(EvalRun, HdfPredictionsInTheirOwnAxisConventionAndJointSet) {
  const Fixture fx;
  const datasets::GroundTruth gt = datasets::load_ground_truth({"icvl", {fx.gt}, ""});
  // The ground truth itself, stored y-up in the canonical 21-joint layout: after the y flip and
  // the canonical -> icvl mapping the error must vanish on every joint ICVL can express.
  PredictionFile pf;
  pf.method = "oracle";
  pf.camera = datasets::icvl_camera();
  pf.camera.y_up = true;
  datasets::PoseSet canon;
  canon.joint_set = "canonical";
  canon.resize(gt.poses.size(), 21);
  const datasets::JointMapping to_canon = datasets::benchmark_joints("icvl").to_canonical;
  for (std::size_t f = 0; f < gt.poses.size(); ++f) {
    datasets::JointPositions j(16);
    for (int k = 0; k < 16; ++k) j.set(k, gt.poses.joint(f, k));
    const datasets::JointPositions c = to_canon.apply(j);
    for (int k = 0; k < 21; ++k) {
      Eigen::Map<Eigen::Vector3d>(canon.xyz_mm.data() + (f * 21 + k) * 3) = c.xyz_mm.col(k);
      canon.xyz_mm[(f * 21 + k) * 3 + 1] *= -1;  // y-up
      canon.valid[f * 21 + k] = c.valid[k];
    }
  }
  canon.frame_ids = gt.poses.frame_ids;
  canon.sequences = gt.poses.sequences;
  pf.poses = canon;
  write_predictions(fx.dir / "oracle.h5", pf);
  EvalConfig c = fx.config();
  c.methods = {MethodSpec{"oracle", fx.dir / "oracle.h5", std::nullopt, "", ""}};
  const EvalRun run = run_evaluation(c);
  EXPECT_EQ(run.methods[0].joint_error.failed, 0u);
  EXPECT_NEAR(run.methods[0].frame_mean_error.mean_mm, 0.0, 1e-3);  // float32 storage
}

TEST(EvalConfig, TomlWithFlagsLikeKeysAndErrors) {
  const Fixture fx;
  const fs::path toml = fx.dir / "eval.toml";
  std::ofstream(toml) << "dataset = \"icvl\"\ngt = [\"labels.txt\"]\nout = \"o\"\nframes = \"0:4\"\n"
                         "joints = [\"fingertips\", \"palm\"]\nplots = false\n[thresholds]\nmax_mm = 40\nstep_mm = 0.5\n"
                         "[[method]]\nname = \"mine\"\nfile = \"pred.txt\"\nframes = \"0:4\"\n";
  const EvalConfig c = read_eval_config(toml);
  EXPECT_EQ(c.gt, std::vector<fs::path>{fx.dir / "labels.txt"});
  EXPECT_EQ(c.out, fx.dir / "o");
  EXPECT_EQ(c.thresholds.max_mm, 40.0);
  EXPECT_EQ(c.thresholds.values_mm().size(), 81u);
  ASSERT_EQ(c.methods.size(), 1u);
  EXPECT_EQ(c.methods[0].file, fx.dir / "pred.txt");
  const EvalRun run = run_evaluation(c);
  EXPECT_EQ(run.methods[0].joint_names.size(), 6u);
  std::ofstream(fx.dir / "typo.toml") << "dataset = \"icvl\"\nthreshold = 3\n";
  try {
    read_eval_config(fx.dir / "typo.toml");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("typo.toml:2: setting 'threshold' is not a known setting"), std::string::npos) << e.what();
  }
}

TEST(EvalRun, PublishedIcvlThroughTheWholePipeline) {
  const fs::path icvl = fs::path(HANDFORGE_SHARED_DATA) / "icvl";
  if (!fs::exists(icvl / "test_seq_1.txt")) GTEST_SKIP() << "no shared ICVL data";
  EvalConfig c;
  c.dataset = "icvl";
  c.gt = {icvl};  // the folder: test_seq_1.txt then test_seq_2.txt
  c.methods = {parse_method_spec(fmt::format("LRF={}", (icvl / "results/CVPR14_LRF_Results.txt").string())),
               parse_method_spec(fmt::format("DeepPrior={}@0:702", (icvl / "results/CVWW15_ICVL_Prior.txt").string()))};
  const EvalRun run = run_evaluation(c);
  const nlohmann::json s = summary_json(run, core::Provenance{});
  EXPECT_EQ(std::round(s["methods"]["LRF"]["mean_error_mm"].get<double>() * 1000) / 1000, 12.578);
  EXPECT_EQ(std::round(s["methods"]["LRF"]["max_error_success"][40][1].get<double>() * 1e4) / 1e4, 0.7086);
  EXPECT_EQ(std::round(s["methods"]["DeepPrior"]["mean_error_mm"].get<double>() * 1000) / 1000, 10.427);
  EXPECT_EQ(s["ground_truth"]["frame_count"], 1596);
  c.methods[1].frames.reset();  // DeepPrior over both sequences: a clear mismatch error
  EXPECT_THROW(run_evaluation(c), core::Error);
}

// A pack of `frames` frames on `camera` with 21 canonical joints spread over the image at 300-400 mm.
void write_canonical_pack(const fs::path& path, const datasets::Camera& camera, int frames) {
  datasets::DatasetPackWriter w(path, datasets::PackHeader{camera, "canonical", {}, false, core::Provenance{"test", "0.1.0", "abc", 0, {}}});
  for (int i = 0; i < frames; ++i) {
    datasets::Frame f;
    f.id = fmt::format("synth-0000/{:05d}", i);
    f.sequence = "synth-0000";
    f.camera = camera;
    f.depth = datasets::DepthImage(camera.width_px, camera.height_px);
    f.layout = &datasets::canonical_layout();
    f.joints = datasets::JointPositions(21);
    for (int j = 0; j < 21; ++j) f.joints.set(j, Eigen::Vector3d(-40.0 + 4 * j, 30.0 - 3 * j + i, 300.0 + 5 * j));
    w.append(f);
  }
  w.commit();
}

TEST(EvalPresets, SyntheticScoresAPackOnTheCanonicalJointsWithItsOwnCamera) {
  const fs::path dir = fs::temp_directory_path() / "hf_eval_synthetic_preset";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const datasets::Camera cam = datasets::kinect2_camera();
  write_canonical_pack(dir / "test.h5", cam, 3);
  const datasets::GroundTruth gt = datasets::load_ground_truth({"synthetic", {dir / "test.h5"}, ""});
  EXPECT_EQ(gt.poses.joint_set, "canonical");
  EXPECT_EQ(gt.poses.joint_count, 21);
  EXPECT_EQ(gt.poses.size(), 3u);
  EXPECT_DOUBLE_EQ(gt.camera.fx_px, cam.fx_px);

  // Every joint 3 mm off in z: the mean error is 3 mm over all 21 joints.
  PredictionFile pf;
  pf.method = "shifted";
  pf.camera = cam;
  pf.poses = gt.poses;
  for (std::size_t k = 2; k < pf.poses.xyz_mm.size(); k += 3) pf.poses.xyz_mm[k] += 3.0;
  write_predictions(dir / "shifted.h5", pf);
  EvalConfig c;
  c.dataset = "synthetic";
  c.gt = {dir / "test.h5"};
  c.methods = {MethodSpec{"shifted", dir / "shifted.h5", std::nullopt, "", ""}};
  c.out = dir / "out";
  const EvalRun run = run_evaluation(c);
  ASSERT_EQ(run.methods.size(), 1u);
  EXPECT_NEAR(run.methods[0].frame_mean_error.mean_mm, 3.0, 1e-9);
}

TEST(EvalPresets, SyntheticRefusesTextLabelsFoldersAndMixedCameras) {
  const fs::path dir = fs::temp_directory_path() / "hf_eval_synthetic_refusals";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_canonical_pack(dir / "icvl.h5", datasets::icvl_camera(), 2);
  write_canonical_pack(dir / "kinect2.h5", datasets::kinect2_camera(), 2);
  std::ofstream(dir / "labels.txt") << "1 2 3\n";
  const auto message = [](const datasets::GroundTruthSpec& spec) {
    try {
      datasets::load_ground_truth(spec);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"synthetic", {dir / "labels.txt"}, ""}).find("labels.txt: dataset 'synthetic' reads its ground truth from dataset packs"),
            std::string::npos);
  EXPECT_NE(message({"synthetic", {dir}, ""}).find("a folder, where a dataset pack"), std::string::npos);
  const std::string mixed = message({"synthetic", {dir / "icvl.h5", dir / "kinect2.h5"}, ""});
  EXPECT_NE(mixed.find("kinect2.h5: camera"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("differs from the earlier ground truth"), std::string::npos) << mixed;
  // The same check holds for a benchmark preset given packs.
  EXPECT_NE(message({"icvl", {dir / "icvl.h5", dir / "kinect2.h5"}, ""}).find("differs"), std::string::npos);
}

TEST(EvalPresets, MshdLabelFilesHoldTwentyOneJointsThroughKinectTwo) {
  const fs::path dir = fs::temp_directory_path() / "hf_eval_mshd_preset";
  fs::remove_all(dir);
  fs::create_directories(dir);
  datasets::UvdTable t;
  t.joint_count = 21;
  for (int f = 0; f < 2; ++f) {
    t.frame_names.push_back("");
    for (int j = 0; j < 21; ++j) t.uvd.insert(t.uvd.end(), {200.0 + j, 150.0 + f, 500.0});
  }
  t.source_lines = {1, 2};
  datasets::write_uvd_file(dir / "mshd_labels.txt", t);
  const datasets::GroundTruth gt = datasets::load_ground_truth({"mshd", {dir / "mshd_labels.txt"}, ""});
  EXPECT_EQ(gt.poses.joint_set, "mshd");
  EXPECT_EQ(gt.poses.joint_count, 21);
  EXPECT_DOUBLE_EQ(gt.camera.fx_px, datasets::kinect2_camera().fx_px);
  // u = 200 on Kinect v2 at 500 mm: x = (200 - cx) * 500 / fx.
  const datasets::Camera k2 = datasets::kinect2_camera();
  EXPECT_NEAR(gt.poses.joint(0, 0).x(), (200.0 - k2.cx_px) * 500.0 / k2.fx_px, 1e-9);
}

}  // namespace
}  // namespace hf::eval
