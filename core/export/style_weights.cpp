#include "core/export/style_weights.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

namespace styleirl {

namespace {

using Json = nlohmann::ordered_json;

Status check_consistent(const StyleWeights& s) {
  if (s.features.empty()) return Error{"\"features\" is empty"};
  if (s.weights.size() != s.features.size()) {
    return Error{std::to_string(s.weights.size()) + " weights for " +
                 std::to_string(s.features.size()) + " features"};
  }
  for (double w : s.weights) {
    if (!std::isfinite(w)) return Error{"a weight is not finite"};
  }
  if (!(s.gamma > 0 && s.gamma < 1)) return Error{"\"gamma\" must be in (0, 1)"};
  Result<std::vector<std::string>> p = full_priority(s.features, s.priority);
  if (!p) return Error{p.error()};
  if (*p != s.priority) return Error{"\"priority\" must name every feature once"};
  return {};
}

}  // namespace

Result<std::vector<std::string>> full_priority(const std::vector<FeatureInfo>& features,
                                               const std::vector<std::string>& given) {
  std::vector<std::string> order;
  auto known = [&](const std::string& n) {
    return std::any_of(features.begin(), features.end(),
                       [&](const FeatureInfo& f) { return f.name == n; });
  };
  for (const std::string& n : given) {
    if (!known(n)) return Error{"\"priority\" names \"" + n + "\", not a feature"};
    if (std::find(order.begin(), order.end(), n) != order.end()) {
      return Error{"\"priority\" names \"" + n + "\" twice"};
    }
    order.push_back(n);
  }
  for (const FeatureInfo& f : features) {
    if (std::find(order.begin(), order.end(), f.name) == order.end()) order.push_back(f.name);
  }
  return order;
}

std::string style_weights_to_json(const StyleWeights& s) {
  Json features = Json::array();
  for (size_t k = 0; k < s.features.size(); ++k) {
    const FeatureInfo& f = s.features[k];
    features.push_back({{"name", f.name},
                        {"formula", f.formula},
                        {"min", f.min},
                        {"max", f.max},
                        {"weight", k < s.weights.size() ? s.weights[k] : 0.0}});
  }
  const Json j = {{"format", kStyleWeightsFormat},
                  {"style", s.style},
                  {"scenario", scenario_kind_name(s.scenario)},
                  {"reward", "sum over features of weight * feature (Lee & Popovic 2010, Eq. 5)"},
                  {"features", features},
                  {"weights", s.weights},
                  {"priority", s.priority},
                  {"gamma", s.gamma},
                  {"environments", s.environments},
                  {"examples", s.examples}};
  return j.dump(1) + "\n";
}

Status save_style_weights(const StyleWeights& s, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{path + ": cannot open for writing"};
  out << style_weights_to_json(s);
  out.close();
  if (!out) return Error{path + ": writing failed"};
  return {};
}

Result<StyleWeights> parse_style_weights(const std::string& text, const std::string& source) {
  const std::string prefix = source + ": ";
  StyleWeights s;
  try {
    const Json j = Json::parse(text);
    if (!j.is_object() || j.value("format", "") != kStyleWeightsFormat) {
      return Error{prefix + "\"format\" must be \"" + kStyleWeightsFormat + "\""};
    }
    s.style = j.at("style").get<std::string>();
    const std::optional<ScenarioKind> kind =
        parse_scenario_kind(j.at("scenario").get<std::string>());
    if (!kind) return Error{prefix + "\"scenario\" must be \"navigation\" or \"map\""};
    s.scenario = *kind;
    for (const Json& f : j.at("features")) {
      s.features.push_back({f.at("name").get<std::string>(), f.at("min").get<double>(),
                            f.at("max").get<double>(), f.at("formula").get<std::string>()});
    }
    s.weights = j.at("weights").get<std::vector<double>>();
    s.priority = j.at("priority").get<std::vector<std::string>>();
    s.gamma = j.at("gamma").get<double>();
    s.environments = j.at("environments").get<std::vector<std::string>>();
    s.examples = j.at("examples").get<std::vector<std::string>>();
  } catch (const Json::exception& e) {
    return Error{prefix + "not a style-weights file: " + e.what()};
  }
  if (Status ok = check_consistent(s); !ok) return Error{prefix + ok.error()};
  return s;
}

}  // namespace styleirl
