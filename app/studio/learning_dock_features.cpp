// The Learning dock's scenario and feature list (learning_dock.h): which scenario kinds the
// project's environments have, the features with their formulas, and the edits of the feature
// choice and priority order.

#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QSpinBox>
#include <QTreeWidget>

#include "app/studio/change_learn_settings.h"
#include "app/studio/learn_inputs.h"
#include "app/studio/learning_dock.h"

namespace styleirl::studio {

namespace {

// The scenario kind of each project environment that core can read.
QMap<QString, QString> environment_kinds(const ProjectData& d) {
  QMap<QString, QString> out;
  for (const ProjectItem& item : d.environments) {
    Result<Environment> e = environment_of(item);
    if (e) out[item.name] = QString::fromLatin1(scenario_kind_name(e->kind));
  }
  return out;
}

}  // namespace

QString LearningDock::scenario() const { return scenario_->currentData().toString(); }

void LearningDock::refresh_scenarios() {
  const QString keep = scenario();
  const QMap<QString, QString> kind_of = environment_kinds(doc_->data());
  QMap<QString, QStringList> envs_of;  // kind -> environment names
  for (auto it = kind_of.begin(); it != kind_of.end(); ++it) envs_of[it.value()] << it.key();
  QMap<QString, int> examples_of;
  for (const ProjectItem& item : doc_->data().examples) {
    const QString env = item.json.value(QLatin1String("environment")).toString();
    if (kind_of.contains(env)) ++examples_of[kind_of[env]];
  }
  updating_ = true;
  scenario_->clear();
  for (auto it = envs_of.begin(); it != envs_of.end(); ++it) {
    scenario_->addItem(tr("%1 (%n example(s))", nullptr, examples_of.value(it.key())).arg(it.key()),
                       it.key());
  }
  int at = scenario_->findData(keep);
  if (at < 0) {  // the first kind with examples
    for (int i = 0; i < scenario_->count() && at < 0; ++i) {
      if (examples_of.value(scenario_->itemData(i).toString()) > 0) at = i;
    }
  }
  scenario_->setCurrentIndex(std::max(at, 0));
  updating_ = false;
  if (envs_of.isEmpty()) {
    examples_->setText(tr("No environment of this project is a %1 scenario yet, so there is "
                          "nothing to learn in.")
                           .arg(QLatin1String(kEnvironmentFormat)));
  }
  refresh_features();
}

void LearningDock::describe_missing() {
  const QString kind = scenario();
  if (kind.isEmpty() || described_.contains(kind) || describing_.contains(kind) ||
      describe_errors_.contains(kind)) {
    return;
  }
  const QMap<QString, QString> kind_of = environment_kinds(doc_->data());
  for (const ProjectItem& item : doc_->data().environments) {
    if (kind_of.value(item.name) == kind) {
      describing_ << kind;
      learn_->describe(doc_->data().motion_library, item);
      return;
    }
  }
}

void LearningDock::refresh_features() {
  if (!doc_) return;
  const LearnSettings& ls = doc_->data().settings.learning;
  const QString kind = scenario();
  updating_ = true;
  algorithm_->setCurrentIndex(std::max(0, algorithm_->findData(ls.algorithm)));
  max_iter_->setValue(ls.max_iterations);
  const QString current = features_->currentItem() ? features_->currentItem()->text(0) : QString();
  features_->clear();
  if (described_.contains(kind)) {
    const auto& [names, formulas] = described_[kind];
    const FeatureChoice choice = ls.scenarios.value(kind);
    for (const QString& f : ordered_features(choice, names)) {
      auto* item = new QTreeWidgetItem(features_, {f, formulas.value(names.indexOf(f))});
      item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable |
                     Qt::ItemIsDragEnabled);
      item->setCheckState(0, choice.off.contains(f) ? Qt::Unchecked : Qt::Checked);
      item->setToolTip(1, item->text(1));
      if (f == current) features_->setCurrentItem(item);
    }
  } else if (!kind.isEmpty()) {
    const QString text = describe_errors_.contains(kind)
                             ? tr("The features are unknown: %1").arg(describe_errors_[kind])
                             : tr("Building the scenario to list its features…");
    auto* item = new QTreeWidgetItem(features_, {text});
    item->setFlags(Qt::NoItemFlags);
    item->setFirstColumnSpanned(true);
  }
  updating_ = false;
  refresh_examples();
  describe_missing();
}

QStringList LearningDock::feature_order() const {
  QStringList out;
  for (int i = 0; i < features_->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = features_->topLevelItem(i);
    if (item->flags() & Qt::ItemIsUserCheckable) out << item->text(0);
  }
  return out;
}

