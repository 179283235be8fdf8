#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"

#include <array>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <mutex>

namespace hf::datasets {

namespace {
using Terms = JointMapping::Terms;
using namespace canonical;

constexpr std::array<const char*, 5> kFingers = {"thumb", "index", "middle", "ring", "pinky"};
constexpr std::array<const char*, 4> kLevels = {"mcp", "pip", "dip", "tip"};

Terms copy(int i) { return {{i, 1.0}}; }
// Eq. in the header: palm = 0.5 wrist + 0.125 sum(finger MCPs).
Terms palm_terms() {
  return {{kWrist, 0.5}, {kIndexMcp, 0.125}, {kMiddleMcp, 0.125}, {kRingMcp, 0.125}, {kPinkyMcp, 0.125}};
}

JointLayout make_canonical() {
  std::vector<std::string> names = {"wrist"};
  std::vector<int> parents = {-1};
  for (int f = 0; f < kFingerCount; ++f)
    for (int l = 0; l < 4; ++l) {
      names.push_back(fmt::format("{}_{}", kFingers[f], kLevels[l]));
      parents.push_back(l == 0 ? kWrist : finger_joint(f, l - 1));
    }
  return {"canonical", names, parents};
}

BenchmarkJoints make_identity_like(const std::string& name, const std::vector<int>& canon_of) {
  // canon_of[b] = canonical index of benchmark joint b (a permutation).
  const JointLayout& c = canonical_layout();
  std::vector<std::string> names;
  std::vector<int> inverse(kCount, -1);
  for (std::size_t b = 0; b < canon_of.size(); ++b) {
    names.push_back(c.joint_name(canon_of[b]));
    inverse[canon_of[b]] = static_cast<int>(b);
  }
  std::vector<int> parents;
  for (std::size_t b = 0; b < canon_of.size(); ++b) {
    const int cp = c.parent(canon_of[b]);
    parents.push_back(cp < 0 ? -1 : inverse[cp]);
  }
  std::vector<Terms> to(kCount), from(canon_of.size());
  for (std::size_t b = 0; b < canon_of.size(); ++b) {
    to[canon_of[b]] = copy(static_cast<int>(b));
    from[b] = copy(canon_of[b]);
  }
  std::vector<int> tips;
  for (int f = 0; f < kFingerCount; ++f) tips.push_back(inverse[fingertip(f)]);
  return {JointLayout(name, names, parents), JointMapping(name, "canonical", static_cast<int>(canon_of.size()), to),
          JointMapping("canonical", name, kCount, from), tips};
}

BenchmarkJoints make_cvar() {
  // MSRA order: wrist; index, middle, ring, pinky (MCP..tip each); thumb MCP..tip.
  std::vector<int> canon_of = {kWrist};
  for (int f : {1, 2, 3, 4, 0})
    for (int l = 0; l < 4; ++l) canon_of.push_back(finger_joint(f, l));
  return make_identity_like("cvar", canon_of);
}

BenchmarkJoints make_mshd() {
  // Unverified: no MSHD joint file is public; the preset assumes the canonical order.
  std::vector<int> canon_of;
  for (int i = 0; i < kCount; ++i) canon_of.push_back(i);
  return make_identity_like("mshd", canon_of);
}

BenchmarkJoints make_icvl() {
  // Palm, then root/mid/tip for thumb, index, middle, ring, pinky.
  std::vector<std::string> names = {"palm"};
  std::vector<int> parents = {-1};
  std::vector<Terms> from = {palm_terms()};
  std::vector<int> tips;
  for (int f = 0; f < kFingerCount; ++f) {
    const std::array<int, 3> canon = f == 0 ? std::array{finger_joint(0, 1), finger_joint(0, 2), fingertip(0)}
                                            : std::array{finger_joint(f, 0), finger_joint(f, 1), fingertip(f)};
    const std::array<const char*, 3> level = {"root", "mid", "tip"};
    for (int l = 0; l < 3; ++l) {
      names.push_back(fmt::format("{}_{}", kFingers[f], level[l]));
      parents.push_back(l == 0 ? 0 : static_cast<int>(names.size()) - 2);
      from.push_back(copy(canon[l]));
    }
    tips.push_back(static_cast<int>(names.size()) - 1);
  }
  std::vector<Terms> to(kCount);
  for (int b = 1; b < 16; ++b) to[from[b][0].first] = copy(b);
  // wrist = 2 palm - 0.25 sum(finger MCPs): the exact inverse of the palm definition.
  to[kWrist] = {{0, 2.0}, {4, -0.25}, {7, -0.25}, {10, -0.25}, {13, -0.25}};
  return {JointLayout("icvl", names, parents), JointMapping("icvl", "canonical", 16, to),
          JointMapping("canonical", "icvl", kCount, from), tips};
}

BenchmarkJoints make_nyu() {
  std::vector<std::string> names;
  std::vector<int> parents;
  std::vector<Terms> from;
  // F1 pinky, F2 ring, F3 middle, F4 index, then the thumb (TH).
  const std::array<int, 5> finger_of = {4, 3, 2, 1, 0};
  const std::array<const char*, 5> prefix = {"F1", "F2", "F3", "F4", "TH"};
  for (int k = 0; k < 5; ++k) {
    const int f = finger_of[k];
    const int base = static_cast<int>(names.size());
    // KNU3_A tip, KNU3_B DIP, KNU2_A DIP, KNU2_B PIP, KNU1_A PIP, KNU1_B MCP (chain tip -> root).
    const std::array<int, 6> canon = {fingertip(f), finger_joint(f, 2), finger_joint(f, 2),
                                      finger_joint(f, 1), finger_joint(f, 1), finger_joint(f, 0)};
    const std::array<const char*, 6> suffix = {"KNU3_A", "KNU3_B", "KNU2_A", "KNU2_B", "KNU1_A", "KNU1_B"};
    for (int s = 0; s < 6; ++s) {
      names.push_back(fmt::format("{}_{}", prefix[k], suffix[s]));
      from.push_back(copy(canon[s]));
      // Tip-first storage: each joint's parent is the next one down the chain, KNU1_B's is PALM_3.
      parents.push_back(s < 5 ? base + s + 1 : 32);
    }
  }
  for (int p = 1; p <= 6; ++p) names.push_back(fmt::format("PALM_{}", p));
  from.push_back({{kWrist, 1.0}, {kPinkyMcp, 0.5}, {kIndexMcp, -0.5}});  // PALM_1
  from.push_back({{kWrist, 1.0}, {kPinkyMcp, -0.5}, {kIndexMcp, 0.5}});  // PALM_2
  from.push_back(palm_terms());                                            // PALM_3
  from.push_back({});
  from.push_back({});
  from.push_back({});
  parents.insert(parents.end(), {32, 32, -1, 32, 32, 32});
  std::vector<Terms> to(kCount);
  for (int b = 0; b < 30; ++b) {
    const int c = from[b][0].first;
    if (to[c].empty()) to[c] = copy(b);
  }
  to[kWrist] = {{30, 0.5}, {31, 0.5}};
  const std::vector<int> tips = {24, 18, 12, 6, 0};
  return {JointLayout("nyu", names, parents), JointMapping("nyu", "canonical", 36, to),
          JointMapping("canonical", "nyu", kCount, from), tips};
}

BenchmarkJoints make_nyu14() {
  const BenchmarkJoints& nyu = benchmark_joints("nyu");
  const std::vector<int>& sel = nyu_evaluation_joints();
  std::vector<std::string> names;
  std::vector<Terms> pick;
  std::vector<int> inverse(36, -1);
  for (std::size_t i = 0; i < sel.size(); ++i) {
    names.push_back(nyu.layout.joint_name(sel[i]));
    pick.push_back(copy(sel[i]));
    inverse[sel[i]] = static_cast<int>(i);
  }
  const JointMapping nyu_to_14("nyu", "nyu14", 36, pick);
  // nyu14 -> nyu: the 14 selected joints are copied; the rest are unknown.
  std::vector<Terms> spread(36);
  for (int j = 0; j < 36; ++j)
    if (inverse[j] >= 0) spread[j] = copy(inverse[j]);
  const JointMapping to_nyu("nyu14", "nyu", 14, spread);
  std::vector<int> tips;
  for (int t : nyu.fingertips) tips.push_back(inverse[t]);
  // Each kept joint hangs from its nearest kept ancestor.
  std::vector<int> parents;
  for (int j : sel) {
    int p = nyu.layout.parent(j);
    while (p >= 0 && inverse[p] < 0) p = nyu.layout.parent(p);
    parents.push_back(p < 0 ? -1 : inverse[p]);
  }
  return {JointLayout("nyu14", names, parents), to_nyu.then(nyu.to_canonical),
          nyu.from_canonical.then(nyu_to_14), tips};
}

BenchmarkJoints make_dexter1() {
  const std::vector<std::string> names = {"thumb_tip", "index_tip", "middle_tip", "ring_tip", "pinky_tip", "palm"};
  std::vector<Terms> from, to(kCount);
  for (int f = 0; f < kFingerCount; ++f) {
    from.push_back(copy(fingertip(f)));
    to[fingertip(f)] = copy(f);
  }
  from.push_back(palm_terms());
  return {JointLayout("dexter1", names, {-1, -1, -1, -1, -1, -1}), JointMapping("dexter1", "canonical", 6, to),
          JointMapping("canonical", "dexter1", kCount, from), {0, 1, 2, 3, 4}};
}

BenchmarkJoints make_canonical_set() {
  std::vector<int> canon_of;
  for (int i = 0; i < kCount; ++i) canon_of.push_back(i);
  BenchmarkJoints b = make_identity_like("canonical", canon_of);
  b.layout = canonical_layout();
  return b;
}
}  // namespace

const JointLayout& canonical_layout() {
  static const JointLayout layout = make_canonical();
  return layout;
}

const std::vector<int>& nyu_evaluation_joints() {
  static const std::vector<int> idx = {0, 3, 6, 9, 12, 15, 18, 21, 24, 25, 27, 30, 31, 32};
  return idx;
}

std::vector<std::string> benchmark_joint_set_names() {
  return {"canonical", "icvl", "nyu", "nyu14", "dexter1", "cvar", "mshd"};
}

const BenchmarkJoints& benchmark_joints(std::string_view name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<BenchmarkJoints>, std::less<>> cache;
  {
    std::lock_guard lock(mutex);
    if (auto it = cache.find(name); it != cache.end()) return *it->second;
  }
  BenchmarkJoints b;
  if (name == "canonical") b = make_canonical_set();
  else if (name == "icvl") b = make_icvl();
  else if (name == "nyu") b = make_nyu();
  else if (name == "nyu14") b = make_nyu14();
  else if (name == "dexter1") b = make_dexter1();
  else if (name == "cvar" || name == "msra") b = make_cvar();
  else if (name == "mshd") b = make_mshd();
  else
    throw core::Error(fmt::format("unknown joint set '{}' (known: canonical, icvl, nyu, nyu14, dexter1, cvar, mshd)", name));
  std::lock_guard lock(mutex);
  auto [it, inserted] = cache.emplace(std::string(name), std::make_unique<BenchmarkJoints>(std::move(b)));
  return *it->second;
}

JointMapping map_between(std::string_view from, std::string_view to) {
  return benchmark_joints(from).to_canonical.then(benchmark_joints(to).from_canonical);
}

JointPositions canonical_joints(const Frame& frame) {
  if (!frame.layout) throw core::Error(fmt::format("frame '{}' has no joint layout", frame.id));
  return benchmark_joints(frame.layout->name()).to_canonical.apply(frame.joints);
}

}  // namespace hf::datasets
