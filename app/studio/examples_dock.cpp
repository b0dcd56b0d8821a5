#include "app/studio/examples_dock.h"

#include <QJsonArray>
#include <QVBoxLayout>

namespace styleirl::studio {

ExamplesDock::ExamplesDock(QWidget* parent)
    : SectionDock(Section::examples, tr("Examples"), parent) {
  setObjectName(QStringLiteral("ExamplesDock"));
}

QString ExamplesDock::detail(const ProjectItem& item) const {
  const QString env = item.json.value(QLatin1String("environment")).toString();
  const qsizetype steps = item.json.value(QLatin1String("clips")).toArray().size();
  const QString text = tr("in %1, %n step(s)", nullptr, static_cast<int>(steps)).arg(env);
  const auto r = replays_.find(item.name);
  if (r == replays_.end() || r->isEmpty()) return text;
  return tr("%1 — does not replay").arg(text);
}

bool ExamplesDock::set_replays(const QMap<QString, QString>& replays) {
  bool changed = false;
  for (auto it = replays.begin(); it != replays.end(); ++it) {
    if (replays_.value(it.key(), QString()) != it.value()) changed = true;
    replays_[it.key()] = it.value();
  }
  return changed;
}

void ExamplesDock::set_edit_panel(QWidget* panel) {
  QWidget* list = widget();
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(list, 1);
  layout->addWidget(panel);
  setWidget(body);
}

QString ExamplesDock::empty_text() const { return tr("No examples yet"); }

}  // namespace styleirl::studio
