#include "app/studio/blend_dock.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QUndoStack>
#include <QVBoxLayout>

#include "app/studio/add_item.h"

namespace styleirl::studio {

BlendDock::BlendDock(PreviewController* controller, QWidget* parent)
    : QDockWidget(tr("Blend"), parent), controller_(controller) {
  qRegisterMetaType<std::optional<BlendChoice>>();
  setObjectName(QStringLiteral("BlendDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  on_ = new QCheckBox(tr("Preview the blend"), body);
  on_->setObjectName(QStringLiteral("BlendOn"));
  body_layout_ = layout;
  save_ = new QPushButton(tr("Save Blend as Style…"), body);
  layout->addWidget(on_);
  layout->addWidget(save_);
  layout->addStretch(1);
  setWidget(body);
  connect(on_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_) return;
    BlendState s = state_;
    s.on = on;
    edit(s, on ? tr("Preview blend") : tr("Stop previewing blend"));
  });
  connect(save_, &QPushButton::clicked, this, &BlendDock::save_clicked);
}

void BlendDock::set_document(ProjectDocument* doc) {
  if (doc_) disconnect(doc_, nullptr, this, nullptr);
  doc_ = doc;
  state_ = {};
  if (doc_) {
    connect(doc_, &ProjectDocument::section_changed, this, [this](Section s) {
      if (s == Section::styles) rebuild();
    });
  }
  rebuild();
}

void BlendDock::rebuild() {
  delete rows_widget_;
  rows_.clear();
  rows_widget_ = new QWidget(widget());
  rows_layout_ = new QVBoxLayout(rows_widget_);
  rows_layout_->setContentsMargins(0, 0, 0, 0);
  body_layout_->insertWidget(1, rows_widget_);
  if (!doc_) return;
  for (const ProjectItem& item : doc_->data().styles) {
    const QString name = item.name;
    Row row{name, new QCheckBox(name, rows_widget_), new QSlider(Qt::Horizontal, rows_widget_),
            new QLabel(rows_widget_)};
    row.chooser->setObjectName(QStringLiteral("BlendStyle_%1").arg(name));
    row.slider->setObjectName(QStringLiteral("BlendSlider_%1").arg(name));
    row.slider->setRange(0, 100);
    row.value->setMinimumWidth(32);
    auto* line = new QHBoxLayout;
    line->addWidget(row.chooser, 2);
    line->addWidget(row.slider, 3);
    line->addWidget(row.value);
    rows_layout_->addLayout(line);
    connect(row.chooser, &QCheckBox::toggled, this, [this, name](bool on) {
      if (updating_) return;
      BlendState s = state_;
      s.chosen.removeAll(name);
      if (on) s.chosen << name;
      edit(s, on ? tr("Blend in %1").arg(name) : tr("Blend out %1").arg(name));
    });
    QSlider* slider = row.slider;
    connect(slider, &QSlider::sliderPressed, this, [this] { drag_start_ = state_; });
    connect(slider, &QSlider::valueChanged, this, [this, name, slider](int v) {
      if (updating_) return;
      BlendState s = state_;
      s.values[name] = v;
      if (slider->isSliderDown()) {
        apply_state(s);  // live; the release pushes the drag as one step
      } else {
        edit(s, tr("Blend %1").arg(name), name);
      }
    });
    connect(slider, &QSlider::sliderReleased, this, [this, name] {
      if (drag_start_ == state_ || !doc_) return;
      doc_->undo_stack()->push(
          new ChangeBlend(this, drag_start_, state_, QString(), tr("Blend %1").arg(name)));
    });
    rows_.push_back(row);
  }
  show_state();
}

void BlendDock::edit(const BlendState& after, const QString& text, const QString& slider) {
  if (after == state_) return;
  if (!doc_) {
    apply_state(after);
    return;
  }
  // The first redo() applies it.
  doc_->undo_stack()->push(new ChangeBlend(this, state_, after, slider, text));
}

void BlendDock::apply_state(const BlendState& state) {
  if (state == state_) {
    show_state();
    return;
  }
  const bool slider_moved = state.on && state_.on && state.chosen == state_.chosen;
  state_ = state;
  show_state();
  emit blend_changed(choice(), slider_moved);
}

void BlendDock::show_state() {
  updating_ = true;
  on_->setChecked(state_.on);
  for (const Row& r : rows_) {
    r.chooser->setChecked(state_.chosen.contains(r.style));
    if (!r.slider->isSliderDown()) r.slider->setValue(state_.values.value(r.style, 0));
    r.value->setText(QString::number(state_.values.value(r.style, 0)));
    r.slider->setEnabled(state_.chosen.contains(r.style));
  }
  updating_ = false;
}

std::optional<BlendChoice> BlendDock::choice() const {
  if (!state_.on || !doc_) return std::nullopt;
  BlendChoice c;
  double sum = 0;
  for (const ProjectItem& item : doc_->data().styles) {  // the project's order
    if (!state_.chosen.contains(item.name)) continue;
    c.styles << item.name;
    c.coefficients.push_back(state_.values.value(item.name, 0));
    sum += c.coefficients.back();
  }
  if (c.styles.isEmpty() || sum <= 0) return std::nullopt;
  return c;
}

QSlider* BlendDock::slider(const QString& style) const {
  for (const Row& r : rows_) {
    if (r.style == style) return r.slider;
  }
  return nullptr;
}

QCheckBox* BlendDock::chooser(const QString& style) const {
  for (const Row& r : rows_) {
    if (r.style == style) return r.chooser;
  }
  return nullptr;
}

bool BlendDock::save_as_style(const QString& name, QString* error) {
  const std::optional<BlendChoice> c = choice();
  const PreviewResultPtr& r = controller_->current();
  if (!doc_ || !c || !r || controller_->busy() || !r->label.startsWith(blend_label(*c))) {
    *error = tr("Preview the blend and let it solve before saving it as a style");
    return false;
  }
  QJsonArray features, weights, blended;
  for (const FeatureInfo& f : r->mdp->features()) features.append(QString::fromStdString(f.name));
  for (double w : r->weights) weights.append(w);
  for (qsizetype i = 0; i < c->styles.size(); ++i) {
    blended.append(QJsonObject{{QStringLiteral("style"), c->styles[i]},
                               {QStringLiteral("share"), c->coefficients[static_cast<size_t>(i)]}});
  }
  const QString unique = unused_name(doc_->data().styles, name);
  const QJsonObject style{
      {QStringLiteral("name"), unique},
      {QStringLiteral("scenario"), QString::fromLatin1(scenario_kind_name(r->mdp->kind()))},
      {QStringLiteral("features"), features},
      {QStringLiteral("weights"), weights},
      {QStringLiteral("blended_from"), blended}};
  doc_->undo_stack()->push(new AddItem(doc_, Section::styles, {unique, style},
                                       tr("Save blend as style %1").arg(unique)));
  return true;
}

void BlendDock::save_clicked() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("Save Blend as Style"), tr("Style name:"),
                                             QLineEdit::Normal, tr("blend"), &ok);
  if (!ok || name.trimmed().isEmpty()) return;
  QString error;
  if (!save_as_style(name.trimmed(), &error)) emit problem(error);
}

}  // namespace styleirl::studio
