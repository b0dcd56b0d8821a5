#include "app/studio/refinement_tracker.h"

#include <QJsonArray>

#include "app/studio/project_document.h"

namespace styleirl::studio {

std::optional<CompareStyle> project_style(const ProjectDocument* doc, const QString& name) {
  if (!doc) return std::nullopt;
  for (const ProjectItem& item : doc->data().styles) {
    if (item.name != name) continue;
    Result<StyleEntry> s = style_of(item);
    if (!s) return std::nullopt;
    return CompareStyle{name, *s, false};
  }
  return std::nullopt;
}

void RefinementTracker::taken_over(const ProjectDocument* doc, const QString& style) {
  taken_over_ = project_style(doc, style);
}

std::optional<BeforeAfter> RefinementTracker::learned(const ProjectDocument* doc,
                                                      const LearnOutcome& o) {
  if (!doc || !o.ok || doc->data().styles.isEmpty()) return std::nullopt;
  const ProjectItem& added = doc->data().styles.back();
  const QJsonArray weights = added.json.value(QLatin1String("weights")).toArray();
  bool same = weights.size() == static_cast<qsizetype>(o.weights.size());
  for (qsizetype i = 0; same && i < weights.size(); ++i) {
    same = weights[i].toDouble() == o.weights[static_cast<size_t>(i)];
  }
  if (!same) return std::nullopt;  // the Learn added no style (or not as the last)
  const std::optional<CompareStyle> after = project_style(doc, added.name);
  if (!after) return std::nullopt;
  std::optional<CompareStyle> before = taken_over_ ? taken_over_ : std::nullopt;
  if (!before && o.warm) before = last_learned_;
  taken_over_.reset();
  last_learned_ = after;
  if (!before || before->style.scenario != after->style.scenario) return std::nullopt;
  BeforeAfter pair;
  pair.after = added.name;
  pair.before = *before;
  pair.before.label = tr("%1 (before refinement)").arg(before->label);
  pair.before.snapshot = true;
  return pair;
}

void RefinementTracker::clear() {
  taken_over_.reset();
  last_learned_.reset();
}

}  // namespace styleirl::studio
