#include "models/runtime/export/hand_part_forest_export.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/runtime/export/little_endian_writer.hpp"
#include "models/runtime/export/model_file_camera.hpp"
#include "models/runtime/export/runtime_file.hpp"

#include <fmt/format.h>
#include <map>

namespace hf::runtime {

namespace {
std::string settings_section(const forest::HandPartForest& f, const forest::LabellingSettings& l, const forest::MeanShiftSettings& m) {
  LittleEndianWriter w;
  w.u32(static_cast<std::uint32_t>(f.class_count()));
  w.u32(static_cast<std::uint32_t>(f.trees.size()));
  w.u32(static_cast<std::uint32_t>(f.settings.background_depth_mm));
  w.u32(static_cast<std::uint32_t>(m.seeds));
  w.u32(static_cast<std::uint32_t>(m.max_iterations));
  w.u32(0);
  w.f64(l.segmentation.strategy == segmentation::HandRegionStrategy::kJointRadius ? l.segmentation.radius_mm : 0.0);
  w.f64(l.filter.radius_mm);
  w.f64(l.filter.depth_gate_mm);
  w.f64(m.bandwidth_mm);
  w.f64(m.min_probability);
  w.f64(m.tolerance_mm);
  return w.take();
}

std::string trees_section(const forest::HandPartForest& f) {
  LittleEndianWriter w;
  std::uint32_t node_begin = 0;
  for (std::size_t t = 0; t < f.trees.size(); ++t) {
    const auto& tree = f.trees[t];
    w.i32(tree.root);
    w.u32(node_begin);
    w.u32(static_cast<std::uint32_t>(tree.split_count()));
    w.u32(static_cast<std::uint32_t>(f.leaf_offset[t]));
    w.u32(static_cast<std::uint32_t>(tree.leaf_count));
    node_begin += static_cast<std::uint32_t>(tree.split_count());
  }
  for (const auto& tree : f.trees)
    for (const auto& n : tree.nodes) {
      w.f32(n.feature.u_dx_px_m), w.f32(n.feature.u_dy_px_m), w.f32(n.feature.v_dx_px_m), w.f32(n.feature.v_dy_px_m);
      w.f32(n.threshold);
      w.i32(n.child[0]), w.i32(n.child[1]);
    }
  return w.take();
}

// The leaf rows sparse: the classes with P > 0 in ascending order, identical rows sharing one span
// (leaf_posterior_table.hpp; adding the left-out zeros would not change any sum).
std::string leaves_section(const forest::HandPartForest& f) {
  const std::vector<float> dense = f.dense_leaf_posterior();
  const std::size_t C = static_cast<std::size_t>(f.class_count()), L = dense.size() / C;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> span(L);
  std::vector<float> probability;
  std::vector<std::uint8_t> cls;
  std::map<std::vector<std::pair<std::uint8_t, float>>, std::uint32_t> seen;
  for (std::size_t l = 0; l < L; ++l) {
    std::vector<std::pair<std::uint8_t, float>> row;
    for (std::size_t c = 0; c < C; ++c)
      if (dense[l * C + c] != 0.0f) row.emplace_back(static_cast<std::uint8_t>(c), dense[l * C + c]);
    const auto [it, fresh] = seen.try_emplace(row, static_cast<std::uint32_t>(probability.size()));
    if (fresh)
      for (const auto& [c, p] : row) cls.push_back(c), probability.push_back(p);
    span[l] = {it->second, static_cast<std::uint32_t>(row.size())};
  }
  LittleEndianWriter w;
  w.u32(static_cast<std::uint32_t>(L));
  w.u32(static_cast<std::uint32_t>(probability.size()));
  for (const auto& [first, count] : span) w.u32(first), w.u32(count);
  for (float p : probability) w.f32(p);
  for (std::uint8_t c : cls) w.u8(c);
  return w.take();
}

std::string joint_regressor_section(const forest::PartJointRegressor& r) {
  LittleEndianWriter w;
  w.u32(static_cast<std::uint32_t>(forest::PartJointRegressor::kJoints));
  w.u32(0);
  for (int j = 0; j < forest::PartJointRegressor::kJoints; ++j) w.i32(r.part_a[j]), w.i32(r.part_b[j]), w.f64(r.t[j]), w.f64(r.zeta_mm[j]);
  return w.take();
}

nlohmann::json camera_json(const std::optional<datasets::Camera>& c) {
  if (!c) return nullptr;
  return {{"name", c->name}, {"fx_px", c->fx_px}, {"fy_px", c->fy_px}, {"cx_px", c->cx_px}, {"cy_px", c->cy_px},
          {"width_px", c->width_px}, {"height_px", c->height_px}, {"y_up", c->y_up}};
}
}  // namespace

forest::LabellingSettings effective_labelling(const forest::HandPartForest& forest, const ForestExportSettings& settings) {
  forest::LabellingSettings l;
  // The runtime knows two crops: every valid pixel (radius 0) and the radius around a given hand centre
  // (hf-predict's joint-radius, the centre there being the annotated joints'); the component
  // strategies of models/segmentation are not exported.
  const double radius = settings.segment_radius_mm.value_or(forest.settings.segment_radius_mm);
  if (radius > 0) {
    l.segmentation.strategy = segmentation::HandRegionStrategy::kJointRadius;
    l.segmentation.radius_mm = radius;
  }
  l.filter = forest.settings.posterior_filter();
  if (settings.filter_radius_mm) l.filter.radius_mm = *settings.filter_radius_mm;
  if (settings.filter_depth_gate_mm) l.filter.depth_gate_mm = *settings.filter_depth_gate_mm;
  return l;
}

std::string hand_part_forest_runtime_bytes(const forest::HandPartForest& forest, const forest::LabellingSettings& labelling,
                                           const forest::MeanShiftSettings& mean_shift,
                                           const std::optional<datasets::Camera>& training_camera,
                                           const std::string& provenance_json) {
  if (labelling.max_pixels != 0) throw core::Error("runtime export: the runtime labels every hand pixel (max_pixels must be 0)");
  std::optional<RuntimeTrainingCamera> camera;
  if (training_camera)
    camera = RuntimeTrainingCamera{training_camera->fx_px, training_camera->fy_px, training_camera->cx_px, training_camera->cy_px,
                                   static_cast<std::uint32_t>(training_camera->width_px),
                                   static_cast<std::uint32_t>(training_camera->height_px), training_camera->y_up};
  return assemble_runtime_file(hfrt::kHandPartForestKind, camera, provenance_json,
                               {{hfrt::Section::kForestSettings, settings_section(forest, labelling, mean_shift)},
                                {hfrt::Section::kTrees, trees_section(forest)},
                                {hfrt::Section::kLeaves, leaves_section(forest)},
                                {hfrt::Section::kJointRegressor, joint_regressor_section(forest.joints)}});
}

void export_hand_part_forest(const std::filesystem::path& model, const std::filesystem::path& out,
                             const ForestExportSettings& settings, const core::Provenance& provenance) {
  if (std::filesystem::exists(out) && std::filesystem::equivalent(model, out))
    throw core::Error(fmt::format("hf-export: --out {} is the model file itself", out.string()));
  const forest::HandPartForest forest = forest::load_hand_part_forest(model);
  const forest::LabellingSettings labelling = effective_labelling(forest, settings);
  const std::optional<datasets::Camera> camera = model_training_camera(model);
  const nlohmann::json p = {
      {"export", provenance.to_json()},
      {"model",
       {{"kind", forest::kHandPartForestKind}, {"format_version", model_format_version(model)},
        {"provenance", forest.provenance.to_json()}, {"training_data", forest.training_data}}},
      {"training_camera", camera_json(camera)},
      {"labelling",
       {{"segment_radius_mm",
         labelling.segmentation.strategy == segmentation::HandRegionStrategy::kJointRadius ? labelling.segmentation.radius_mm : 0.0},
        {"posterior_filter", {{"radius_mm", labelling.filter.radius_mm}, {"depth_gate_mm", labelling.filter.depth_gate_mm}}},
        {"mean_shift",
         {{"bandwidth_mm", settings.mean_shift.bandwidth_mm}, {"min_probability", settings.mean_shift.min_probability},
          {"seeds", settings.mean_shift.seeds}, {"max_iterations", settings.mean_shift.max_iterations},
          {"tolerance_mm", settings.mean_shift.tolerance_mm}}}}}};
  core::write_file_atomically(out, hand_part_forest_runtime_bytes(forest, labelling, settings.mean_shift, camera, p.dump()));
}

}  // namespace hf::runtime
