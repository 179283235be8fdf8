#include "datasets/dataset_registry.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"

#include <fmt/format.h>

namespace hf::datasets {

namespace {

namespace fs = std::filesystem;

nlohmann::json camera_json(const Camera& c) {
  return {{"name", c.name}, {"fx_px", c.fx_px}, {"fy_px", c.fy_px}, {"cx_px", c.cx_px}, {"cy_px", c.cy_px},
          {"width_px", c.width_px}, {"height_px", c.height_px}, {"y_up", c.y_up}};
}

template <typename T>
void override_if(T& target, const T& value, bool set) {
  if (set) target = value;
}

// Each opener sets out.source and adds its effective settings and notes to `out` (whose config
// already names the dataset and root).
void open_icvl(std::string_view, const fs::path& root, const DatasetOptions& o, OpenedDataset& out) {
  IcvlOptions x = o.icvl;
  override_if(x.split, o.split, !o.split.empty());
  override_if(x.subset, o.subset, !o.subset.empty());
  x.labels_only = x.labels_only || o.labels_only;
  if (o.camera) x.camera = *o.camera;
  auto d = std::make_unique<IcvlDataset>(root, x);
  out.notes = d->notes();
  out.config.update({{"split", x.split}, {"subset", x.subset}, {"labels_only", x.labels_only},
                     {"skip_malformed_lines", x.skip_malformed_lines}, {"camera", camera_json(x.camera)}});
  out.source = std::move(d);
}

void open_nyu(std::string_view, const fs::path& root, const DatasetOptions& o, OpenedDataset& out) {
  NyuOptions x = o.nyu;
  override_if(x.split, o.split, !o.split.empty());
  override_if(x.subset, o.subset, !o.subset.empty());
  x.labels_only = x.labels_only || o.labels_only;
  if (o.camera) x.camera = *o.camera;
  auto d = std::make_unique<NyuDataset>(root, x);
  out.config.update({{"split", x.split}, {"subset", x.subset}, {"kinect", x.kinect}, {"joint_set", x.joint_set},
                     {"joint_source", x.joint_source}, {"max_label_disagreement_mm", x.max_label_disagreement_mm},
                     {"labels_only", x.labels_only}, {"camera", camera_json(x.camera)}});
  out.notes.push_back(fmt::format("{}: joint_xyz and joint_uvd agree within {:.3f} mm", d->labels().path().string(),
                                  d->label_disagreement_mm()));
  out.source = std::move(d);
}

void open_cvar(std::string_view, const fs::path& root, const DatasetOptions& o, OpenedDataset& out) {
  CvarOptions x = o.cvar;
  override_if(x.split, o.split, !o.split.empty());
  override_if(x.subset, o.subset, !o.subset.empty());
  override_if(x.folders, o.sequences, !o.sequences.empty());
  x.labels_only = x.labels_only || o.labels_only;
  if (o.camera) x.camera = *o.camera;
  auto d = std::make_unique<CvarDataset>(root, x);
  out.config.update({{"split", x.split}, {"fold", x.fold}, {"fold_count", x.fold_count}, {"subset", x.subset},
                     {"folders", d->folders()}, {"labels_only", x.labels_only}, {"camera", camera_json(x.camera)}});
  out.source = std::move(d);
}

void open_dexter1(std::string_view, const fs::path& root, const DatasetOptions& o, OpenedDataset& out) {
  Dexter1Options x = o.dexter1;
  if (!o.split.empty()) throw core::Error(fmt::format("Dexter1 has no splits (asked for '{}'); select sequences instead", o.split));
  override_if(x.sequences, o.sequences, !o.sequences.empty());
  x.labels_only = x.labels_only || o.labels_only;
  if (o.camera) x.camera = *o.camera;
  auto d = std::make_unique<Dexter1Dataset>(root, x);
  out.notes = d->notes();
  out.config.update({{"sequences", d->sequences()}, {"mirror_x", x.mirror_x}, {"background_mm", x.background_mm},
                     {"labels_only", d->labels_only()}, {"camera", camera_json(x.camera)}});
  out.source = std::move(d);
}

void open_image_sequence(std::string_view name, const fs::path& root, const DatasetOptions& o, OpenedDataset& out) {
  ImageSequenceOptions x = o.image_sequence;
  if (!o.split.empty())
    throw core::Error(fmt::format("{} has no named splits (asked for '{}'); select sequences instead", name, o.split));
  if (o.labels_only) throw core::Error(fmt::format("{}: labels-only reading is not supported (the frames are the images)", name));
  override_if(x.sequences, o.sequences, !o.sequences.empty());
  if (o.camera) x.camera = *o.camera;
  auto d = std::make_unique<ImageSequenceDataset>(root, x);
  nlohmann::json colours = nlohmann::json::array();
  for (const LabelColour& c : x.label_colours) colours.push_back({c.r, c.g, c.b, c.part});
  out.config.update({{"name", x.name}, {"sequences", d->sequences()}, {"depth_pattern", x.depth_pattern},
                     {"labels_pattern", x.labels_pattern}, {"labels_required", x.labels_required},
                     {"depth_scale_mm", x.depth_scale_mm}, {"invalid_raw", x.invalid_raw}, {"max_valid_mm", x.max_valid_mm},
                     {"joints_file", x.joints_file}, {"joint_layout", x.joint_layout}, {"joints_uvd", x.joints_uvd},
                     {"label_colours", colours}, {"unmapped_colour_part", x.unmapped_colour_part},
                     {"camera", camera_json(x.camera)}, {"verified", false}});
  out.source = std::move(d);
}

void open_pack(std::string_view, const fs::path& root, const DatasetOptions& o, OpenedDataset& out) {
  if (fs::is_directory(root))
    throw core::Error(fmt::format("{}: a folder, where a dataset pack (an .h5 file of hf-data convert or hf-label synth) is read",
                                  root.string()));
  if (!o.split.empty() || !o.subset.empty() || !o.sequences.empty() || o.camera)
    throw core::Error(fmt::format("{}: a pack is read whole (no split, subset, sequences or camera override)", root.string()));
  out.source = std::make_unique<DatasetPack>(root);
}

struct DatasetRow {
  DatasetEntry entry;
  void (*open)(std::string_view name, const fs::path& root, const DatasetOptions& options, OpenedDataset& out);
};

// Cameras are the loaders' defaults, so that this table and an opened dataset agree.
const std::vector<DatasetRow>& dataset_rows() {
  static const std::vector<DatasetRow> rows = {
      {{"icvl", IcvlOptions{}.camera, "icvl"}, open_icvl},
      {{"nyu", NyuOptions{}.camera, "nyu14"}, open_nyu},
      {{"dexter1", Dexter1Options{}.camera, "dexter1"}, open_dexter1},
      {{"cvar", CvarOptions{}.camera, "cvar"}, open_cvar},
      {{"mshd", mshd_preset().camera, "mshd"}, open_image_sequence},
      {{"image-sequence", mshd_preset().camera, ""}, open_image_sequence},
      {{"pack", std::nullopt, ""}, open_pack},
      // The synthetic protocol: held-out frames of `hf-label synth` (a pack; its camera is in the
      // file), scored on all 21 canonical joints. For a benchmark's joint set on synthetic frames
      // give that benchmark instead (--dataset icvl --gt synth_test.h5 scores ICVL's 16).
      {{"synthetic", std::nullopt, "canonical"}, open_pack},
  };
  return rows;
}

const DatasetRow& dataset_row(std::string_view name) {
  for (const DatasetRow& row : dataset_rows())
    if (row.entry.name == name) return row;
  throw core::Error(fmt::format("unknown dataset '{}' (known: {})", name, fmt::join(dataset_names(), ", ")));
}

}  // namespace

std::vector<std::string> dataset_names() {
  std::vector<std::string> names;
  for (const DatasetRow& row : dataset_rows()) names.push_back(row.entry.name);
  return names;
}

const DatasetEntry& dataset_entry(std::string_view name) { return dataset_row(name).entry; }

OpenedDataset open_dataset(std::string_view name, const std::filesystem::path& root, const DatasetOptions& o) {
  const DatasetRow& row = dataset_row(name);
  OpenedDataset out;
  out.config = {{"dataset", name}, {"root", root.string()}};
  row.open(name, root, o, out);
  return out;
}

}  // namespace hf::datasets
