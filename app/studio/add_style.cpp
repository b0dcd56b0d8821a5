#include "app/studio/add_style.h"

#include <QCoreApplication>
#include <QJsonArray>

#include "app/studio/project_document.h"

namespace styleirl::studio {

namespace {

QJsonArray strings(const QStringList& list) {
  QJsonArray a;
  for (const QString& s : list) a.append(s);
  return a;
}

}  // namespace

ProjectItem style_entry(const LearnOutcome& o, const QString& name, const QString& scenario) {
  QJsonArray weights;
  for (double w : o.weights) weights.append(w);
  QJsonObject j{{"name", name},
                {"format", "styleirl-style/1"},
                {"scenario", scenario},
                {"style", name},
                {"features", strings(o.scenario_features)},
                {"weights", weights},
                {"learned_features", strings(o.learned_features)},
                {"algorithm", o.algorithm},
                {"distance", o.distance},
                {"iterations", o.iterations},
                {"best_iteration", o.best_iteration},
                {"certified", o.certified},
                {"stop", o.stop},
                {"trained_on", strings(o.environments)},
                {"examples", strings(o.examples)}};
  return ProjectItem{name, j};
}

QString unique_style_name(const ProjectData& data, const QString& name) {
  auto taken = [&](const QString& n) {
    for (const ProjectItem& s : data.styles) {
      if (s.name == n) return true;
    }
    return false;
  };
  const QString base = name.trimmed().isEmpty() ? QStringLiteral("style") : name.trimmed();
  if (!taken(base)) return base;
  for (int i = 2;; ++i) {
    const QString n = QStringLiteral("%1 %2").arg(base).arg(i);
    if (!taken(n)) return n;
  }
}

AddStyle::AddStyle(ProjectDocument* doc, ProjectItem style)
    : QUndoCommand(QCoreApplication::translate("AddStyle", "Add style %1").arg(style.name)),
      doc_(doc),
      style_(std::move(style)),
      row_(static_cast<int>(doc->data().styles.size())) {}

void AddStyle::undo() { doc_->remove_items(Section::styles, row_, 1); }
void AddStyle::redo() { doc_->insert_items(Section::styles, row_, {style_}); }

}  // namespace styleirl::studio
