#include "app/project/project_contents.h"

#include <cmath>
#include <set>

#include <QJsonArray>
#include <QJsonDocument>

#include "core/motion/graph/motion_graph.h"
#include "core/motion/graph/motion_library.h"
#include "core/scenario/environment_json.h"

namespace styleirl::studio {

namespace {

std::string text_of(const QJsonObject& o) {
  return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

Result<Environment> read_environment(const ProjectItem& item, std::vector<std::string>& warnings) {
  QJsonObject o = item.json;
  if (!o.contains(QLatin1String("format"))) {
    o.insert(QLatin1String("format"), QLatin1String(kEnvironmentFormat));
  }
  return parse_environment(text_of(o), "environment '" + item.name.toStdString() + "'", &warnings);
}

// Parsed as the one example of a `styleirl-scenario-examples/1` text, so the rules are the
// file's; the example's own "style" is taken off first.
Result<ScenarioExample> read_example(const ProjectItem& item, std::string& style,
                                     std::vector<std::string>& warnings) {
  QJsonObject o = item.json;
  const std::string who = "example '" + item.name.toStdString() + "'";
  const QJsonValue s = o.take(QLatin1String("style"));
  if (!s.isUndefined() && !s.isString()) return Error{who + ": \"style\" must be a string"};
  style = s.toString().toStdString();
  const QJsonObject wrapper{{"format", QLatin1String(kExamplesFormat)},
                            {"examples", QJsonArray{o}}};
  std::vector<std::string> w;
  Result<ExampleSet> set = parse_examples(text_of(wrapper), who, &w);
  auto unwrap = [&](std::string m) {
    const std::string inner = ": examples[0]: ";
    if (const size_t at = m.find(inner); at != std::string::npos) m.replace(at, inner.size(), ": ");
    return m;
  };
  for (const std::string& m : w) warnings.push_back(unwrap(m));
  if (!set) return Error{unwrap(set.error())};
  return set->examples.front();
}

Result<std::vector<std::string>> strings(const QJsonObject& o, const char* key,
                                         const std::string& who) {
  std::vector<std::string> out;
  const QJsonValue v = o.value(QLatin1String(key));
  if (v.isUndefined()) return out;
  const std::string bad = who + ": \"" + key + "\" must be an array of strings";
  if (!v.isArray()) return Error{bad};
  for (const QJsonValue& e : v.toArray()) {
    if (!e.isString()) return Error{bad};
    out.push_back(e.toString().toStdString());
  }
  return out;
}

Status read_weights(const QJsonObject& o, const std::string& who, ProjectStyle& st) {
  const QJsonValue w = o.value(QLatin1String("weights"));
  const std::string bad = who + ": \"weights\" must be a non-empty array of finite numbers";
  if (!w.isArray() || w.toArray().isEmpty()) return Error{bad};
  bool nonzero = false;
  for (const QJsonValue& x : w.toArray()) {
    if (!x.isDouble() || !std::isfinite(x.toDouble())) return Error{bad};
    st.weights.push_back(x.toDouble());
    nonzero = nonzero || x.toDouble() != 0.0;
  }
  if (!nonzero) return Error{who + ": \"weights\" are all zero"};
  return {};
}

Result<ProjectStyle> read_style(const ProjectItem& item, std::vector<std::string>& warnings) {
  const QJsonObject& o = item.json;
  ProjectStyle st;
  st.name = item.name.toStdString();
  const std::string who = "style '" + st.name + "'";
  const std::optional<ScenarioKind> kind =
      parse_scenario_kind(o.value(QLatin1String("scenario")).toString().toStdString());
  if (!kind) return Error{who + ": \"scenario\" must be \"navigation\" or \"map\""};
  st.scenario = *kind;
  if (Status s = read_weights(o, who, st); !s) return Error{s.error()};
  for (auto [key, out] :
       {std::pair{"features", &st.features}, std::pair{"priority", &st.priority},
        std::pair{"trained_on", &st.trained_on}, std::pair{"examples", &st.examples}}) {
    Result<std::vector<std::string>> list = strings(o, key, who);
    if (!list) return Error{list.error()};
    *out = std::move(*list);
  }
  // The studio's learner writes where a style came from as "learned_from": {"algorithm",
  // "environments", "examples"}; it stands in for "trained_on" and "examples".
  const QJsonValue from = o.value(QLatin1String("learned_from"));
  if (!from.isUndefined()) {
    if (!from.isObject()) return Error{who + ": \"learned_from\" must be an object"};
    const std::string inner = who + ": learned_from";
    for (auto [key, out] :
         {std::pair{"environments", &st.trained_on}, std::pair{"examples", &st.examples}}) {
      Result<std::vector<std::string>> list = strings(from.toObject(), key, inner);
      if (!list) return Error{list.error()};
      if (out->empty()) *out = std::move(*list);
    }
  }
  if (!st.features.empty() && st.features.size() != st.weights.size()) {
    return Error{who + ": " + std::to_string(st.weights.size()) + " weights for " +
                 std::to_string(st.features.size()) + " features"};
  }
  const std::set<std::string> known = {
      "name",       "format",   "scenario", "style",      "features",    "weights",      "priority",
      "trained_on", "examples", "distance", "iterations", "description", "learned_from", "gamma"};
  for (const QString& key : o.keys()) {
    if (!known.count(key.toStdString())) {
      warnings.push_back(who + ": unknown key \"" + key.toStdString() + "\" (ignored)");
    }
  }
  return st;
}

}  // namespace

const Environment* ProjectContents::environment(const std::string& name) const {
  for (const Environment& e : environments) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const ProjectStyle* ProjectContents::style(const std::string& name) const {
  for (const ProjectStyle& s : styles) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

Result<ProjectContents> read_contents(const ProjectData& data) {
  ProjectContents c;
  for (const ProjectItem& item : data.environments) {
    Result<Environment> env = read_environment(item, c.warnings);
    if (!env) return Error{env.error()};
    if (env->name != item.name.toStdString()) {
      return Error{"environment '" + item.name.toStdString() + "': its name is read as '" +
                   env->name + "'"};
    }
    c.environments.push_back(std::move(*env));
  }
  for (const ProjectItem& item : data.examples) {
    std::string style;
    Result<ScenarioExample> ex = read_example(item, style, c.warnings);
    if (!ex) return Error{ex.error()};
    c.examples.push_back(std::move(*ex));
    c.example_styles.push_back(style);
  }
  for (const ProjectItem& item : data.styles) {
    Result<ProjectStyle> st = read_style(item, c.warnings);
    if (!st) return Error{st.error()};
    c.styles.push_back(std::move(*st));
  }
  return c;
}

Result<std::shared_ptr<const ClipLibrary>> load_project_clips(
    const ProjectData& data, const decltype(LibraryOptions::load)& load) {
  const std::string where = "motion library " + data.motion_library.toStdString();
  Result<std::vector<std::string>> files =
      collect_motion_files({data.motion_library.toStdString()});
  if (!files) return Error{where + ": " + files.error()};
  if (files->empty()) return Error{where + " holds no motion files (.bvh, .fbx, .gltf, .glb)"};
  LibraryOptions options;
  options.keep_motions = true;
  options.segment = data.segment_clips;
  options.mirror = data.mirror_clips;
  options.load = load;
  MotionLibrary lib = build_library(*files, options);
  if (lib.clips.empty()) {
    return Error{where + ": none of its " + std::to_string(files->size()) +
                 " files could be used; the first: " + lib.errors.front()};
  }
  MotionGraphParams params;
  params.threshold_m = data.graph_threshold_m;
  Result<MotionGraph> graph = build_motion_graph(lib.poses, params);
  if (!graph) return Error{where + ": motion graph: " + graph.error()};
  Result<ClipLibrary> clips = ClipLibrary::make(std::move(lib), *graph);
  if (!clips) return Error{where + ": " + clips.error()};
  return std::make_shared<const ClipLibrary>(std::move(*clips));
}

}  // namespace styleirl::studio
