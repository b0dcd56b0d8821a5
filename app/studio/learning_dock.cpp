#include "app/studio/learning_dock.h"

#include <functional>

#include <QCheckBox>
#include <QComboBox>
#include <QDropEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/studio/add_style.h"
#include "app/studio/change_learn_settings.h"
#include "app/studio/distance_plot.h"
#include "app/studio/learn_inputs.h"

namespace styleirl::studio {

namespace {

// The feature list: top-level rows only, reordered by dragging; tells when a drop moved one.
class FeatureList : public QTreeWidget {
 public:
  std::function<void()> on_drop;
  explicit FeatureList(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(2);
    setHeaderLabels({tr("Feature (priority: top first)"), tr("Formula")});
    setRootIsDecorated(false);
    setDragDropMode(QAbstractItemView::InternalMove);
    setDefaultDropAction(Qt::MoveAction);
    setSelectionMode(QAbstractItemView::SingleSelection);
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    setWordWrap(true);
  }

 protected:
  void dropEvent(QDropEvent* event) override {
    QTreeWidget::dropEvent(event);
    if (on_drop) on_drop();
  }
};

// Two panes, side by side when there is room for both (a wide or floating dock), else one
// above the other.
class SideBySide : public QWidget {
 public:
  SideBySide(QWidget* first, QWidget* second)
      : layout_(new QBoxLayout(QBoxLayout::TopToBottom, this)) {
    layout_->setContentsMargins(6, 6, 6, 6);
    layout_->addWidget(first, 2);
    layout_->addWidget(second, 3);
  }

