#include "train/bench/xgboost_peer.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/bench_clock.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <string>
#include <xgboost/c_api.h>

namespace hf::train {

namespace {
void check(int rc, const char* what) {
  if (rc != 0) throw core::Error(fmt::format("bench: XGBoost {} failed: {}", what, XGBGetLastError()));
}

// Owning handles: freed on every path out, exceptions included.
struct Matrix {
  DMatrixHandle h = nullptr;
  Matrix(std::span<const float> x, std::size_t columns, int threads) {
    const std::size_t rows = columns ? x.size() / columns : 0;
    // NaN marks a missing value; the depth-difference responses are always finite.
    check(XGDMatrixCreateFromMat_omp(x.data(), rows, columns, std::numeric_limits<float>::quiet_NaN(), &h, threads),
          "XGDMatrixCreateFromMat");
  }
  ~Matrix() { XGDMatrixFree(h); }
  Matrix(const Matrix&) = delete;
  Matrix& operator=(const Matrix&) = delete;
};
struct Booster {
  BoosterHandle h = nullptr;
  explicit Booster(const Matrix* train) {
    DMatrixHandle m[1] = {train ? train->h : nullptr};
    check(XGBoosterCreate(m, train ? 1 : 0, &h), "XGBoosterCreate");
  }
  ~Booster() { XGBoosterFree(h); }
  Booster(const Booster&) = delete;
  Booster& operator=(const Booster&) = delete;
  void set(const char* name, const std::string& value) { check(XGBoosterSetParam(h, name, value.c_str()), name); }
};
}  // namespace

XgbForestRun run_xgboost_forest(const XgbForestSettings& s, std::span<const float> x_train, std::size_t columns,
                                std::span<const int> y_train, std::span<const float> x_test, int classes) {
  if (columns == 0 || x_train.size() != y_train.size() * columns || x_test.size() % columns != 0 || classes < 2)
    throw core::Error("bench: XGBoost's matrices disagree with their labels or columns");
  check(XGBSetGlobalConfig(R"({"verbosity": 0})"), "XGBSetGlobalConfig");
  XgbForestRun out;
  std::vector<float> labels(y_train.begin(), y_train.end());
  core::bench::Clock::time_point t0 = core::bench::Clock::now();
  double c0 = core::bench::process_cpu_seconds();
  std::vector<char> model;
  {
    Matrix train(x_train, columns, s.threads);
    check(XGDMatrixSetFloatInfo(train.h, "label", labels.data(), labels.size()), "XGDMatrixSetFloatInfo");
    Booster booster(&train);
    booster.set("booster", "gbtree");
    booster.set("tree_method", "hist");
    booster.set("objective", "multi:softprob");
    booster.set("num_class", std::to_string(classes));
    booster.set("num_parallel_tree", std::to_string(s.trees));
    booster.set("learning_rate", "1");
    booster.set("max_depth", std::to_string(s.max_depth));
    booster.set("max_bin", std::to_string(s.max_bin));
    booster.set("subsample", fmt::format("{}", s.subsample));
    booster.set("colsample_bynode", fmt::format("{}", s.colsample_bynode));
    booster.set("min_child_weight", fmt::format("{}", s.min_child_weight));
    booster.set("nthread", std::to_string(s.threads));
    booster.set("seed", std::to_string(s.seed % 2147483647u));
    check(XGBoosterUpdateOneIter(booster.h, 0, train.h), "XGBoosterUpdateOneIter");  // the one round
    out.train_seconds = core::bench::seconds_since(t0);
    out.train_cpu_seconds = core::bench::process_cpu_seconds() - c0;
    out.trees_grown = s.trees * classes;

    Matrix test(x_test, columns, s.threads);
    c0 = core::bench::process_cpu_seconds();
    bst_ulong const* shape = nullptr;
    bst_ulong dims = 0;
    float const* prob = nullptr;
    check(XGBoosterPredictFromDMatrix(booster.h, test.h,
                                      R"({"type": 0, "training": false, "iteration_begin": 0, "iteration_end": 0, "strict_shape": true})",
                                      &shape, &dims, &prob),
          "XGBoosterPredictFromDMatrix");
    out.predict_cpu_seconds = core::bench::process_cpu_seconds() - c0;
    const std::size_t rows = x_test.size() / columns;
    if (dims != 2 || shape[0] != rows || shape[1] != static_cast<bst_ulong>(classes))
      throw core::Error("bench: XGBoost's predictions have an unexpected shape");
    out.predicted.resize(rows);
    for (std::size_t i = 0; i < rows; ++i)
      out.predicted[i] = static_cast<int>(std::max_element(prob + i * classes, prob + (i + 1) * classes) - (prob + i * classes));

    bst_ulong len = 0;
    char const* bytes = nullptr;
    check(XGBoosterSaveModelToBuffer(booster.h, R"({"format": "ubj"})", &len, &bytes), "XGBoosterSaveModelToBuffer");
    model.assign(bytes, bytes + len);
    out.model_bytes = len;
  }
  const std::size_t before = core::bench::heap_bytes();
  {
    Booster loaded(nullptr);
    check(XGBoosterLoadModelFromBuffer(loaded.h, model.data(), model.size()), "XGBoosterLoadModelFromBuffer");
    out.load_heap_bytes = static_cast<std::int64_t>(core::bench::heap_bytes()) - static_cast<std::int64_t>(before);
  }
  return out;
}

}  // namespace hf::train