QStringList LearningDock::checked_features() const {
  QStringList out;
  for (int i = 0; i < features_->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = features_->topLevelItem(i);
    if ((item->flags() & Qt::ItemIsUserCheckable) && item->checkState(0) == Qt::Checked) {
      out << item->text(0);
    }
  }
  return out;
}

void LearningDock::edit_choice(const FeatureChoice& choice, const QString& text) {
  if (!doc_ || scenario().isEmpty()) return;
  LearnSettings s = doc_->data().settings.learning;
  if (s.scenarios.value(scenario()) == choice) return;
  s.scenarios[scenario()] = choice;
  doc_->undo_stack()->push(new ChangeLearnSettings(doc_, s, text));
}

void LearningDock::on_item_changed() {
  if (updating_ || !doc_) return;
  FeatureChoice c = doc_->data().settings.learning.scenarios.value(scenario());
  const QStringList on = checked_features();
  QStringList off;
  for (const QString& f : feature_order()) {
    if (!on.contains(f)) off << f;
  }
  const bool added = off.size() < c.off.size();
  c.off = off;
  edit_choice(c, added ? tr("Learn from a feature") : tr("Leave a feature out of learning"));
}

void LearningDock::on_reordered() {
  if (updating_ || !doc_) return;
  FeatureChoice c = doc_->data().settings.learning.scenarios.value(scenario());
  c.priority = feature_order();
  edit_choice(c, tr("Reorder feature priority"));
}

void LearningDock::move_feature(int row, int step) {
  QStringList order = feature_order();
  const int to = row + step;
  if (row < 0 || row >= order.size() || to < 0 || to >= order.size()) return;
  const QString name = order[row];
  order.move(row, to);
  FeatureChoice c = doc_->data().settings.learning.scenarios.value(scenario());
  c.priority = order;
  edit_choice(c, tr("Move %1 %2 in priority").arg(name, step < 0 ? tr("up") : tr("down")));
  for (int i = 0; i < features_->topLevelItemCount(); ++i) {
    if (features_->topLevelItem(i)->text(0) == name) {
      features_->setCurrentItem(features_->topLevelItem(i));
    }
  }
}

void LearningDock::refresh_examples() {
  const QString kind = scenario();
  const QMap<QString, QString> kind_of = environment_kinds(doc_->data());
  const QStringList off = doc_->data().settings.learning.examples_off;
  updating_ = true;
  example_list_->clear();
  int n = 0;
  QStringList envs;
  for (const ProjectItem& item : doc_->data().examples) {
    const QString env = item.json.value(QLatin1String("environment")).toString();
    if (kind.isEmpty() || kind_of.value(env) != kind) continue;
    auto* row = new QListWidgetItem(tr("%1 — in %2").arg(item.name, env), example_list_);
    row->setData(Qt::UserRole, item.name);
    row->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    row->setCheckState(off.contains(item.name) ? Qt::Unchecked : Qt::Checked);
    if (off.contains(item.name)) continue;
    ++n;
    if (!envs.contains(env)) envs << env;
  }
  example_list_->setVisible(example_list_->count() > 0);
  if (!kind.isEmpty()) {
    examples_->setText(
        n ? tr("%n example(s) ticked, in %1", nullptr, n).arg(envs.join(QStringLiteral(", ")))
          : tr("None yet: record examples in an environment of this scenario."));
  }
  updating_ = false;
}

QStringList LearningDock::checked_examples() const {
  QStringList out;
  for (int i = 0; i < example_list_->count(); ++i) {
    const QListWidgetItem* row = example_list_->item(i);
    if (row->checkState() == Qt::Checked) out << row->data(Qt::UserRole).toString();
  }
  return out;
}

void LearningDock::on_example_changed() {
  if (updating_ || !doc_) return;
  LearnSettings s = doc_->data().settings.learning;
  for (int i = 0; i < example_list_->count(); ++i) {
    const QListWidgetItem* row = example_list_->item(i);
    const QString name = row->data(Qt::UserRole).toString();
    s.examples_off.removeAll(name);
    if (row->checkState() != Qt::Checked) s.examples_off << name;
  }
  if (s == doc_->data().settings.learning) return;
  const bool more = s.examples_off.size() < doc_->data().settings.learning.examples_off.size();
  doc_->undo_stack()->push(new ChangeLearnSettings(
      doc_, s, more ? tr("Learn from an example") : tr("Leave an example out of learning")));
}

}  // namespace styleirl::studio
