#include "app/studio/environment_editor.h"

#include <QAction>
#include <QMenu>
#include <QSettings>

#include "app/studio/add_item.h"
#include "app/studio/edit_environment.h"
#include "app/studio/scenario_items.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

namespace {

const char* kSnapKey = "edit/snap_to_grid";

QString kind_title(ScenarioKind kind) {
  switch (kind) {
    case ScenarioKind::kMap:
      return EnvironmentEditor::tr("&Map");
    case ScenarioKind::kNavigation:
      return EnvironmentEditor::tr("&Navigation");
    case ScenarioKind::kBombardment:
      return EnvironmentEditor::tr("&Bombardment Corridor");
    case ScenarioKind::kFloor:
      return EnvironmentEditor::tr("Falling &Floor");
  }
  return {};
}

}  // namespace

EnvironmentEditor::EnvironmentEditor(ViewportWidget* viewport, QObject* parent)
    : QObject(parent), viewport_(viewport) {
  qRegisterMetaType<EnvItemRef>();
  snap_ = QSettings().value(QLatin1String(kSnapKey), true).toBool();
  viewport_->installEventFilter(this);
  viewport_->set_scene_decorator([this](render::Scene& s) { decorate(s); });
}

void EnvironmentEditor::set_document(ProjectDocument* doc) {
  if (doc_) disconnect(doc_, nullptr, this, nullptr);
  doc_ = doc;
  row_ = -1;
  env_.reset();
  drag_.reset();
  drag_env_.reset();
  placing_ = EnvPart::none;
  select({});
  if (doc)
    connect(doc, &ProjectDocument::section_changed, this, &EnvironmentEditor::on_section_changed);
  emit environment_changed();
}

void EnvironmentEditor::set_environment(int row) {
  const bool same = row == row_;
  row_ = row;
  env_.reset();
  drag_.reset();
  drag_env_.reset();
  if (doc_ && row >= 0 && row < doc_->data().environments.size()) {
    Result<Environment> env = environment_of(doc_->data().environments[row]);
    if (env) env_ = std::move(*env);
  }
  if (!same || !env_ || !geometry_of(*env_, selection_)) select({});
  emit environment_changed();
}

void EnvironmentEditor::on_section_changed(Section s) {
  if (s != Section::environments || !doc_) return;
  const int n = static_cast<int>(doc_->data().environments.size());
  if (n == 0) {
    set_environment(-1);
    return;
  }
  emit show_row(std::clamp(row_, 0, n - 1));
}

QJsonObject EnvironmentEditor::document_json() const {
  if (!doc_ || row_ < 0 || row_ >= doc_->data().environments.size()) return {};
  return doc_->data().environments[row_].json;
}

void EnvironmentEditor::select(EnvItemRef ref) {
  if (env_ && !geometry_of(*env_, ref)) ref = {};
  if (!env_) ref = {};
  if (ref == selection_) return;
  selection_ = ref;
  if (ref.valid()) emit status(tr("Selected %1").arg(describe(*env_, ref)));
  emit selection_changed(ref);
  viewport_->update();
}

void EnvironmentEditor::set_snapping(bool on) {
  snap_ = on;
  QSettings().setValue(QLatin1String(kSnapKey), on);
}

double EnvironmentEditor::snap_step() const { return snap_ && env_ ? env_->grid.cell_m : 0.0; }

bool EnvironmentEditor::commit(const Environment& env, EnvItemRef ref, const QString& text,
                               int merge_key) {
  if (!doc_ || !env_ || row_ < 0) return false;
  return commit_json(write_item(doc_->data().environments[row_].json, env, ref), text, merge_key);
}

bool EnvironmentEditor::commit_json(const QJsonObject& json, const QString& text, int merge_key) {
  if (!doc_ || row_ < 0 || row_ >= doc_->data().environments.size()) return false;
  const ProjectItem& item = doc_->data().environments[row_];
  if (json == item.json) return true;
  Result<Environment> checked = check_environment(item.name, json);
  if (!checked) {
    emit problem(tr("Cannot %1: %2").arg(text.toLower(), QString::fromStdString(checked.error())));
    if (env_) show_shapes(*env_);
    emit environment_changed();  // the inspector shows the values that stay
    return false;
  }
  doc_->undo_stack()->push(new EditEnvironment(doc_, row_, {item.name, json}, text, merge_key));
  return true;
}

bool EnvironmentEditor::delete_selection() {
  if (!doc_ || !env_ || !selection_.valid()) return false;
  const QString what = describe(*env_, selection_);
  const QJsonObject json = remove_item(doc_->data().environments[row_].json, selection_);
  const EnvItemRef was = selection_;
  select({});
  if (commit_json(json, tr("Delete %1").arg(what))) return true;
  select(was);
  return false;
}

