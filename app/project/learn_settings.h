#pragma once
// LearnSettings: the project's learning choices (part of ProjectSettings, so undoable and saved
// with the project): per scenario kind ("map", "navigation") the features left out of learning
// and the tie-breaking priority order (optimal_policy.h: features not listed follow in the
// scenario's order), the examples left out, and the algorithm and iteration limit. Stored under
// "settings"/"learning" in the project file (docs/formats.md); a project without it uses every
// feature, the scenario's own order and Convex AL.

#include <QJsonObject>
#include <QMap>
#include <QString>
#include <QStringList>

namespace styleirl::studio {

struct FeatureChoice {
  QStringList priority;  // feature names, highest priority first
  QStringList off;       // features not learned from
  bool operator==(const FeatureChoice&) const = default;
};

struct LearnSettings {
  QMap<QString, FeatureChoice> scenarios;        // by scenario kind
  QStringList examples_off;                      // examples (by name) not learned from
  QString algorithm = QStringLiteral("convex");  // make_learner.h's names
  int max_iterations = 40;                       // 1 .. 1000
  bool operator==(const LearnSettings&) const = default;
};

// The feature names of a scenario in priority order: the choice's order first (names the
// scenario does not have are skipped), then the rest in the scenario's order.
QStringList ordered_features(const FeatureChoice& choice, const QStringList& scenario_features);

// As the project file stores it; an empty object for the defaults.
QJsonObject learn_settings_json(const LearnSettings& s);
// Reads "learning"; an undefined value gives the defaults. Returns an error naming the key, or
// an empty string.
QString read_learn_settings(const QJsonValue& value, LearnSettings* out);

}  // namespace styleirl::studio
