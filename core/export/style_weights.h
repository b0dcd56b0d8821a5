#pragma once
// A style's reward weights as a game or a tool takes them (`styleirl-style-weights/1`,
// docs/formats.md): R(s, a) = w . Phi(s, a) (Lee & Popovic 2010, Eq. 5), with each feature's
// name, formula and range, the solver's tie-breaking priority (Section 4.3), the discount
// gamma, the scenario, and the environments and examples the weights were learned from.

#include <string>
#include <vector>

#include "core/scenario/environment.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl {

inline constexpr const char* kStyleWeightsFormat = "styleirl-style-weights/1";

struct StyleWeights {
  std::string style;
  ScenarioKind scenario = ScenarioKind::kMap;
  std::vector<FeatureInfo> features;
  std::vector<double> weights;        // one per feature
  std::vector<std::string> priority;  // every feature name once, highest priority first
  double gamma = 0.95;
  std::vector<std::string> environments, examples;
};

// The whole priority order: the given names first, then the other features in index order
// (SolveParams::feature_priority's rule). Fails naming an unknown or repeated name.
Result<std::vector<std::string>> full_priority(const std::vector<FeatureInfo>& features,
                                               const std::vector<std::string>& given);

std::string style_weights_to_json(const StyleWeights& s);
Status save_style_weights(const StyleWeights& s, const std::string& path);
// Reads it back (equal to what was written); errors are one line beginning with source.
Result<StyleWeights> parse_style_weights(const std::string& text, const std::string& source);

}  // namespace styleirl
