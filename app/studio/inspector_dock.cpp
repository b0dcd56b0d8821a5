#include "app/studio/inspector_dock.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QScrollArea>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/studio/change_settings.h"
#include "app/studio/project_document.h"

namespace styleirl::studio {

namespace {

QString value_text(const QJsonValue& v) {
  if (v.isString()) return v.toString();
  if (v.isDouble()) return QString::number(v.toDouble());
  if (v.isBool()) return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
  if (v.isArray())
    return QString::fromUtf8(QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact));
  if (v.isObject()) {
    return QString::fromUtf8(QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact));
  }
  return {};
}

}  // namespace

InspectorDock::InspectorDock(QWidget* parent) : QDockWidget(tr("Inspector"), parent) {
  setObjectName(QStringLiteral("InspectorDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  item_view_ = new QTreeWidget(body);
  item_view_->setColumnCount(2);
  item_view_->setHeaderLabels({tr("Property"), tr("Value")});
  item_view_->setRootIsDecorated(false);
  layout->addWidget(item_view_, 1);
  layout->addWidget(make_settings_box());
  setWidget(body);
  setEnabled(false);
}

QWidget* InspectorDock::make_settings_box() {
  auto* box = new QGroupBox(tr("Project settings"), this);
  auto* form = new QFormLayout(box);
  grid_cell_ = new QDoubleSpinBox(box);
  grid_cell_->setRange(0.05, 10);
  grid_cell_->setSingleStep(0.05);
  grid_cell_->setSuffix(tr(" m"));
  speed_ = new QDoubleSpinBox(box);
  speed_->setRange(0.05, 4);
  speed_->setSingleStep(0.1);
  speed_->setSuffix(tr("×"));
  seed_ = new QSpinBox(box);
  seed_->setRange(0, 2147483647);
  clips_ = new QSpinBox(box);
  clips_->setRange(1, 1000);
  shadows_ = new QCheckBox(tr("Shadows"), box);
  form->addRow(tr("Grid cell"), grid_cell_);
  form->addRow(tr("Playback speed"), speed_);
  form->addRow(tr("Wander seed"), seed_);
  form->addRow(tr("Wander clips"), clips_);
  form->addRow(QString(), shadows_);
  auto settings = [this] { return doc_ ? doc_->data().settings : ProjectSettings{}; };
  connect(grid_cell_, &QDoubleSpinBox::valueChanged, this, [=, this](double v) {
    ProjectSettings s = settings();
    s.grid_cell_m = v;
    edit(kGridCell, tr("Change grid cell"), s);
  });
  connect(speed_, &QDoubleSpinBox::valueChanged, this, [=, this](double v) {
    ProjectSettings s = settings();
    s.playback_speed = v;
    edit(kSpeed, tr("Change playback speed"), s);
  });
  connect(seed_, &QSpinBox::valueChanged, this, [=, this](int v) {
    ProjectSettings s = settings();
    s.wander_seed = v;
    edit(kSeed, tr("Change wander seed"), s);
  });
  connect(clips_, &QSpinBox::valueChanged, this, [=, this](int v) {
    ProjectSettings s = settings();
    s.wander_clips = v;
    edit(kClips, tr("Change wander length"), s);
  });
  connect(shadows_, &QCheckBox::toggled, this, [=, this](bool v) {
    ProjectSettings s = settings();
    s.shadows = v;
    edit(kShadows, v ? tr("Show shadows") : tr("Hide shadows"), s);
  });
  return box;
}

void InspectorDock::add_panel(QWidget* panel) {
  // The entry's properties, the panel and the settings scroll together, so that they never make
  // the window taller than the screen.
  QWidget* old = widget();
  auto* layout = static_cast<QVBoxLayout*>(old->layout());
  layout->insertWidget(1, panel);
  item_view_->setMinimumHeight(110);
  layout->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(old);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  setWidget(scroll);
}

void InspectorDock::set_document(ProjectDocument* doc) {
  if (doc_) disconnect(doc_, nullptr, this, nullptr);
  doc_ = doc;
  setEnabled(doc != nullptr);
  show_item(QString(), {});
  if (!doc) return;
  connect(doc, &ProjectDocument::settings_changed, this, &InspectorDock::show_settings);
  show_settings(doc->data().settings);
}

void InspectorDock::show_settings(const ProjectSettings& s) {
  updating_ = true;
  grid_cell_->setValue(s.grid_cell_m);
  speed_->setValue(s.playback_speed);
  seed_->setValue(s.wander_seed);
  clips_->setValue(s.wander_clips);
  shadows_->setChecked(s.shadows);
  updating_ = false;
}

void InspectorDock::edit(int setting_id, const QString& text, ProjectSettings s) {
  if (updating_ || !doc_ || s == doc_->data().settings) return;
  doc_->undo_stack()->push(new ChangeSettings(doc_.data(), s, setting_id, text));
}

void InspectorDock::show_item(const QString& title, const QJsonObject& json) {
  item_view_->clear();
  if (!title.isEmpty()) item_view_->setHeaderLabels({title, tr("Value")});
  for (auto it = json.begin(); it != json.end(); ++it) {
    new QTreeWidgetItem(item_view_, {it.key(), value_text(it.value())});
  }
  item_view_->resizeColumnToContents(0);
}

}  // namespace styleirl::studio
