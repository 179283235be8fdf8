#include "eval/gnuplot_plots.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "eval/evaluation_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <system_error>

namespace hf::eval {

namespace fs = std::filesystem;

namespace {
// Okabe-Ito colours: distinguishable with the common colour-vision deficiencies and in greyscale.
constexpr std::array<const char*, 8> kColours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                 "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr std::array<int, 8> kDashes = {1, 2, 4, 5, 1, 2, 4, 5};

std::string colour(std::size_t i) { return kColours[i % kColours.size()]; }

// Text for gnuplot inside single quotes (noenhanced is set on every label that carries a name).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A string field of a datablock: gnuplot reads double quotes there (single quotes are literal).
std::string data_label(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? '\'' : c;
  return out + "\"";
}

std::string pretty_joint(std::string s) {
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

std::string value(double v) { return std::isfinite(v) ? fmt::format("{:.6f}", v) : "?"; }

std::string common_header() {
  return "set datafile missing '?'\n"
         "set border 3 lw 1.2\nset tics nomirror out\nset grid ytics lc rgb '#d0d0d0' lw 1 dt 1\n"
         "set key noenhanced\n";
}

std::string success_plot(const EvalRun& run, const SuccessCurve MethodEvaluation::*curve, const std::string& ylabel) {
  std::string s = common_header();
  s += "$curves << EOD\n";
  const std::vector<double> t = run.config.thresholds.values_mm();
  for (std::size_t i = 0; i < t.size(); ++i) {
    s += fmt::format("{:g}", t[i]);
    for (const MethodEvaluation& m : run.methods) s += fmt::format(" {}", value((m.*curve).fraction[i]));
    s += "\n";
  }
  s += "EOD\n";
  s += fmt::format("set xlabel 'Distance threshold D (mm)'\nset ylabel '{}'\n", ylabel);
  s += fmt::format("set xrange [{:g}:{:g}]\nset yrange [0:1]\nset ytics 0.2\n", t.front(), t.back());
  s += "set grid xtics ytics\nset key bottom right box opaque samplen 2 spacing 1.1\n";
  s += "plot ";
  for (std::size_t k = 0; k < run.methods.size(); ++k) {
    const MethodEvaluation& m = run.methods[k];
    s += fmt::format("{}$curves using 1:{} with lines lw 4 dt {} lc rgb '{}' title {}", k ? ", \\\n     " : "", k + 2,
                     kDashes[k % kDashes.size()], colour(k),
                     quoted(fmt::format("{} (AUC {:.3f})", m.name, (m.*curve).area_under_curve)));
  }
  return s + "\n";
}

std::string per_joint_plot(const EvalRun& run) {
  std::string s = common_header();
  s += "$bars << EOD\n";
  const MethodEvaluation& first = run.methods.front();
  for (std::size_t j = 0; j <= first.joint_names.size(); ++j) {
    const bool mean_row = j == first.joint_names.size();
    s += data_label(mean_row ? std::string("mean") : pretty_joint(first.joint_names[j]));
    for (const MethodEvaluation& m : run.methods) {
      const ErrorStatistics& st = mean_row ? m.frame_mean_error : m.per_joint[j];
      s += fmt::format(" {}", st.count ? value(st.mean_mm) : std::string("?"));
    }
    s += "\n";
  }
  s += "EOD\n";
  s += "set style data histogram\nset style histogram cluster gap 1\nset style fill solid 0.85 border -1\n";
  s += "set boxwidth 0.9\nset xtics noenhanced rotate by -45 left scale 0 font ',20'\nset yrange [0:*]\n";
  s += "set ylabel 'Mean error (mm)'\nunset xlabel\n";
  s += "set key outside top center horizontal noautotitle samplen 1.5 width 1\n";
  // The overall mean group sits at the end, shaded so it reads as a summary, not a joint.
  const double n = static_cast<double>(first.joint_names.size());
  s += fmt::format("set xrange [-0.6:{:g}]\n", n + 0.6);
  s += fmt::format("set object 1 rect from {:g},graph 0 to {:g},graph 1 behind fc rgb '#e8e8e8' fs solid noborder\n",
                   n - 0.5, n + 0.5);
  s += "plot ";
  for (std::size_t k = 0; k < run.methods.size(); ++k)
    s += fmt::format("{}$bars using {}{} lc rgb '{}' title {}", k ? ", \\\n     " : "", k + 2, k ? "" : ":xtic(1)",
                     colour(k), quoted(run.methods[k].name));
  return s + "\n";
}

std::string per_frame_plot(const MethodEvaluation& m) {
  std::string s = common_header();
  s += "$frames << EOD\n";
  for (std::size_t f = 0; f < m.frame_mean_error_mm.size(); ++f)
    s += fmt::format("{} {} {}\n", m.frames.begin + f, value(m.frame_mean_error_mm[f]),
                     value(m.cumulative_mean_error_mm[f]));
  s += "EOD\n";
  // Sequence boundaries as dotted lines with the sequence name, as in per-sequence ICVL plots.
  int label = 1;
  for (std::size_t f = 0; f < m.sequences.size(); ++f) {
    if (f > 0 && m.sequences[f] == m.sequences[f - 1]) continue;
    const std::size_t x = m.frames.begin + f;
    if (f > 0)
      s += fmt::format("set arrow {} from {},graph 0 to {},graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'\n", label, x, x);
    s += fmt::format("set label {} {} at {},graph 0.95 offset 0.5,0 noenhanced\n", label,
                     quoted(m.sequences[f]), x);
    ++label;
  }
  s += fmt::format("set xrange [{}:{}]\nset yrange [0:*]\n", m.frames.begin, m.frames.end - 1);
  // Key above the plot and headroom above the highest frame, so that neither hides the sequence names.
  s += "set xlabel 'Frame'\nset ylabel 'Mean joint error (mm)'\nset key outside top center horizontal samplen 2\n";
  s += "set offsets 0, 0, graph 0.12, 0\n";
  s += fmt::format("plot $frames using 1:2 with lines lw 1 lc rgb '{}' title {}, \\\n"
                   "     $frames using 1:3 with lines lw 4 lc rgb '{}' title 'cumulative average'\n",
                   "#56B4E9", quoted(m.name + ", per frame"), "#D55E00");
  return s;
}

// SVG gets the PNG's size in pixels, so that both show the same proportions of text to plot.
std::string terminal(bool png, bool cairo, const PlotStyle& st) {
  if (!png)
    return fmt::format("set terminal svg size {},{} dynamic enhanced font '{},{:g}' linewidth 1 background '#ffffff'\n",
                       st.width_px, st.height_px, st.font, st.font_size_pt);
  if (cairo)
    return fmt::format("set terminal pngcairo size {},{} enhanced font '{},{:g}' linewidth 1 background '#ffffff'\n",
                       st.width_px, st.height_px, st.font, st.font_size_pt);
  return fmt::format("set terminal png size {},{} enhanced font '{},{:g}' linewidth 2\n", st.width_px, st.height_px,
                     st.font, st.font_size_pt);
}

// The figure drawn twice, PNG then SVG, into the given file names.
std::string script(const std::string& body, const std::string& png, const std::string& svg, bool cairo,
                   const PlotStyle& style) {
  return fmt::format("{}set output {}\n{}unset output\n{}set output {}\n{}unset output\n", terminal(true, cairo, style),
                     quoted(png), body, terminal(false, cairo, style), quoted(svg), body);
}

int run_gnuplot(const fs::path& script) {
  const std::string cmd = fmt::format("gnuplot {} 2>&1", quoted(script.string()));
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 512> buf{};
  std::string output;
  while (std::fgets(buf.data(), buf.size(), pipe)) output += buf.data();
  const int rc = pclose(pipe);
  if (rc != 0)
    throw core::Error(fmt::format("{}: gnuplot failed: {}", script.string(), output.substr(0, output.find('\n'))));
  return rc;
}

bool shell_succeeds(const std::string& cmd) { return std::system(cmd.c_str()) == 0; }
}  // namespace

bool gnuplot_available() { return shell_succeeds("gnuplot -e 'exit' >/dev/null 2>&1"); }

bool gnuplot_has_pngcairo() {
  return shell_succeeds("gnuplot -e 'set terminal' 2>&1 </dev/null | grep -q pngcairo");
}

std::vector<fs::path> write_plots(const EvalRun& run, const fs::path& dir, const PlotStyle& style) {
  if (run.methods.empty()) return {};
  if (!gnuplot_available())
    throw core::Error("gnuplot is not on PATH: install it (Debian: gnuplot-nox) or turn plots off (--no-plots)");
  const bool cairo = gnuplot_has_pngcairo();
  // A figure without one finite value (a method that predicts only fingertips has an infinite error
  // on every frame) is left out: gnuplot refuses an empty plot, and the report says why the joints failed.
  const auto finite = [](const std::vector<double>& v) { return std::any_of(v.begin(), v.end(), [](double e) { return std::isfinite(e); }); };
  bool any_joint_mean = false;
  for (const MethodEvaluation& m : run.methods)
    for (const ErrorStatistics& st : m.per_joint) any_joint_mean |= st.count > 0 && std::isfinite(st.mean_mm);
  std::vector<std::pair<std::string, std::string>> plots = {
      {"max_error_success",
       success_plot(run, &MethodEvaluation::max_error_success, "Fraction of frames with max error ≤ D")},
      {"mean_error_success",
       success_plot(run, &MethodEvaluation::mean_error_success, "Fraction of frames with mean error ≤ D")},
      {"joint_success", success_plot(run, &MethodEvaluation::joint_success, "Fraction of joints with error ≤ D")},
  };
  if (any_joint_mean) plots.insert(plots.begin(), {"per_joint_error", per_joint_plot(run)});
  for (const MethodEvaluation& m : run.methods)
    if (finite(m.frame_mean_error_mm))
      plots.emplace_back(fmt::format("per_frame_error_{}", file_name_part(m.name)), per_frame_plot(m));

  std::vector<fs::path> written;
  for (const auto& [name, body] : plots) {
    const fs::path png = dir / (name + ".png"), svg = dir / (name + ".svg"), gp = dir / (name + ".gp");
    // The kept script draws into the final names, relative to its folder.
    core::write_file_atomically(gp, script(body, name + ".png", name + ".svg", cairo, style));
    // The run draws into temporary names and renames, so that no half-drawn image is left.
    const fs::path png_tmp = png.string() + ".tmp", svg_tmp = svg.string() + ".tmp", run_gp = gp.string() + ".run";
    core::write_file_atomically(run_gp, script(body, png_tmp.string(), svg_tmp.string(), cairo, style));
    std::error_code ec;
    try {
      run_gnuplot(run_gp);
    } catch (...) {
      fs::remove(png_tmp, ec);
      fs::remove(svg_tmp, ec);
      fs::remove(run_gp, ec);
      throw;
    }
    fs::remove(run_gp, ec);
    fs::rename(png_tmp, png);
    fs::rename(svg_tmp, svg);
    written.push_back(png);
    written.push_back(svg);
  }
  return written;
}

}  // namespace hf::eval
