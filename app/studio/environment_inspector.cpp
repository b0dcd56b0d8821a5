#include "app/studio/environment_inspector.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSpinBox>
#include <QVBoxLayout>

namespace styleirl::studio {

namespace {

// A merge key per field of an item: stepping one field of one item is one undo step.
int merge_key(EnvItemRef ref, int field) {
  return 1 + field + 100 * (ref.index + 1) + 100000 * static_cast<int>(ref.part);
}
constexpr int kBombsKey = 900001, kWarningKey = 900002;

QDoubleSpinBox* metres(QWidget* parent, double lo, double hi) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(3);
  s->setSuffix(EnvironmentInspector::tr(" m"));
  s->setKeyboardTracking(false);
  return s;
}

QSpinBox* steps(QWidget* parent, int lo, int hi) {
  auto* s = new QSpinBox(parent);
  s->setRange(lo, hi);
  s->setKeyboardTracking(false);
  return s;
}

}  // namespace

EnvironmentInspector::EnvironmentInspector(EnvironmentEditor* editor, QWidget* parent)
    : QWidget(parent), editor_(editor) {
  setObjectName(QStringLiteral("EnvironmentInspector"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(make_item_box());
  layout->addWidget(make_bomb_box());
  floor_group_ = new QGroupBox(tr("Floor schedule"), this);
  auto* floor_form = new QFormLayout(floor_group_);
  warning_ = steps(floor_group_, 0, 200);
  warning_->setObjectName(QStringLiteral("FloorWarningSteps"));
  warning_->setToolTip(tr("A tile falling within this many steps counts as a hazard"));
  floor_form->addRow(tr("Warning steps"), warning_);
  layout->addWidget(floor_group_);
  connect(warning_, &QSpinBox::valueChanged, this, &EnvironmentInspector::edit_warning);
  connect(editor_, &EnvironmentEditor::environment_changed, this, &EnvironmentInspector::refresh);
  connect(editor_, &EnvironmentEditor::selection_changed, this,
          &EnvironmentInspector::show_selection);
  connect(editor_, &EnvironmentEditor::dragged, this, &EnvironmentInspector::show_selection);
  refresh();
}

QGroupBox* EnvironmentInspector::make_item_box() {
  item_group_ = new QGroupBox(tr("Environment item"), this);
  item_form_ = new QFormLayout(item_group_);
  items_ = new QComboBox(item_group_);
  items_->setObjectName(QStringLiteral("EnvironmentItem"));
  item_form_->addRow(tr("Item"), items_);
  const QString names[kNumFields] = {tr("Centre x"),  tr("Centre z"), tr("Width (x)"),
                                     tr("Depth (z)"), tr("Height"),   tr("Heading"),
                                     tr("Direction"), tr("Fall step")};
  for (int f = 0; f < kNumFields; ++f) {
    if (f == kFallStep) continue;
    fields_[f] = f == kHeading || f == kDirection ? new QDoubleSpinBox(item_group_)
                                                  : metres(item_group_, 0, 1000);
    if (f == kHeading || f == kDirection) {
      fields_[f]->setRange(-360, 360);
      fields_[f]->setSuffix(tr("°"));
      fields_[f]->setSingleStep(15);
      fields_[f]->setKeyboardTracking(false);
    }
    fields_[f]->setObjectName(QStringLiteral("EnvironmentField%1").arg(f));
    item_form_->addRow(names[f], fields_[f]);
    const Field field = static_cast<Field>(f);
    connect(fields_[f], &QDoubleSpinBox::valueChanged, this,
            [this, field](double v) { edit_field(field, v); });
  }
  fall_step_ = steps(item_group_, 1, kMaxFallStep);
  fall_step_->setObjectName(QStringLiteral("EnvironmentFallStep"));
  item_form_->addRow(names[kFallStep], fall_step_);
  connect(fall_step_, &QSpinBox::valueChanged, this,
          [this](int v) { edit_field(kFallStep, static_cast<double>(v)); });
  snap_ = new QCheckBox(tr("Snap to the environment's cells"), item_group_);
  snap_->setObjectName(QStringLiteral("EnvironmentSnap"));
  item_form_->addRow(QString(), snap_);
  connect(snap_, &QCheckBox::toggled, this, [this](bool on) {
    if (updating_) return;
    editor_->set_snapping(on);
    refresh();
  });
  connect(items_, &QComboBox::currentIndexChanged, this, [this] {
    if (updating_) return;
    editor_->select(items_->currentData().value<EnvItemRef>());
  });
  return item_group_;
}

QGroupBox* EnvironmentInspector::make_bomb_box() {
  bomb_group_ = new QGroupBox(tr("Bomb sequence"), this);
  auto* form = new QFormLayout(bomb_group_);
  period_ = steps(bomb_group_, 1, 1000);
  period_->setObjectName(QStringLiteral("BombPeriod"));
  fuse_ = steps(bomb_group_, 1, 1000);
  fuse_->setObjectName(QStringLiteral("BombFuse"));
  blast_ = metres(bomb_group_, 0, 100);
  bomb_cell_ = metres(bomb_group_, 0.01, 100);
  ahead_ = metres(bomb_group_, 0, 100);
  drop_ = new QComboBox(bomb_group_);
  drop_->addItem(tr("Above the character"), QStringLiteral("above"));
  drop_->addItem(tr("Ahead of the character"), QStringLiteral("ahead"));
  form->addRow(tr("Drop every (steps)"), period_);
  form->addRow(tr("Explodes after (steps)"), fuse_);
  form->addRow(tr("Blast radius"), blast_);
  form->addRow(tr("Position cell"), bomb_cell_);
  form->addRow(tr("Dropped"), drop_);
  form->addRow(tr("Ahead by"), ahead_);
  for (QSpinBox* s : {period_, fuse_})
    connect(s, &QSpinBox::valueChanged, this, [this] { edit_bombs(); });
  for (QDoubleSpinBox* s : {blast_, bomb_cell_, ahead_})
    connect(s, &QDoubleSpinBox::valueChanged, this, [this] { edit_bombs(); });
  connect(drop_, &QComboBox::currentIndexChanged, this, [this] { edit_bombs(); });
  return bomb_group_;
}

void EnvironmentInspector::refresh() {
  const std::optional<Environment>& env = editor_->environment();
  setVisible(env.has_value());
  if (!env) return;
  updating_ = true;
  items_->clear();
  auto add = [&](EnvPart part, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      const EnvItemRef ref{part, static_cast<int>(i)};
      items_->addItem(describe(*env, ref), QVariant::fromValue(ref));
    }
  };
  items_->addItem(tr("(none)"), QVariant::fromValue(EnvItemRef{}));
  add(EnvPart::obstacle, env->obstacles.size());
  add(EnvPart::goal, env->goal ? 1 : 0);
  add(EnvPart::start, env->starts.size());
  add(EnvPart::tile, env->floor.tiles.size());
  snap_->setChecked(editor_->snapping());
  const BombSchedule& b = env->bombs;
  period_->setValue(b.period_steps);
  fuse_->setValue(b.fuse_steps);
  blast_->setValue(b.blast_radius_m);
  bomb_cell_->setValue(b.cell_m);
  ahead_->setValue(b.ahead_m);
  drop_->setCurrentIndex(b.drop == BombSchedule::Drop::kAhead ? 1 : 0);
  warning_->setValue(env->floor.warning_steps);
  bomb_group_->setVisible(env->kind == ScenarioKind::kBombardment);
  floor_group_->setVisible(env->kind == ScenarioKind::kFloor);
  updating_ = false;
  show_selection();
}

void EnvironmentInspector::show_selection() {
  const std::optional<Environment>& env = editor_->shown_environment();
  if (!env) return;
  updating_ = true;
  const EnvItemRef ref = editor_->selection();
  for (int i = 0; i < items_->count(); ++i) {
    if (items_->itemData(i).value<EnvItemRef>() == ref) items_->setCurrentIndex(i);
  }
  const std::optional<ItemGeometry> g = geometry_of(*env, ref);
  const bool nav = env->kind == ScenarioKind::kNavigation;
  const bool box = g && ref.part != EnvPart::start;
  const bool shown[kNumFields] = {g && !nav,
                                  g && !nav,
                                  box,
                                  box,
                                  ref.part == EnvPart::obstacle,
                                  g && ref.part == EnvPart::start && !nav,
                                  g && ref.part == EnvPart::start && nav,
                                  ref.part == EnvPart::tile};
  const double step = editor_->snap_step() > 0 ? editor_->snap_step() : 0.05;
  const double values[kNumFields] = {
      g ? g->centre_x() : 0, g ? g->centre_z() : 0,  g ? g->width() : 0,      g ? g->depth() : 0,
      g ? g->height_m : 0,   g ? g->heading_deg : 0, g ? g->direction_deg : 0};
  for (int f = 0; f < kNumFields; ++f) {
    QWidget* w = f == kFallStep ? static_cast<QWidget*>(fall_step_) : fields_[f];
    item_form_->setRowVisible(w, shown[f]);
    if (f == kFallStep || !shown[f]) continue;
    if (f <= kHeight) fields_[f]->setSingleStep(step);
    fields_[f]->setValue(values[f]);
  }
  if (g) fall_step_->setValue(g->fall_step);
  updating_ = false;
}

void EnvironmentInspector::edit_field(Field f, double v) {
  const std::optional<Environment>& env = editor_->environment();
  const EnvItemRef ref = editor_->selection();
  if (updating_ || !env) return;
  std::optional<ItemGeometry> g = geometry_of(*env, ref);
  if (!g) return;
  const double step = editor_->snap_step();
  switch (f) {
    case kX:
      g->set_centre(v, g->centre_z());
      break;
    case kZ:
      g->set_centre(g->centre_x(), v);
      break;
    case kWidth:
      g->set_size(std::max(step, snap(v, step)), g->depth());
      break;
    case kDepth:
      g->set_size(g->width(), std::max(step, snap(v, step)));
      break;
    case kHeight:
      g->height_m = v;
      break;
    case kHeading:
      g->heading_deg = v;
      break;
    case kDirection:
      g->direction_deg = v;
      break;
    case kFallStep:
      g->fall_step = static_cast<int>(v);
      break;
    case kNumFields:
      return;
  }
  if ((f == kX || f == kZ) && step > 0) {
    // The box's corner (a start's centre) lands on the grid.
    const bool centre = ref.part == EnvPart::start;
    const double hx = centre ? 0 : 0.5 * g->width(), hz = centre ? 0 : 0.5 * g->depth();
    g->set_centre(snap(g->centre_x() - hx, step) + hx, snap(g->centre_z() - hz, step) + hz);
  }
  const QString names[kNumFields] = {tr("position"),  tr("position"), tr("width"),
                                     tr("depth"),     tr("height"),   tr("heading"),
                                     tr("direction"), tr("fall step")};
  editor_->commit(with_geometry(*env, ref, *g), ref,
                  tr("Change the %1 of %2").arg(names[f], describe(*env, ref)), merge_key(ref, f));
}

void EnvironmentInspector::edit_bombs() {
  const std::optional<Environment>& env = editor_->environment();
  if (updating_ || !env) return;
  BombSchedule b = env->bombs;
  b.period_steps = period_->value();
  b.fuse_steps = fuse_->value();
  b.blast_radius_m = blast_->value();
  b.cell_m = bomb_cell_->value();
  b.ahead_m = ahead_->value();
  b.drop = drop_->currentIndex() == 1 ? BombSchedule::Drop::kAhead : BombSchedule::Drop::kAbove;
  editor_->commit_json(write_bombs(editor_->document_json(), b), tr("Change the bomb sequence"),
                       kBombsKey);
}

void EnvironmentInspector::edit_warning(int steps) {
  const std::optional<Environment>& env = editor_->environment();
  if (updating_ || !env) return;
  FloorSchedule f = env->floor;
  f.warning_steps = steps;
  editor_->commit_json(write_floor(editor_->document_json(), f),
                       tr("Change the floor's warning steps"), kWarningKey);
}

}  // namespace styleirl::studio
