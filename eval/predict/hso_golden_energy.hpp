#pragma once
// HSO's golden energy (Tang et al. 2015, Eq. 1): the full hypothesis rendered by the Embree ray
// caster (labeling/hand_renderer.hpp) and compared with the observed hand, pixel by pixel,
//   E_golden = Σ_u min(|R(u) − D(u)|, τ),
// over the pixels of the observed silhouette's box and of the rendered hand's box; a pixel where
// only one of the rendered and the observed hand has depth pays τ (100 mm by default), so a
// hypothesis pays both for the hand it misses and for the hand it invents. It renders, so it lives
// here (the prediction layer may include labeling/), and models/hso/hso_search.hpp takes it as a
// GoldenEnergy callable. One GoldenEnergy per thread: the renderer keeps per-frame scratch.
#include "labeling/hand_renderer.hpp"
#include "models/hso/observed_frame.hpp"

#include <memory>

namespace hf::predict {

class HsoGoldenEnergy {
 public:
  HsoGoldenEnergy(std::shared_ptr<const hand::HandKinematics> kinematics, double truncation_mm);

  double operator()(const hso::ObservedFrame& frame, const hand::HandPose& pose);
  std::size_t renders() const { return renders_; }

 private:
  labeling::HandRenderer renderer_;
  double truncation_mm_;
  std::size_t renders_ = 0;
};

}  // namespace hf::predict
