#include "datasets/dataset_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"

#include <fmt/format.h>

namespace hf {

namespace {

nlohmann::json camera_json(const Camera& c) {
  return {{"name", c.name}, {"fx_px", c.fx_px}, {"fy_px", c.fy_px}, {"cx_px", c.cx_px}, {"cy_px", c.cy_px},
          {"width_px", c.width_px}, {"height_px", c.height_px}, {"y_up", c.y_up}};
}

template <typename T>
void override_if(T& target, const T& value, bool set) {
  if (set) target = value;
}

}  // namespace

std::vector<std::string> dataset_names() { return {"icvl", "nyu", "dexter1", "cvar", "mshd", "image-sequence", "pack"}; }

OpenedDataset open_dataset(std::string_view name, const std::filesystem::path& root, const DatasetOptions& o) {
  OpenedDataset out;
  out.config = {{"dataset", name}, {"root", root.string()}};
  const bool has_split = !o.split.empty(), has_subset = !o.subset.empty(), has_seqs = !o.sequences.empty();
  if (name == "icvl") {
    IcvlOptions x = o.icvl;
    override_if(x.split, o.split, has_split);
    override_if(x.subset, o.subset, has_subset);
    x.labels_only = x.labels_only || o.labels_only;
    if (o.camera) x.camera = *o.camera;
    auto d = std::make_unique<IcvlDataset>(root, x);
    out.notes = d->notes();
    out.config.update({{"split", x.split}, {"subset", x.subset}, {"labels_only", x.labels_only},
                       {"skip_malformed_lines", x.skip_malformed_lines}, {"camera", camera_json(x.camera)}});
    out.source = std::move(d);
  } else if (name == "nyu") {
    NyuOptions x = o.nyu;
    override_if(x.split, o.split, has_split);
    override_if(x.subset, o.subset, has_subset);
    x.labels_only = x.labels_only || o.labels_only;
    if (o.camera) x.camera = *o.camera;
    auto d = std::make_unique<NyuDataset>(root, x);
    out.config.update({{"split", x.split}, {"subset", x.subset}, {"kinect", x.kinect}, {"joint_set", x.joint_set},
                       {"joint_source", x.joint_source}, {"max_label_disagreement_mm", x.max_label_disagreement_mm},
                       {"labels_only", x.labels_only}, {"camera", camera_json(x.camera)}});
    out.notes.push_back(fmt::format("{}: joint_xyz and joint_uvd agree within {:.3f} mm", d->labels().path().string(),
                                    d->label_disagreement_mm()));
    out.source = std::move(d);
  } else if (name == "cvar") {
    CvarOptions x = o.cvar;
    override_if(x.split, o.split, has_split);
    override_if(x.subset, o.subset, has_subset);
    override_if(x.folders, o.sequences, has_seqs);
    x.labels_only = x.labels_only || o.labels_only;
    if (o.camera) x.camera = *o.camera;
    auto d = std::make_unique<CvarDataset>(root, x);
    out.config.update({{"split", x.split}, {"fold", x.fold}, {"fold_count", x.fold_count}, {"subset", x.subset},
                       {"folders", d->folders()}, {"labels_only", x.labels_only}, {"camera", camera_json(x.camera)}});
    out.source = std::move(d);
  } else if (name == "dexter1") {
    Dexter1Options x = o.dexter1;
    if (has_split) throw Error(fmt::format("Dexter1 has no splits (asked for '{}'); select sequences instead", o.split));
    override_if(x.sequences, o.sequences, has_seqs);
    x.labels_only = x.labels_only || o.labels_only;
    if (o.camera) x.camera = *o.camera;
    auto d = std::make_unique<Dexter1Dataset>(root, x);
    out.notes = d->notes();
    out.config.update({{"sequences", d->sequences()}, {"mirror_x", x.mirror_x}, {"background_mm", x.background_mm},
                       {"labels_only", d->labels_only()}, {"camera", camera_json(x.camera)}});
    out.source = std::move(d);
  } else if (name == "mshd" || name == "image-sequence") {
    ImageSequenceOptions x = o.image_sequence;
    if (has_split) throw Error(fmt::format("{} has no named splits (asked for '{}'); select sequences instead", name, o.split));
    if (o.labels_only) throw Error(fmt::format("{}: labels-only reading is not supported (the frames are the images)", name));
    override_if(x.sequences, o.sequences, has_seqs);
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
  } else if (name == "pack") {
    if (has_split || has_subset || has_seqs || o.camera)
      throw Error(fmt::format("{}: a pack is read whole (no split, subset, sequences or camera override)", root.string()));
    out.source = std::make_unique<DatasetPack>(root);
  } else {
    throw Error(fmt::format("unknown dataset '{}' (known: icvl, nyu, dexter1, cvar, mshd, image-sequence, pack)", name));
  }
  return out;
}

JointPositions canonical_joints(const Frame& frame) {
  if (!frame.layout) throw Error(fmt::format("frame '{}' has no joint layout", frame.id));
  return benchmark_joints(frame.layout->name()).to_canonical.apply(frame.joints);
}

}  // namespace hf
