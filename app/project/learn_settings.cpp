#include "app/project/learn_settings.h"

#include <QCoreApplication>
#include <QJsonArray>

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("LearnSettings", text); }

QJsonArray strings(const QStringList& list) {
  QJsonArray a;
  for (const QString& s : list) a.append(s);
  return a;
}

// An array of strings at o[key] (absent: empty), or an error.
QString read_strings(const QJsonObject& o, const char* key, const QString& where,
                     QStringList* out) {
  const QJsonValue v = o.value(QLatin1String(key));
  if (v.isUndefined()) return {};
  const QString bad = tr("settings: learning: %1: \"%2\" must be an array of feature names")
                          .arg(where, QLatin1String(key));
  if (!v.isArray()) return bad;
  for (const QJsonValue& e : v.toArray()) {
    if (!e.isString()) return bad;
    *out << e.toString();
  }
  return {};
}

}  // namespace

QStringList ordered_features(const FeatureChoice& choice, const QStringList& scenario_features) {
  QStringList out;
  for (const QString& f : choice.priority) {
    if (scenario_features.contains(f) && !out.contains(f)) out << f;
  }
  for (const QString& f : scenario_features) {
    if (!out.contains(f)) out << f;
  }
  return out;
}

QJsonObject learn_settings_json(const LearnSettings& s) {
  QJsonObject o;
  const LearnSettings defaults;
  if (s.algorithm != defaults.algorithm) o.insert(QStringLiteral("algorithm"), s.algorithm);
  if (s.max_iterations != defaults.max_iterations) {
    o.insert(QStringLiteral("max_iterations"), s.max_iterations);
  }
  if (!s.examples_off.isEmpty()) o.insert(QStringLiteral("examples_off"), strings(s.examples_off));
  for (auto it = s.scenarios.begin(); it != s.scenarios.end(); ++it) {
    o.insert(it.key(), QJsonObject{{"priority", strings(it->priority)}, {"off", strings(it->off)}});
  }
  return o;
}

QString read_learn_settings(const QJsonValue& value, LearnSettings* out) {
  *out = LearnSettings{};
  if (value.isUndefined()) return {};
  if (!value.isObject()) return tr("settings: \"learning\" must be an object");
  const QJsonObject o = value.toObject();
  for (auto it = o.begin(); it != o.end(); ++it) {
    const QString key = it.key();
    if (key == QLatin1String("algorithm")) {
      const QString a = it->toString();
      if (a != QLatin1String("convex") && a != QLatin1String("projection") &&
          a != QLatin1String("maxmargin")) {
        return tr(
            "settings: learning: \"algorithm\" is \"convex\", \"projection\" or "
            "\"maxmargin\"");
      }
      out->algorithm = a;
    } else if (key == QLatin1String("max_iterations")) {
      const double n = it->toDouble(-1);
      if (!it->isDouble() || n < 1 || n > 1000 || n != static_cast<int>(n)) {
        return tr("settings: learning: \"max_iterations\" must be a whole number from 1 to 1000");
      }
      out->max_iterations = static_cast<int>(n);
    } else if (key == QLatin1String("examples_off")) {
      if (QString e =
              read_strings(o, "examples_off", QStringLiteral("examples"), &out->examples_off);
          !e.isEmpty()) {
        return tr("settings: learning: \"examples_off\" must be an array of example names");
      }
    } else if (it->isObject()) {
      FeatureChoice c;
      if (QString e = read_strings(it->toObject(), "priority", key, &c.priority); !e.isEmpty()) {
        return e;
      }
      if (QString e = read_strings(it->toObject(), "off", key, &c.off); !e.isEmpty()) return e;
      out->scenarios.insert(key, c);
    } else {
      return tr("settings: learning: \"%1\" must be a scenario's object of \"priority\" and "
                "\"off\"")
          .arg(key);
    }
  }
  return {};
}

}  // namespace styleirl::studio
