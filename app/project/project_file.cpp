#include "app/project/project_file.h"

#include <cmath>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QSet>

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ProjectFile", text); }

// The reader's cursor: fails once, keeping the first message.
struct Reader {
  QString error;
  bool failed() const { return !error.isEmpty(); }
  void fail(const QString& message) {
    if (error.isEmpty()) error = message;
  }

  QString string(const QJsonObject& o, const char* key, const QString& where, bool required) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined() && !required) return {};
    if (!v.isString()) fail(tr("%1: \"%2\" must be a string").arg(where, QLatin1String(key)));
    return v.toString();
  }
  double number(const QJsonObject& o, const char* key, double fallback, double lo, double hi,
                const QString& where) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) return fallback;
    const double x = v.toDouble(std::nan(""));
    if (!v.isDouble() || !(x >= lo && x <= hi)) {
      fail(tr("%1: \"%2\" must be a number from %3 to %4")
               .arg(where, QLatin1String(key))
               .arg(lo)
               .arg(hi));
    }
    return x;
  }
  bool boolean(const QJsonObject& o, const char* key, bool fallback, const QString& where) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) return fallback;
    if (!v.isBool()) fail(tr("%1: \"%2\" must be true or false").arg(where, QLatin1String(key)));
    return v.toBool();
  }
  QJsonObject object(const QJsonObject& o, const char* key, const QString& where) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) return {};
    if (!v.isObject()) fail(tr("%1: \"%2\" must be an object").arg(where, QLatin1String(key)));
    return v.toObject();
  }
};

// A section: an array of objects, each with a unique non-empty "name".
QVector<ProjectItem> read_section(Reader& r, const QJsonObject& top, const char* key) {
  QVector<ProjectItem> items;
  const QJsonValue v = top.value(QLatin1String(key));
  if (v.isUndefined()) return items;
  if (!v.isArray()) {
    r.fail(tr("\"%1\" must be an array").arg(QLatin1String(key)));
    return items;
  }
  QSet<QString> names;
  const QJsonArray array = v.toArray();
  for (qsizetype i = 0; i < array.size() && !r.failed(); ++i) {
    const QString where = QStringLiteral("%1[%2]").arg(QLatin1String(key)).arg(i);
    if (!array[i].isObject()) {
      r.fail(tr("%1 must be an object").arg(where));
      break;
    }
    const QJsonObject o = array[i].toObject();
    const QString name = r.string(o, "name", where, true);
    if (!r.failed() && name.trimmed().isEmpty()) r.fail(tr("%1: \"name\" is empty").arg(where));
    if (!r.failed() && names.contains(name)) {
      r.fail(tr("%1: a second entry called \"%2\"").arg(where, name));
    }
    names.insert(name);
    items.push_back(ProjectItem{name, o});
  }
  return items;
}

ProjectSettings read_settings(Reader& r, const QJsonObject& o) {
  const QString w = QStringLiteral("settings");
  ProjectSettings s;
  s.grid_cell_m = r.number(o, "grid_cell_m", s.grid_cell_m, 0.05, 10, w);
  s.playback_speed = r.number(o, "playback_speed", s.playback_speed, 0.05, 4, w);
  const double seed = r.number(o, "wander_seed", s.wander_seed, 0, 2147483647, w);
  const double clips = r.number(o, "wander_clips", s.wander_clips, 1, 1000, w);
  if (!r.failed() && (seed != std::floor(seed) || clips != std::floor(clips))) {
    r.fail(tr("settings: \"wander_seed\" and \"wander_clips\" must be whole numbers"));
  }
  s.wander_seed = static_cast<int>(seed);
  s.wander_clips = static_cast<int>(clips);
  s.shadows = r.boolean(o, "shadows", s.shadows, w);
  if (QString e = read_learn_settings(o.value(QLatin1String("learning")), &s.learning);
      !e.isEmpty()) {
    r.fail(e);
  }
  return s;
}