 protected:
  void resizeEvent(QResizeEvent* event) override {
    const bool wide = event->size().width() >= 820;
    layout_->setDirection(wide ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
    layout_->setStretch(0, wide ? 2 : 0);
    layout_->setStretch(1, wide ? 3 : 1);
    QWidget::resizeEvent(event);
  }

 private:
  QBoxLayout* layout_;
};

constexpr Algorithm kAlgorithms[] = {Algorithm::kConvex, Algorithm::kProjection,
                                     Algorithm::kMaxMargin};

}  // namespace

LearningDock::LearningDock(QWidget* parent)
    : QDockWidget(tr("Learning"), parent), learn_(new LearnController(this)) {
  setObjectName(QStringLiteral("LearningDock"));
  auto* controls = new QWidget;
  auto* layout = new QVBoxLayout(controls);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(make_choices());
  layout->addWidget(make_buttons());
  progress_ = new QProgressBar;
  progress_->setObjectName(QStringLiteral("LearnProgress"));
  progress_->setFormat(tr("iteration %v of %m"));
  progress_->setValue(0);
  layout->addWidget(progress_);
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("LearnStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);
  layout->addStretch();
  auto* charts = new QWidget;
  auto* right = new QVBoxLayout(charts);
  right->setContentsMargins(0, 0, 0, 0);
  plot_ = new DistancePlot;
  plot_->setMinimumHeight(220);
  right->addWidget(plot_, 1);
  log_ = new QCheckBox(tr("Logarithmic distance axis"));
  log_->setObjectName(QStringLiteral("LearnLogScale"));
  connect(log_, &QCheckBox::toggled, plot_, &DistancePlot::set_log_scale);
  right->addWidget(log_);
  results_ = new QLabel;
  results_->setObjectName(QStringLiteral("LearnResults"));
  results_->setWordWrap(true);
  results_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  right->addWidget(results_);
  auto* body = new SideBySide(controls, charts);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setWidget(body);
  setWidget(scroll);

  connect(learn_, &LearnController::progress, this, &LearningDock::on_progress);
  connect(learn_, &LearnController::finished, this, &LearningDock::on_finished);
  connect(learn_, &LearnController::busy_changed, this, &LearningDock::on_busy);
  connect(learn_, &LearnController::building, this, [this](const QString& what) {
    if (learn_->busy()) set_status(tr("Building %1…").arg(what));
  });
  connect(learn_, &LearnController::described, this,
          [this](const QString& kind, const QStringList& names, const QStringList& formulas,
                 const QString& error) {
            describing_.removeAll(kind);
            if (!error.isEmpty()) describe_errors_[kind] = error;
            if (!names.isEmpty()) described_[kind] = {names, formulas};
            refresh_features();
          });
  on_busy(false);
  set_status(tr("Open a project with examples to learn a style."));
}

QWidget* LearningDock::make_choices() {
  auto* box = new QWidget;
  auto* form = new QFormLayout(box);
  form->setContentsMargins(0, 0, 0, 0);
  scenario_ = new QComboBox;
  scenario_->setObjectName(QStringLiteral("LearnScenario"));
  connect(scenario_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_) refresh_features();
  });
  form->addRow(tr("Scenario"), scenario_);
  examples_ = new QLabel;
  examples_->setWordWrap(true);
  form->addRow(tr("Examples"), examples_);
  example_list_ = new QListWidget;
  example_list_->setObjectName(QStringLiteral("LearnExamples"));
  example_list_->setMaximumHeight(110);
  example_list_->setToolTip(tr("Untick an example to leave it out (e.g. another style's)."));
  connect(example_list_, &QListWidget::itemChanged, this, [this] { on_example_changed(); });
  form->addRow(example_list_);
  auto* list = new FeatureList(this);
  list->setObjectName(QStringLiteral("LearnFeatures"));
  // After the drop has finished: the list is rebuilt from the settings it changes.
  list->on_drop = [this] {
    QMetaObject::invokeMethod(
        this, [this] { on_reordered(); }, Qt::QueuedConnection);
  };
  features_ = list;
  features_->setMinimumHeight(190);
  connect(features_, &QTreeWidget::itemChanged, this, [this] { on_item_changed(); });
  form->addRow(features_);
  auto* arrows = new QHBoxLayout;
  auto* up = new QPushButton(tr("Move up"));
  auto* down = new QPushButton(tr("Move down"));
  up->setObjectName(QStringLiteral("FeatureUp"));
  down->setObjectName(QStringLiteral("FeatureDown"));
  connect(up, &QPushButton::clicked, this,
          [this] { move_feature(features_->indexOfTopLevelItem(features_->currentItem()), -1); });
  connect(down, &QPushButton::clicked, this,
          [this] { move_feature(features_->indexOfTopLevelItem(features_->currentItem()), 1); });
  arrows->addWidget(new QLabel(tr("Tie-breaking priority:")));
  arrows->addWidget(up);
  arrows->addWidget(down);
  arrows->addStretch();
  form->addRow(arrows);
  algorithm_ = new QComboBox;
  algorithm_->setObjectName(QStringLiteral("LearnAlgorithm"));
  for (Algorithm a : kAlgorithms) {
    algorithm_->addItem(a == Algorithm::kConvex
                            ? tr("%1 (default)").arg(LearnController::algorithm_title(a))
                            : LearnController::algorithm_title(a),
                        QString::fromLatin1(to_string(a).data(), to_string(a).size()));
  }
  connect(algorithm_, &QComboBox::currentIndexChanged, this, [this] {
    if (updating_ || !doc_) return;
    LearnSettings s = doc_->data().settings.learning;
    s.algorithm = algorithm_->currentData().toString();
    doc_->undo_stack()->push(
        new ChangeLearnSettings(doc_, s, tr("Choose %1").arg(algorithm_->currentText())));
  });
  form->addRow(tr("Algorithm"), algorithm_);
  max_iter_ = new QSpinBox;
  max_iter_->setObjectName(QStringLiteral("LearnMaxIterations"));
  max_iter_->setRange(1, 1000);
  connect(max_iter_, &QSpinBox::valueChanged, this, [this](int v) {
    if (updating_ || !doc_) return;
    LearnSettings s = doc_->data().settings.learning;
    s.max_iterations = v;
    doc_->undo_stack()->push(
        new ChangeLearnSettings(doc_, s, tr("Change learning iterations"), true));
  });
  form->addRow(tr("At most"), max_iter_);
  max_iter_->setSuffix(tr(" iterations"));
  style_name_ = new QLineEdit(tr("learned style"));
  style_name_->setObjectName(QStringLiteral("LearnStyleName"));
  form->addRow(tr("Style name"), style_name_);
  warm_ = new QCheckBox(tr("Re-learn warm: keep the policies found so far"));
  warm_->setObjectName(QStringLiteral("LearnWarm"));
  warm_->setChecked(true);
  warm_->setToolTip(
      tr("When only examples were added since the last Learn, continue that "
         "learner: its discovered policies are kept and only the new examples' "
         "feature expectations are computed."));
  form->addRow(warm_);
  return box;
}

QWidget* LearningDock::make_buttons() {
  auto* row = new QWidget;
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  learn_button_ = new QPushButton(tr("Learn"));
  learn_button_->setObjectName(QStringLiteral("LearnButton"));
  cancel_button_ = new QPushButton(tr("Cancel"));
  cancel_button_->setObjectName(QStringLiteral("LearnCancel"));
  compare_button_ = new QPushButton(tr("Compare algorithms"));
  compare_button_->setObjectName(QStringLiteral("LearnCompare"));
  compare_button_->setToolTip(
      tr("Learn with Convex AL, projection AL and max-margin AL in "
         "turn and plot their curves together (no style is added)."));
  connect(learn_button_, &QPushButton::clicked, this, &LearningDock::learn);
  connect(cancel_button_, &QPushButton::clicked, this, &LearningDock::cancel);
  connect(compare_button_, &QPushButton::clicked, this, &LearningDock::compare);
  h->addWidget(learn_button_);
  h->addWidget(cancel_button_);
  h->addWidget(compare_button_);
  return row;
}

void LearningDock::set_document(ProjectDocument* doc) {
  if (doc_) disconnect(doc_, nullptr, this, nullptr);
  learn_->drop();  // nothing of the old project's learning comes back into the new one
  doc_ = doc;
  described_.clear();
  describe_errors_.clear();
  describing_.clear();
  plot_->clear();
  curves_.clear();
  results_->clear();
  if (!doc) return;
  connect(doc, &ProjectDocument::settings_changed, this, [this] { refresh_features(); });
  connect(doc, &ProjectDocument::section_changed, this, [this](Section s) {
    if (s != Section::styles) refresh_scenarios();
  });
  refresh_scenarios();
  set_status(scenario_->count() ? tr("Ready.") : examples_->text());
}

void LearningDock::set_style_name(const QString& name) { style_name_->setText(name); }

ProjectLearnJob LearningDock::job() const {
  ProjectLearnJob j;
  const ProjectData& d = doc_->data();
  j.motion_library = d.motion_library;
  j.environments = d.environments;
  for (const ProjectItem& e : d.examples) {
    if (!d.settings.learning.examples_off.contains(e.name)) j.examples.push_back(e);
  }
  j.scenario = scenario();
  LearnRequest& r = j.request;
  for (const QString& f : checked_features()) r.features.push_back(f.toStdString());
  for (const QString& f : feature_order()) r.priority.push_back(f.toStdString());
  Result<Algorithm> a = parse_algorithm(d.settings.learning.algorithm.toStdString());
  r.algorithm = a ? *a : Algorithm::kConvex;
  r.max_iterations = d.settings.learning.max_iterations;
  r.warm = warm_->isChecked();
  r.label = LearnController::algorithm_title(r.algorithm);
  return j;
}

void LearningDock::learn() {
  if (!doc_) return;
  if (scenario().isEmpty()) {
    set_status(examples_->text(), true);
    return;
  }
  if (!described_.contains(scenario())) {
    set_status(tr("The scenario's features are not known yet (it is being built); try again "
                  "in a moment."),
               true);
    return;
  }
  comparing_ = false;
  learning_name_ = style_name_->text();
  learning_scenario_ = scenario();
  const ProjectLearnJob j = job();
  plot_->clear();
  curves_.clear();
  results_->clear();
  progress_->setRange(0, j.request.max_iterations);
  progress_->setValue(0);
  set_status(tr("Learning…"));
  learn_->learn(j);
}

void LearningDock::compare() {
  if (!doc_ || scenario().isEmpty() || !described_.contains(scenario())) {
    learn();  // says what is missing
    return;
  }
  comparing_ = true;
  const ProjectLearnJob j = job();
  plot_->clear();
  curves_.clear();
  results_->clear();
  progress_->setRange(0, j.request.max_iterations);
  progress_->setValue(0);
  set_status(tr("Comparing algorithms…"));
  learn_->compare(j, {std::begin(kAlgorithms), std::end(kAlgorithms)});
}

void LearningDock::cancel() {
  if (!learn_->busy()) return;
  learn_->cancel();
  set_status(tr("Cancelling (the solve in progress stops at its next pass)…"));
}

void LearningDock::on_progress(const LearnProgress& p) {
  if (!curves_.contains(p.curve)) curves_[p.curve] = plot_->add_curve(p.curve);
  plot_->add_point(curves_[p.curve], p.iteration, p.best_distance);
  progress_->setValue(std::min(progress_->maximum(), progress_->value() + 1));
  set_status(tr("%1: iteration %2, best distance %3, %4 solves%5")
                 .arg(p.curve)
                 .arg(p.iteration)
                 .arg(p.best_distance, 0, 'g', 4)
                 .arg(p.solves)
                 .arg(p.certified ? tr(", certified") : QString()));
}

namespace {

QString outcome_line(const LearnOutcome& o) {
  QString line =
      QObject::tr(
          "%1: distance %2 after %3 iterations (best at %4), %5 solves, %6 s; "
          "%7 (stop: %8)")
          .arg(o.curve)
          .arg(o.distance, 0, 'g', 4)
          .arg(o.iterations)
          .arg(o.best_iteration)
          .arg(o.solves)
          .arg(o.seconds, 0, 'f', 1)
          .arg(o.certified ? QObject::tr("certified nearest") : QObject::tr("not certified"))
          .arg(o.stop);
  if (o.warm) {
    line += QObject::tr("; warm: kept %n discovered polic(ies)", nullptr, o.kept_policies);
  }
  return line;
}

}  // namespace

void LearningDock::on_finished(const LearnOutcome& o) {
  if (!o.ok) {
    set_status(o.cancelled && o.message.isEmpty() ? tr("Cancelled.") : o.message, true);
    if (!comparing_) emit learned(o);
    return;
  }
  QString line = outcome_line(o);
  const QString cancelled = tr("Cancelled after %1 ms, keeping the best so far. ")
                                .arg(learn_->last_cancel_latency_ms(), 0, 'f', 0);
  if (comparing_) {
    if (o.cancelled) line = cancelled + line;
    results_->setText(results_->text().isEmpty() ? line
                                                 : results_->text() + QLatin1Char('\n') + line);
    set_status(learn_->busy() ? tr("Comparing algorithms…") : tr("Compared."));
    return;
  }
  if (doc_) {
    const QString name = unique_style_name(doc_->data(), learning_name_);
    doc_->undo_stack()->push(new AddStyle(doc_, style_entry(o, name, learning_scenario_)));
    line = tr("Added style \"%1\". %2").arg(name, line);
  }
  if (o.cancelled) line = cancelled + line;
  set_status(line);
  emit learned(o);
}

void LearningDock::on_busy(bool busy) {
  learn_button_->setEnabled(!busy);
  compare_button_->setEnabled(!busy);
  cancel_button_->setEnabled(busy);
}

void LearningDock::set_status(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

QString LearningDock::status_text() const { return status_->text(); }

}  // namespace styleirl::studio
