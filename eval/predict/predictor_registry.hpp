#pragma once
// The model families hf-predict can run, keyed by the `kind` of their model files
// (models/model_file.hpp). A family plugs in with ONE file, eval/predict/<family>_predictor.cpp,
// which defines its Predictor and its PredictorFactory and registers itself at namespace scope:
//
//   const bool kRegistered = register_predictor_family({kind, untrained_method, title, make_factory});
//
// and is listed in hf_predict's sources. Self-registration needs the registering object file to be
// linked even though nothing refers to it: hf_predict is an OBJECT library, so every executable or
// test that links it gets all its object files (a static archive would let the linker drop them).
#include "eval/predict/predictor.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace hf::predict {

// A family's flags and how it makes its Predictor: hf-predict makes one factory per family, lets
// each add its flags, parses the command line, then asks the chosen family for the Predictor.
class PredictorFactory {
 public:
  virtual ~PredictorFactory() = default;
  // Adds the family's flags, each with its checked range, to `flags` (an option group of hf-predict).
  virtual void add_flags(CLI::App& flags) = 0;
  // `model`: a model file of the family's kind, or empty to run untrained (families with an
  // untrained method only). Throws hf::core::Error for a model it cannot read or settings that do not fit.
  virtual std::unique_ptr<Predictor> create(const std::filesystem::path& model) const = 0;
};

struct PredictorFamily {
  std::string kind;              // the model-file kind it runs, e.g. "hand-part-rdf"
  std::string untrained_method;  // `hf-predict --method NAME` runs it without a model file; "" = it needs one
  std::string title;             // heading of its flags in --help
  std::function<std::unique_ptr<PredictorFactory>()> make_factory;
};

// Called from a family's file during static initialisation. Throws hf::core::Error for a kind or an
// untrained method registered twice.
bool register_predictor_family(PredictorFamily family);

// Every registered family, ordered by kind (so listings do not depend on the link order).
const std::vector<PredictorFamily>& predictor_families();
// The family of the model file at `model`, by the kind its header states. Throws hf::core::Error naming the
// file for a file that is not a handforge model, or naming its kind and the known kinds.
const PredictorFamily& predictor_family_for_model(const std::filesystem::path& model);
// The family `hf-predict --method NAME` runs untrained. Throws hf::core::Error naming the known methods.
const PredictorFamily& predictor_family_for_method(std::string_view method);
std::vector<std::string> untrained_methods();

}  // namespace hf::predict