void check_format(Reader& r, const QJsonObject& top) {
  const QJsonValue f = top.value(QLatin1String("format"));
  const QString format = f.toString();
  if (!f.isString()) {
    r.fail(tr("not a StyleIRL project: no \"format\" string"));
  } else if (format.startsWith(QLatin1String("styleirl-project/")) &&
             format != QLatin1String(kProjectFormat)) {
    r.fail(tr("written by a newer StyleIRL (%1; this version reads %2)")
               .arg(format, QLatin1String(kProjectFormat)));
  } else if (format != QLatin1String(kProjectFormat)) {
    r.fail(tr("not a StyleIRL project: format is \"%1\"").arg(format));
  }
}

}  // namespace

ProjectRead parse_project(const QByteArray& bytes, const QString& base_dir) {
  QJsonParseError parse_error;
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parse_error);
  ProjectRead out;
  if (parse_error.error != QJsonParseError::NoError) {
    out.error =
        tr("not valid JSON at byte %1: %2").arg(parse_error.offset).arg(parse_error.errorString());
    return out;
  }
  if (!doc.isObject()) {
    out.error = tr("not a StyleIRL project: the top level is not an object");
    return out;
  }
  const QJsonObject top = doc.object();
  Reader r;
  check_format(r, top);
  ProjectData& d = out.data;
  d.name = r.string(top, "name", tr("project"), false);
  const QJsonObject motion = r.object(top, "motion_library", tr("project"));
  const QString where = QStringLiteral("motion_library");
  const QString path = r.string(motion, "path", where, !r.failed());
  if (!r.failed() && path.isEmpty()) r.fail(tr("motion_library: \"path\" is empty"));
  d.motion_library = QDir::cleanPath(QDir(base_dir).absoluteFilePath(path));
  d.segment_clips = r.boolean(motion, "segment", d.segment_clips, where);
  d.mirror_clips = r.boolean(motion, "mirror", d.mirror_clips, where);
  d.graph_threshold_m =
      r.number(motion, "graph_threshold_m", d.graph_threshold_m, 0.001, 10, where);
  d.environments = read_section(r, top, "environments");
  d.examples = read_section(r, top, "examples");
  d.styles = read_section(r, top, "styles");
  d.settings = read_settings(r, r.object(top, "settings", tr("project")));
  out.ok = !r.failed();
  out.error = r.error;
  return out;
}

ProjectRead read_project(const QString& path) {
  QFile file(path);
  ProjectRead out;
  if (!file.open(QIODevice::ReadOnly)) {
    out.error = tr("%1: cannot be read: %2").arg(path, file.errorString());
    return out;
  }
  out = parse_project(file.readAll(), QFileInfo(path).absolutePath());
  if (!out.ok) out.error = QStringLiteral("%1: %2").arg(path, out.error);
  return out;
}

QByteArray project_json(const ProjectData& d, const QString& base_dir) {
  QJsonObject motion{{"path", QDir(base_dir).relativeFilePath(d.motion_library)},
                     {"segment", d.segment_clips},
                     {"mirror", d.mirror_clips},
                     {"graph_threshold_m", d.graph_threshold_m}};
  auto section = [](const QVector<ProjectItem>& items) {
    QJsonArray a;
    for (const ProjectItem& item : items) a.append(item.json);
    return a;
  };
  const ProjectSettings& s = d.settings;
  QJsonObject settings{{"grid_cell_m", s.grid_cell_m},
                       {"playback_speed", s.playback_speed},
                       {"wander_seed", s.wander_seed},
                       {"wander_clips", s.wander_clips},
                       {"shadows", s.shadows}};
  if (s.learning != LearnSettings{}) settings.insert("learning", learn_settings_json(s.learning));
  QJsonObject top{{"format", QLatin1String(kProjectFormat)},
                  {"name", d.name},
                  {"motion_library", motion},
                  {"environments", section(d.environments)},
                  {"examples", section(d.examples)},
                  {"styles", section(d.styles)},
                  {"settings", settings}};
  return QJsonDocument(top).toJson(QJsonDocument::Indented);
}

bool write_project(const ProjectData& data, const QString& path, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = tr("%1: cannot be written: %2").arg(path, file.errorString());
    return false;
  }
  const QByteArray bytes = project_json(data, QFileInfo(path).absolutePath());
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    if (error) *error = tr("%1: the save failed: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace styleirl::studio
