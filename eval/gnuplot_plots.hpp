#pragma once
// The figures of an evaluation, drawn by gnuplot (Debian gnuplot-nox) as PNG (pngcairo, else
// png) and SVG, sized and lettered to stay readable when shrunk to one paper column:
//   per_joint_error      bar chart of per-joint mean error per method, with an overall mean group
//   max_error_success    fraction of frames whose largest joint error is <= D (LRF worst case)
//   mean_error_success   fraction of frames whose mean joint error is <= D
//   joint_success        fraction of all joints whose error is <= D
//   per_frame_error_<m>  per-frame mean error with its cumulative moving average, sequences marked
// Each figure's gnuplot script is kept beside it as <name>.gp (data inline), so that it can be
// restyled and redrawn by hand: `cd DIR && gnuplot <name>.gp`.
#include "eval/eval_run.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hf::eval {

struct PlotStyle {
  // 1050 x 750 px with a 24 pt font: shrunk to a 3.3 in paper column the text is about 7.5 pt.
  int width_px = 1050;
  int height_px = 750;
  double font_size_pt = 24;
  std::string font = "DejaVu Sans";
};

// True when `gnuplot` runs from PATH.
bool gnuplot_available();
// Whether this gnuplot has the cairo PNG terminal (else plain png is used).
bool gnuplot_has_pngcairo();

// Writes every figure into `dir` (PNG and SVG each atomically, via a temporary name); returns the
// image paths. Throws hf::core::Error when gnuplot is missing or fails, naming the script.
std::vector<std::filesystem::path> write_plots(const EvalRun& run, const std::filesystem::path& dir,
                                               const PlotStyle& style = {});

}  // namespace hf::eval
