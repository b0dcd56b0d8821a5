#include "app/studio/scenario_items.h"

#include <cmath>

#include <QJsonArray>
#include <QJsonDocument>

#include "core/scenario/environment_json.h"

namespace styleirl::studio {

namespace {

std::string entry_source(const char* section, const ProjectItem& item) {
  return std::string(section) + " '" + item.name.toStdString() + "'";
}

}  // namespace

Result<Environment> environment_of(const ProjectItem& item, std::vector<std::string>* warnings) {
  QJsonObject o = item.json;
  if (!o.contains(QLatin1String("format"))) {
    o.insert(QLatin1String("format"), QString::fromLatin1(kEnvironmentFormat));
  }
  const QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Compact);
  return parse_environment(text.toStdString(), entry_source("environment", item), warnings);
}

Result<ScenarioExample> example_of(const ProjectItem& item, QString* style) {
  QJsonObject o = item.json;
  const QString style_name = o.take(QLatin1String("style")).toString();
  if (style) *style = style_name;
  QJsonObject set;
  set.insert(QLatin1String("format"), QString::fromLatin1(kExamplesFormat));
  set.insert(QLatin1String("style"), style_name);
  set.insert(QLatin1String("examples"), QJsonArray{o});
  const QByteArray text = QJsonDocument(set).toJson(QJsonDocument::Compact);
  Result<ExampleSet> parsed = parse_examples(text.toStdString(), entry_source("example", item));
  if (!parsed) return Error{parsed.error()};
  if (parsed->examples.size() != 1)
    return Error{entry_source("example", item) + ": not one example"};
  return std::move(parsed->examples.front());
}

Result<StyleEntry> style_of(const ProjectItem& item) {
  const std::string where = entry_source("style", item);
  const QJsonObject& o = item.json;
  StyleEntry s;
  s.name = item.name.toStdString();
  s.scenario = o.value(QLatin1String("scenario")).toString().toStdString();
  if (!parse_scenario_kind(s.scenario)) {
    return Error{where + ": \"scenario\" must be navigation, map, bombardment or floor, got \"" +
                 s.scenario + "\""};
  }
  const QJsonValue features = o.value(QLatin1String("features"));
  const QJsonValue weights = o.value(QLatin1String("weights"));
  if (!features.isArray() || !weights.isArray()) {
    return Error{where + ": \"features\" and \"weights\" must be arrays"};
  }
  for (const QJsonValue& f : features.toArray()) {
    if (!f.isString() || f.toString().isEmpty()) {
      return Error{where + ": every feature must be a non-empty string"};
    }
    s.features.push_back(f.toString().toStdString());
  }
  bool any = false;
  for (const QJsonValue& w : weights.toArray()) {
    if (!w.isDouble() || !std::isfinite(w.toDouble())) {
      return Error{where + ": every weight must be a finite number"};
    }
    s.weights.push_back(w.toDouble());
    any = any || w.toDouble() != 0;
  }
  if (s.features.empty() || s.features.size() != s.weights.size()) {
    return Error{where + ": " + std::to_string(s.weights.size()) + " weights for " +
                 std::to_string(s.features.size()) + " features"};
  }
  if (!any) return Error{where + ": every weight is zero"};
  return s;
}

Result<std::vector<double>> weights_for(const StyleEntry& style,
                                        const std::vector<FeatureInfo>& features) {
  auto names = [](const std::vector<std::string>& list) {
    std::string s;
    for (const std::string& n : list) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  std::vector<std::string> wanted;
  for (const FeatureInfo& f : features) wanted.push_back(f.name);
  std::vector<double> w;
  bool fits = style.features.size() == features.size();
  for (size_t k = 0; fits && k < wanted.size(); ++k) {
    size_t i = 0;
    while (i < style.features.size() && style.features[i] != wanted[k]) ++i;
    fits = i < style.features.size();
    if (fits) w.push_back(style.weights[i]);
  }
  if (!fits) {
    return Error{"style '" + style.name + "' (" + style.scenario + ") has the features [" +
                 names(style.features) + "], this scenario [" + names(wanted) +
                 "]: it cannot be previewed here"};
  }
  return w;
}

EnvironmentShapes shapes_of(const Environment& env) {
  EnvironmentShapes out;
  for (const Obstacle& o : env.obstacles) {
    out.obstacles.push_back(ShapeRect{static_cast<float>(o.min_x), static_cast<float>(o.min_z),
                                      static_cast<float>(o.max_x), static_cast<float>(o.max_z),
                                      static_cast<float>(o.height_m)});
  }
  if (env.goal) {
    out.has_goal = true;
    out.goal =
        ShapeRect{static_cast<float>(env.goal->min_x), static_cast<float>(env.goal->min_z),
                  static_cast<float>(env.goal->max_x), static_cast<float>(env.goal->max_z), 0.0f};
  }
  return out;
}

}  // namespace styleirl::studio
