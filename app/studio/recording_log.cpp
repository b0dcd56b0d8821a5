#include "app/studio/recording_log.h"

#include <cmath>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace styleirl::studio {

namespace {

std::string compact(const QJsonObject& o) {
  return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

QJsonObject start_json(const StartPose& p) {
  return QJsonObject{{QLatin1String("clip"), QString::fromStdString(p.clip)},
                     {QLatin1String("x"), p.x},
                     {QLatin1String("z"), p.z},
                     {QLatin1String("heading_deg"), p.heading_deg},
                     {QLatin1String("direction_deg"), p.direction_deg}};
}

StartPose start_of(const QJsonObject& o) {
  StartPose p;
  p.clip = o.value(QLatin1String("clip")).toString().toStdString();
  p.x = o.value(QLatin1String("x")).toDouble();
  p.z = o.value(QLatin1String("z")).toDouble();
  p.heading_deg = o.value(QLatin1String("heading_deg")).toDouble();
  p.direction_deg = o.value(QLatin1String("direction_deg")).toDouble();
  return p;
}

// The start pose of the piece beginning at state s (decode_trajectory's convention).
StartPose start_at(const ScenarioMdp& mdp, StateId s) {
  return decode_trajectory(mdp, Trajectory{{Step{s, 0}}}, "").start;
}

std::optional<QJsonObject> parse_line(const std::string& line) {
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(line), &err);
  if (err.error != QJsonParseError::NoError || !doc.isObject()) return std::nullopt;
  return doc.object();
}

}  // namespace

std::string journal_header(const Recording& rec, const std::string& name,
                           const QString& project_path) {
  const ScenarioMdp& m = rec.mdp();
  return compact({{QLatin1String("recording"), QString::fromStdString(name)},
                  {QLatin1String("project"), project_path},
                  {QLatin1String("environment"), QString::fromStdString(m.environment().name)},
                  {QLatin1String("kind"), QLatin1String(scenario_kind_name(m.kind()))},
                  {QLatin1String("start"), start_json(start_at(m, rec.start()))}});
}

std::string journal_step(const Recording& rec, const RecordedStep& step, int index) {
  const InputState& in = step.input;
  QString buttons;
  if (in.jump) buttons += QLatin1Char('j');
  if (in.stop) buttons += QLatin1Char('s');
  if (in.run) buttons += QLatin1Char('r');
  QJsonObject o{{QLatin1String("k"), index},
                {QLatin1String("clip"), QString::fromStdString(rec.mdp().clip(step.clip).name)},
                {QLatin1String("state"), static_cast<qint64>(step.state)},
                {QLatin1String("dir_deg"), step.direction * 180 / M_PI},
                {QLatin1String("in"), QJsonArray{in.x, in.y, in.speed, buttons}}};
  if (step.new_piece) o.insert(QLatin1String("piece"), start_json(start_at(rec.mdp(), step.state)));
  return compact(o);
}

Result<RecoveredRecording> recover_recording(const std::string& header,
                                             const std::vector<std::string>& steps) {
  const std::optional<QJsonObject> h = parse_line(header);
  if (!h || !h->value(QLatin1String("start")).isObject() ||
      !h->value(QLatin1String("recording")).isString()) {
    return Error{"the journal's header is not a recording's"};
  }
  RecoveredRecording out;
  out.name = h->value(QLatin1String("recording")).toString().toStdString();
  out.project = h->value(QLatin1String("project")).toString();
  out.environment = h->value(QLatin1String("environment")).toString().toStdString();
  ScenarioExample piece{out.name, out.environment, start_of(h->value("start").toObject()), {}, {}};
  for (const std::string& line : steps) {
    const std::optional<QJsonObject> s = parse_line(line);
    if (!s || !s->value(QLatin1String("clip")).isString()) break;
    if (s->value(QLatin1String("piece")).isObject()) {
      if (!piece.clips.empty()) {
        out.examples.push_back(piece);
        piece.name = out.name + " (" + std::to_string(out.examples.size() + 1) + ")";
        piece.clips.clear();
      }
      piece.start = start_of(s->value(QLatin1String("piece")).toObject());
    }
    piece.clips.push_back(s->value(QLatin1String("clip")).toString().toStdString());
    ++out.steps;
  }
  if (!piece.clips.empty()) out.examples.push_back(piece);
  return out;
}

}  // namespace styleirl::studio
