#include "app/studio/preview_dock.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>

namespace styleirl::studio {

QString blend_label(const BlendChoice& blend) {
  double sum = 0;
  for (double c : blend.coefficients) sum += c;
  QStringList parts;
  for (qsizetype i = 0; i < blend.styles.size(); ++i) {
    parts << QStringLiteral("%1 %2%")
                 .arg(blend.styles[i])
                 .arg(sum > 0 ? 100.0 * blend.coefficients[static_cast<size_t>(i)] / sum : 0.0, 0,
                      'f', 0);
  }
  return PreviewDock::tr("blend of %1").arg(parts.join(QStringLiteral(", ")));
}

PreviewDock::PreviewDock(PreviewController* controller, QWidget* parent)
    : QDockWidget(tr("Preview"), parent), controller_(controller) {
  setObjectName(QStringLiteral("PreviewDock"));
  auto* body = new QWidget(this);
  auto* form = new QFormLayout(body);
  style_ = new QComboBox(body);
  style_->setObjectName(QStringLiteral("PreviewStyle"));
  start_ = new QComboBox(body);
  start_->setObjectName(QStringLiteral("PreviewStart"));
  status_ = new QLabel(body);
  status_->setObjectName(QStringLiteral("PreviewStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(tr("Style"), style_);
  form->addRow(tr("Start"), start_);
  form->addRow(status_);
  setWidget(body);
  connect(style_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_) request();
  });
  connect(start_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_) request();
  });
  connect(controller_, &PreviewController::previewed, this, &PreviewDock::show_result);
  connect(controller_, &PreviewController::failed, this, &PreviewDock::show_failure);
  connect(controller_, &PreviewController::busy_changed, this, [this](bool busy) {
    if (busy) status_->setText(tr("Solving…"));
  });
}

void PreviewDock::set_document(ProjectDocument* doc) {
  doc_ = doc;
  environment_ = -1;
  controller_->clear();
  fill_styles();
  status_->clear();
}

void PreviewDock::fill_styles() {
  const QSignalBlocker block(style_);
  style_->clear();
  if (!doc_) return;
  for (const ProjectItem& s : doc_->data().styles) {
    style_->addItem(
        QStringLiteral("%1 (%2)").arg(s.name, s.json.value(QLatin1String("scenario")).toString()),
        s.name);
  }
}

void PreviewDock::set_environment(int row) {
  if (!doc_ || row < 0 || row >= doc_->data().environments.size()) return;
  environment_ = row;
  const ProjectItem& env_item = doc_->data().environments[row];
  Result<Environment> env = environment_of(env_item);
  {
    const QSignalBlocker block(start_);
    start_->clear();
    if (env) {
      for (size_t i = 0; i < env->starts.size(); ++i) {
        const StartPose& p = env->starts[i];
        start_->addItem(env->kind == ScenarioKind::kMap
                            ? tr("%1: x %2, z %3, heading %4°")
                                  .arg(i + 1)
                                  .arg(p.x, 0, 'f', 1)
                                  .arg(p.z, 0, 'f', 1)
                                  .arg(p.heading_deg, 0, 'f', 0)
                            : tr("%1: direction %2°").arg(i + 1).arg(p.direction_deg, 0, 'f', 0));
      }
    }
  }
  // Keep the style when it is of this scenario, else take the first that is.
  const QString scenario = env_item.json.value(QLatin1String("scenario")).toString();
  const QVector<ProjectItem>& styles = doc_->data().styles;
  const int current = style_->currentIndex();
  if (current < 0 || current >= styles.size() ||
      styles[current].json.value(QLatin1String("scenario")).toString() != scenario) {
    for (qsizetype i = 0; i < styles.size(); ++i) {
      if (styles[i].json.value(QLatin1String("scenario")).toString() == scenario) {
        const QSignalBlocker block(style_);
        style_->setCurrentIndex(static_cast<int>(i));
        break;
      }
    }
  }
  request();
}

void PreviewDock::refresh_styles() {
  const QString current = style_name();
  fill_styles();
  const QSignalBlocker block(style_);
  style_->setCurrentIndex(std::max(0, style_->findData(current)));
}

bool PreviewDock::select_style(const QString& name) {
  const int i = style_->findData(name);
  if (i < 0) return false;
  if (i == style_->currentIndex()) return true;
  style_->setCurrentIndex(i);  // requests
  return true;
}

