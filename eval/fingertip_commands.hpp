#pragma once
// hf-eval's subcommands for the AR-glasses estimator on CVAR folders:
//   fingertips  per-folder fingertip accuracy (visible tips within 15 mm, Hungarian one-to-one
//               matching) beside the paper's Table 1, with the stage that lost each missed tip and
//               the ceiling the annotations allow under the keypoint model
//   tip-stats   where the annotated tips sit relative to the depth image (the keypoint model's
//               measured defaults: depth behind the surface, inset from the finger's end)
#include <memory>

namespace CLI {
class App;
}

namespace hf::eval {

// Adds both subcommands to an app; run() runs the one that was parsed.
class FingertipCommands {
 public:
  explicit FingertipCommands(CLI::App& app);
  ~FingertipCommands();
  // false when neither subcommand was given.
  bool run() const;

 private:
  struct Options;
  std::unique_ptr<Options> options_;
  CLI::App* fingertips_ = nullptr;
  CLI::App* tip_stats_ = nullptr;
};

}  // namespace hf::eval
