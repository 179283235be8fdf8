#include "eval/predict/prediction_summary.hpp"

#include "datasets/hand_parts.hpp"

#include <fmt/format.h>
#include <string_view>

namespace hf::predict {

namespace {
double per_second(std::size_t frames, double seconds) { return seconds > 0 ? frames / seconds : 0.0; }
}  // namespace

nlohmann::json PredictionSummary::to_json() const {
  nlohmann::json j;
  j["method"] = method;
  j["frames"] = frames;
  j["seconds"] = seconds;
  j["frames_per_second"] = per_second(frames, seconds);
  j["joint_layout"] = joint_layout;
  j["config"] = config;
  for (const auto& [name, total] : figures) j[name] = total;
  if (part_classes == 0) return j;
  j["classified_pixels"] = classified_pixels;
  j["scored_against_pack_labels"] = scored;
  if (scored) {
    j["segmentation"] = {{"recall", segmentation.recall()},
                         {"precision", segmentation.precision()},
                         {"kept_pixels", segmentation.kept},
                         {"hand_pixels", segmentation.hand},
                         {"kept_hand_pixels", segmentation.kept_hand}};
    j["per_pixel"] = confusion.to_json();
    if (filtered) j["per_pixel_before_filter"] = before_filter.to_json();
  }
  return j;
}

std::string PredictionSummary::table() const {
  std::string o = fmt::format("{}: {} frames in {:.1f} s ({:.1f} frames per second); joints in layout '{}'\n", method,
                              frames, seconds, per_second(frames, seconds), joint_layout);
  const auto figure = [&](std::string_view name, std::uint64_t total) {
    o += fmt::format("  {:<28} {:>12} ({:.2f} per frame)\n", name, total, frames ? double(total) / frames : 0.0);
  };
  for (const auto& [name, total] : figures) figure(name, total);
  if (part_classes == 0) return o;
  figure("classified_pixels", classified_pixels);
  if (!scored) return o + "no part labels in the data: per-pixel accuracy not scored\n";
  o += fmt::format("  segmentation: {:.1f}% of the data's {} hand pixels kept, {:.1f}% of the {} kept are hand\n",
                   100 * segmentation.recall(), segmentation.hand, 100 * segmentation.precision(), segmentation.kept);
  o += "  accuracy: over the classified pixels that carry a part label in the data\n";
  if (filtered) o += "the 'unfiltered' column: the labels before the family's filter of them\n";
  o += fmt::format("\n  {:<12} {:>10} {:>10}{}\n", "part", "pixels", "accuracy",
                   filtered ? fmt::format(" {:>10}", "unfiltered") : "");
  auto row = [&](std::string_view name, const std::string& count, double a, double b) {
    o += fmt::format("  {:<12} {:>10} {:>9.1f}%{}\n", name, count, 100 * a, filtered ? fmt::format(" {:>9.1f}%", 100 * b) : "");
  };
  for (int c = 0; c < confusion.class_count(); ++c) {
    if (!confusion.truth_total(c)) continue;
    row(datasets::part_name(static_cast<std::uint8_t>(c)), std::to_string(confusion.truth_total(c)), confusion.class_accuracy(c),
        before_filter.class_accuracy(c));
  }
  row("mean (class)", "", confusion.mean_class_accuracy(), before_filter.mean_class_accuracy());
  row("all pixels", std::to_string(confusion.total()), confusion.pixel_accuracy(), before_filter.pixel_accuracy());
  o += "\n  confusion (rows: truth, columns: predicted, % of the row)\n  " + fmt::format("{:<10}", "");
  for (int p = 0; p < confusion.class_count(); ++p) o += fmt::format("{:>5}", p);
  o += "\n";
  for (int c = 0; c < confusion.class_count(); ++c) {
    const auto t = confusion.truth_total(c);
    if (!t) continue;
    o += fmt::format("  {:<10}", datasets::part_name(static_cast<std::uint8_t>(c)));
    for (int p = 0; p < confusion.class_count(); ++p)
      o += fmt::format("{:>5.0f}", 100.0 * static_cast<double>(confusion.count(c, p)) / static_cast<double>(t));
    o += "\n";
  }
  return o;
}

}  // namespace hf::predict