bool PreviewDock::select_start(int start) {
  if (start < 0 || start >= start_->count()) return false;
  start_->setCurrentIndex(start);
  return true;
}

QString PreviewDock::environment_name() const {
  if (!doc_ || environment_ < 0 || environment_ >= doc_->data().environments.size()) return {};
  return doc_->data().environments[environment_].name;
}

QString PreviewDock::style_name() const { return style_->currentData().toString(); }
int PreviewDock::start() const { return std::max(0, start_->currentIndex()); }
QString PreviewDock::status_text() const { return status_->text(); }

bool PreviewDock::make_spec(PreviewSpec& spec, QString* problem) const {
  if (!doc_ || environment_ < 0 || style_->currentIndex() < 0) return false;
  const ProjectData& d = doc_->data();
  if (blend_) return make_blend_spec(*blend_, spec, problem);
  const ProjectItem* style_item = nullptr;
  for (const ProjectItem& s : d.styles) {
    if (s.name == style_name()) style_item = &s;
  }
  if (!style_item) return false;
  Result<StyleEntry> style = style_of(*style_item);
  if (!style) {
    *problem = QString::fromStdString(style.error());
    return false;
  }
  spec.environment = d.environments[environment_];
  spec.styles = {*style};
  spec.coefficients = {1.0};
  spec.start = start();
  spec.label = tr("%1 in %2").arg(style_item->name, spec.environment.name);
  spec.style = style_item->name;
  add_examples(spec);
  return true;
}

void PreviewDock::set_blend(const std::optional<BlendChoice>& blend, bool queue) {
  blend_ = blend;
  request(queue ? PreviewController::Mode::queue : PreviewController::Mode::supersede);
}

bool PreviewDock::make_blend_spec(const BlendChoice& blend, PreviewSpec& spec,
                                  QString* problem) const {
  const ProjectData& d = doc_->data();
  for (const QString& name : blend.styles) {
    for (const ProjectItem& s : d.styles) {
      if (s.name != name) continue;
      Result<StyleEntry> style = style_of(s);
      if (!style) {
        *problem = QString::fromStdString(style.error());
        return false;
      }
      spec.styles.push_back(*style);
    }
  }
  if (spec.styles.size() != static_cast<size_t>(blend.styles.size())) return false;
  spec.environment = d.environments[environment_];
  spec.coefficients = blend.coefficients;
  spec.start = start();
  spec.label = tr("%1 in %2").arg(blend_label(blend), spec.environment.name);
  add_examples(spec);
  return true;
}

void PreviewDock::add_examples(PreviewSpec& spec) const {
  for (const ProjectItem& e : doc_->data().examples) {
    QString of_style;
    Result<ScenarioExample> ex = example_of(e, &of_style);
    if (ex && ex->environment == spec.environment.name.toStdString()) {
      spec.examples.push_back({e.name, of_style, std::move(*ex)});
    }
  }
}

void PreviewDock::request(PreviewController::Mode mode) {
  PreviewSpec spec;
  QString why;
  if (!make_spec(spec, &why)) {
    if (!why.isEmpty()) show_failure(why);
    return;
  }
  controller_->request(spec, mode);
}

void PreviewDock::show_result(const PreviewResultPtr& r) {
  QString text =
      tr("%1: %2 states; %3solved in %4 s (%5 sweeps), baked in %6 s")
          .arg(r->label)
          .arg(r->mdp->mdp().num_states())
          .arg(r->built ? tr("built in %1 s, ").arg(r->build_seconds, 0, 'f', 2) : QString())
          .arg(r->solve_seconds, 0, 'f', 2)
          .arg(r->solve_iterations)
          .arg(r->bake_seconds, 0, 'f', 2);
  const int examples = static_cast<int>(r->example_paths.size() + r->example_problems.size());
  if (examples > 0) {
    text += tr("; %1 of %2 examples here replay").arg(r->example_paths.size()).arg(examples);
  }
  status_->setStyleSheet(QString());
  status_->setText(text);
}

void PreviewDock::show_failure(const QString& message) {
  status_->setStyleSheet(QStringLiteral("QLabel { color: #a03000; }"));
  status_->setText(message);
  emit problem(message);
}

}  // namespace styleirl::studio
