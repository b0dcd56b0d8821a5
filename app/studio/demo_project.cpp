#include "app/studio/demo_project.h"

#include <algorithm>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include "app/project/project_file.h"
#include "app/studio/studio_paths.h"
#include "core/scenario/environment_json.h"
#include "core/scenario/examples.h"

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("DemoProject", text); }

QJsonObject read_object(const QString& path, QString* error) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    *error = tr("%1: cannot be read").arg(path);
    return {};
  }
  QJsonParseError e;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &e);
  if (!doc.isObject()) *error = tr("%1: not a JSON object (%2)").arg(path, e.errorString());
  return doc.object();
}

QStringList files(const QString& dir, const QString& pattern) {
  QStringList out;
  for (const QString& f : QDir(dir).entryList({pattern}, QDir::Files, QDir::Name)) {
    out << QDir(dir).filePath(f);
  }
  return out;
}

// Each environment file as an entry: the file's object without its "format".
bool add_environments(const QString& assets, ProjectData& d, QString* error) {
  for (const QString& path : files(assets + QStringLiteral("/environments"), "*.json")) {
    Result<Environment> env = load_environment(path.toStdString());
    if (!env) {
      *error = QString::fromStdString(env.error());
      return false;
    }
    QJsonObject o = read_object(path, error);
    if (!error->isEmpty()) return false;
    o.remove(QLatin1String("format"));
    o.insert(QLatin1String("name"), QString::fromStdString(env->name));
    d.environments.push_back({QString::fromStdString(env->name), o});
  }
  return true;
}

// A style file and its examples file as entries: the style named by its "style" (its file
// stem if two share it), each example "STYLE: NAME" with the style it shows.
bool add_style(const QString& path, ProjectData& d, QSet<QString>& names, QString* error) {
  const QJsonObject s = read_object(path, error);
  if (!error->isEmpty()) return false;
  const QString stem = QFileInfo(path).fileName().chopped(int(sizeof(".style.json") - 1));
  QString name = s.value(QLatin1String("style")).toString();
  if (name.isEmpty() || names.contains(name)) name = stem;
  names.insert(name);
  const QString examples_path = QFileInfo(path).dir().filePath(stem + ".examples.json");
  Result<ExampleSet> set = load_examples(examples_path.toStdString());
  if (!set) {
    *error = QString::fromStdString(set.error());
    return false;
  }
  const QJsonArray raw =
      read_object(examples_path, error).value(QLatin1String("examples")).toArray();
  if (!error->isEmpty()) return false;
  QJsonArray example_names;
  for (const QJsonValue& v : raw) {
    QJsonObject e = v.toObject();
    const QString example = name + QStringLiteral(": ") + e.value(QLatin1String("name")).toString();
    e.insert(QLatin1String("name"), example);
    e.insert(QLatin1String("style"), name);
    d.examples.push_back({example, e});
    example_names.append(example);
  }
  QJsonObject style;
  style.insert(QLatin1String("name"), name);
  for (const char* key : {"scenario", "features", "weights", "distance", "iterations"}) {
    if (s.contains(QLatin1String(key)))
      style.insert(QLatin1String(key), s.value(QLatin1String(key)));
  }
  QJsonObject learned;
  learned.insert(QLatin1String("environments"), s.value(QLatin1String("trained_on")));
  learned.insert(QLatin1String("examples"), example_names);
  learned.insert(QLatin1String("algorithm"), QStringLiteral("convex"));
  style.insert(QLatin1String("learned_from"), learned);
  d.styles.push_back({name, style});
  return true;
}

}  // namespace

DemoProject make_demo_project(const QString& assets_dir) {
  DemoProject out;
  ProjectData& d = out.data;
  d = new_project(QDir(assets_dir).filePath(QStringLiteral("motions")));
  d.name = QStringLiteral("Demo");
  d.settings.wander_seed = 7;
  d.settings.wander_clips = 40;
  if (!add_environments(assets_dir, d, &out.error)) return out;
  QSet<QString> names;
  // The map's styles first, so the project opens on a map (obstacles and a goal, solved in
  // seconds) rather than on a corridor of a million states.
  QStringList style_files = files(assets_dir + QStringLiteral("/styles"), "*.style.json");
  std::stable_partition(style_files.begin(), style_files.end(), [](const QString& f) {
    return QFileInfo(f).fileName().startsWith(QLatin1String("map_"));
  });
  for (const QString& path : style_files) {
    if (!add_style(path, d, names, &out.error)) return out;
  }
  // The environments examples were recorded in first (in the order they first appear), so the
  // project opens on one; then the others by name.
  QStringList order;
  for (const ProjectItem& e : d.examples) {
    const QString env = e.json.value(QLatin1String("environment")).toString();
    if (!order.contains(env)) order << env;
  }
  std::stable_sort(d.environments.begin(), d.environments.end(),
                   [&](const ProjectItem& a, const ProjectItem& b) {
                     auto rank = [&](const ProjectItem& e) {
                       const qsizetype i = order.indexOf(e.name);
                       return i < 0 ? order.size() : i;
                     };
                     return rank(a) < rank(b);
                   });
  out.ok = true;
  return out;
}

bool write_demo_project(const QString& path, QString* error) {
  const DemoProject demo = make_demo_project(assets_dir());
  if (!demo.ok) {
    *error = demo.error;
    return false;
  }
  return write_project(demo.data, path, error);
}

}  // namespace styleirl::studio
