#include "app/studio/example_edit_panel.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>

#include "app/studio/edit_examples.h"

namespace styleirl::studio {

ExampleEditPanel::ExampleEditPanel(MdpFor mdp_for, QWidget* parent)
    : QWidget(parent), mdp_for_(std::move(mdp_for)) {
  setObjectName(QStringLiteral("ExampleEditPanel"));
  title_ = new QLabel(this);
  title_->setWordWrap(true);
  first_ = new QSpinBox(this);
  first_->setObjectName(QStringLiteral("TrimFirst"));
  last_ = new QSpinBox(this);
  last_->setObjectName(QStringLiteral("TrimLast"));
  trim_ = new QPushButton(tr("Trim"), this);
  trim_->setObjectName(QStringLiteral("TrimExample"));
  trim_->setToolTip(tr("Keep only these clips: drop the others at the start and the end"));
  split_ = new QSpinBox(this);
  split_->setObjectName(QStringLiteral("SplitAfter"));
  split_button_ = new QPushButton(tr("Split"), this);
  split_button_->setObjectName(QStringLiteral("SplitExample"));
  split_button_->setToolTip(tr("Cut the example in two after this clip"));
  range_ = new QLabel(this);
  range_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("ExampleEditStatus"));
  status_->setWordWrap(true);

  auto* keep = new QHBoxLayout;
  keep->addWidget(first_);
  keep->addWidget(new QLabel(tr("to"), this));
  keep->addWidget(last_);
  keep->addWidget(trim_);
  auto* cut = new QHBoxLayout;
  cut->addWidget(split_);
  cut->addWidget(split_button_);
  auto* form = new QFormLayout(this);
  form->setContentsMargins(4, 4, 4, 4);
  form->addRow(title_);
  form->addRow(tr("Keep clips"), keep);
  form->addRow(range_);
  form->addRow(tr("Split after clip"), cut);
  form->addRow(status_);

  auto show_range = [this] {
    const int a = first_->value(), b = last_->value();
    if (clips_.isEmpty() || a < 1 || b > clips_.size()) return range_->clear();
    range_->setText(a > b ? tr("(from is after to)")
                          : tr("%1 … %2").arg(clips_[a - 1], clips_[b - 1]));
  };
  connect(first_, &QSpinBox::valueChanged, this, show_range);
  connect(last_, &QSpinBox::valueChanged, this, show_range);
  connect(trim_, &QPushButton::clicked, this, &ExampleEditPanel::trim);
  connect(split_button_, &QPushButton::clicked, this, &ExampleEditPanel::split);
  refresh();
}

void ExampleEditPanel::set_document(ProjectDocument* doc) {
  if (doc_) disconnect(doc_, nullptr, this, nullptr);
  doc_ = doc;
  row_ = -1;
  pending_.reset();
  status_->clear();
  if (doc_) {
    connect(doc_, &ProjectDocument::section_changed, this, [this](Section s) {
      if (s == Section::examples) refresh();
    });
  }
  refresh();
}

void ExampleEditPanel::set_row(int row) {
  if (row != row_) status_->clear();
  row_ = row;
  refresh();
}

void ExampleEditPanel::refresh() {
  const bool valid = doc_ && row_ >= 0 && row_ < doc_->data().examples.size();
  clips_.clear();
  if (valid) {
    for (const QJsonValue& c :
         doc_->data().examples[row_].json.value(QLatin1String("clips")).toArray()) {
      clips_ << c.toString();
    }
  }
  const int n = static_cast<int>(clips_.size());
  title_->setText(valid ? tr("%1: %n clip(s)", nullptr, n).arg(doc_->data().examples[row_].name)
                        : tr("Select an example to trim or split it."));
  const QSignalBlocker b1(first_), b2(last_), b3(split_);
  first_->setRange(1, std::max(1, n));
  last_->setRange(1, std::max(1, n));
  first_->setValue(1);
  last_->setValue(std::max(1, n));
  split_->setRange(1, std::max(1, n - 1));
  split_->setValue(std::max(1, n / 2));
  for (QWidget* w : std::initializer_list<QWidget*>{first_, last_, trim_}) w->setEnabled(n > 0);
  split_->setEnabled(n > 1);
  split_button_->setEnabled(n > 1);
  range_->setText(n > 0 ? tr("%1 … %2").arg(clips_.front(), clips_.back()) : QString());
}

bool ExampleEditPanel::trim() {
  if (clips_.isEmpty()) return false;
  const int first = first_->value() - 1, last = last_->value();
  if (first >= last) {
    show_status(tr("Keep at least one clip: 'from' is after 'to'."), true);
    return false;
  }
  if (first == 0 && last == clips_.size()) {
    show_status(tr("That keeps every clip: nothing to trim."), true);
    return false;
  }
  return run({doc_->data().examples[row_].name, false, first, last, 0});
}

bool ExampleEditPanel::split() {
  if (clips_.size() < 2) return false;
  return run({doc_->data().examples[row_].name, true, 0, 0, split_->value()});
}

bool ExampleEditPanel::run(const Edit& e) {
  if (!doc_) return false;
  const QVector<ProjectItem>& items = doc_->data().examples;
  int row = -1;
  for (qsizetype i = 0; i < items.size(); ++i) {
    if (items[i].name == e.example) row = static_cast<int>(i);
  }
  if (row < 0) {
    show_status(tr("The example '%1' is gone.").arg(e.example), true);
    return false;
  }
  const QString env = items[row].json.value(QLatin1String("environment")).toString();
  const ScenarioMdpPtr mdp = mdp_for_(env);
  if (!mdp) {
    pending_ = e;
    show_status(
        tr("Building %1 to replay the example; the edit is made when it is built…").arg(env));
    emit need_environment(env);
    return true;
  }
  QString error;
  QUndoCommand* c = e.split ? split_example(doc_, row, *mdp, {e.at}, &error)
                            : trim_example(doc_, row, *mdp, e.first, e.last, &error);
  if (!c) {
    show_status(error, true);
    return false;
  }
  const QString text = c->text();
  doc_->undo_stack()->push(c);
  row_ = row;
  refresh();
  show_status(tr("%1 (undo with Ctrl+Z).").arg(text));
  emit edited(row);
  return true;
}

void ExampleEditPanel::mdp_ready() {
  if (!pending_ || !doc_) return;
  const Edit e = *pending_;
  for (const ProjectItem& item : doc_->data().examples) {
    if (item.name != e.example) continue;
    if (!mdp_for_(item.json.value(QLatin1String("environment")).toString())) return;
  }
  pending_.reset();
  run(e);
}

void ExampleEditPanel::show_status(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("QLabel { color: #a03000; }") : QString());
  status_->setText(text);
}

QString ExampleEditPanel::status_text() const { return status_->text(); }

}  // namespace styleirl::studio