bool EnvironmentEditor::place(EnvPart part, double x, double z) {
  placing_ = EnvPart::none;
  if (!doc_ || !env_) return false;
  const double step = snap_step();
  const double size = step > 0 ? std::max(0.6, 3 * step) : 0.6;
  // A box's corner on the grid: its centre half a size off a grid line.
  const double h = part == EnvPart::start ? 0.0 : 0.5 * size;
  x = snap(x - h, step) + h;
  z = snap(z - h, step) + h;
  EnvItemRef added;
  const QJsonObject json =
      add_item(doc_->data().environments[row_].json, *env_, part, x, z, size, &added);
  if (!added.valid()) {
    emit problem(tr("Cannot add a goal: this environment has one"));
    return false;
  }
  const QString what = part == EnvPart::obstacle ? tr("Add obstacle")
                       : part == EnvPart::start  ? tr("Add start")
                                                 : tr("Add goal");
  if (!commit_json(json, what)) return false;
  select(added);  // the section change re-read the environment
  return true;
}

void EnvironmentEditor::begin_placing(EnvPart part) {
  placing_ = env_ && env_->kind != ScenarioKind::kNavigation ? part : EnvPart::none;
  if (placing_ != EnvPart::none) {
    emit status(tr("Click the ground to place the %1 (Escape cancels)")
                    .arg(part == EnvPart::obstacle ? tr("obstacle")
                         : part == EnvPart::start  ? tr("start")
                                                   : tr("goal")));
  } else if (part != EnvPart::none) {
    emit problem(tr("This environment has no ground to place items on"));
  }
}

bool EnvironmentEditor::new_environment(ScenarioKind kind) {
  if (!doc_) return false;
  const QVector<ProjectItem>& envs = doc_->data().environments;
  QJsonObject like;
  for (const ProjectItem& e : envs) {
    if (e.json.value(QLatin1String("scenario")).toString() == scenario_kind_name(kind)) {
      like = e.json;
      break;
    }
  }
  const QString name =
      unused_name(envs, QStringLiteral("new %1").arg(QLatin1String(scenario_kind_name(kind))));
  const QJsonObject json = new_environment_json(kind, name, like);
  Result<Environment> checked = check_environment(name, json);
  if (!checked) {
    emit problem(
        tr("Cannot make the environment: %1").arg(QString::fromStdString(checked.error())));
    return false;
  }
  select({});
  row_ = static_cast<int>(envs.size());  // the section change shows the new row
  doc_->undo_stack()->push(new AddItem(doc_, Section::environments, {name, json},
                                       tr("New %1 environment").arg(scenario_kind_name(kind))));
  return true;
}

void EnvironmentEditor::fill_menu(QMenu* menu) {
  QMenu* create = menu->addMenu(tr("&New Environment"));
  for (ScenarioKind k : {ScenarioKind::kMap, ScenarioKind::kNavigation, ScenarioKind::kBombardment,
                         ScenarioKind::kFloor}) {
    QAction* a = create->addAction(kind_title(k), this, [this, k] { new_environment(k); });
    a->setObjectName(QStringLiteral("NewEnvironment_%1").arg(scenario_kind_name(k)));
  }
  menu->addSeparator();
  struct Place {
    QString text;
    EnvPart part;
    const char* name;
  };
  for (const Place& p : {Place{tr("Add &Obstacle"), EnvPart::obstacle, "AddObstacle"},
                         Place{tr("Add &Start"), EnvPart::start, "AddStart"},
                         Place{tr("Add &Goal"), EnvPart::goal, "AddGoal"}}) {
    const EnvPart part = p.part;
    QAction* a = menu->addAction(p.text, this, [this, part] { begin_placing(part); });
    a->setObjectName(QLatin1String(p.name));
  }
  QAction* del = menu->addAction(tr("&Delete Selected Item (Delete in the viewport)"), this,
                                 [this] { delete_selection(); });
  del->setObjectName(QStringLiteral("DeleteEnvironmentItem"));
  menu->addSeparator();
  QAction* snap = menu->addAction(tr("S&nap to the Environment's Cells"));
  snap->setObjectName(QStringLiteral("SnapToGrid"));
  snap->setCheckable(true);
  snap->setChecked(snap_);
  connect(snap, &QAction::toggled, this, &EnvironmentEditor::set_snapping);
  connect(menu, &QMenu::aboutToShow, this, [this, del, snap] {
    del->setEnabled(selection_.valid());
    snap->setChecked(snap_);
  });
}

void EnvironmentEditor::show_shapes(const Environment& env) {
  viewport_->set_environment(shapes_of(env));
}

}  // namespace styleirl::studio
