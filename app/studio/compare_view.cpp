#include "app/studio/compare_view.h"

#include <cmath>

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include "app/studio/playback.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

namespace {

QLabel* make_header(const char* color, const QString& name, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(name);
  label->setStyleSheet(
      QStringLiteral(
          "QLabel { background: %1; color: white; font-weight: bold; padding: 4px 8px; }")
          .arg(QLatin1String(color)));
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  label->hide();
  return label;
}

QWidget* make_pane(QLabel* header, QWidget* view, QWidget* parent) {
  auto* pane = new QWidget(parent);
  auto* layout = new QVBoxLayout(pane);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  header->setParent(pane);
  layout->addWidget(header);
  view->setParent(pane);
  layout->addWidget(view, 1);
  return pane;
}

}  // namespace

CompareView::CompareView(ViewportWidget* main, Playback* main_playback, QWidget* parent)
    : QWidget(parent),
      a_view_(main),
      a_playback_(main_playback),
      b_playback_(new Playback(this)),
      b_view_(new ViewportWidget(b_playback_, this)) {
  setObjectName(QStringLiteral("CompareView"));
  b_view_->setObjectName(QStringLiteral("CompareViewportB"));
  b_view_->setFocusPolicy(Qt::ClickFocus);  // the keyboard stays with the window's viewport
  a_header_ = make_header(kCompareColorA, QStringLiteral("CompareHeaderA"), this);
  b_header_ = make_header(kCompareColorB, QStringLiteral("CompareHeaderB"), this);
  b_header_->show();
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setChildrenCollapsible(false);
  splitter_->addWidget(make_pane(a_header_, a_view_, splitter_));
  b_pane_ = make_pane(b_header_, b_view_, splitter_);
  splitter_->addWidget(b_pane_);
  b_pane_->hide();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);

  connect(a_playback_, &Playback::time_changed, this, &CompareView::sync_time);
  connect(a_playback_, &Playback::path_changed, this, &CompareView::sync_time);
  connect(a_view_, &ViewportWidget::frame_drawn, this, [this] {
    sync_toggles();
    sync_cameras(true);
  });
  connect(b_view_, &ViewportWidget::frame_drawn, this, [this] { sync_cameras(false); });
  connect(a_view_, &ViewportWidget::follow_changed, b_view_, &ViewportWidget::set_follow);
}

QString CompareView::header_a() const { return a_header_->text(); }
QString CompareView::header_b() const { return b_header_->text(); }

void CompareView::set_comparing(bool on) {
  if (on == comparing_) return;
  comparing_ = on;
  a_header_->setVisible(on);
  b_pane_->setVisible(on);
  update_cross_paths();
  if (on) {
    sync_toggles();
    b_view_->set_follow(a_view_->follow());
    const int half = std::max(1, splitter_->width() / 2);
    splitter_->setSizes({half, half});
  }
  update_duration();
  sync_time();
}

void CompareView::set_header_a(const QString& text) { a_header_->setText(text); }
void CompareView::set_header_b(const QString& text) { b_header_->setText(text); }

void CompareView::show_b(const PreviewResultPtr& b) {
  b_ = b;
  if (b && b->mdp) {
    b_view_->set_environment(shapes_of(b->mdp->environment()));
  }
  b_view_->set_preview(b);
  show_b_take(b && a_is_preview_);
  update_duration();
  update_cross_paths();
  sync_time();
}

void CompareView::show_a(const PreviewResultPtr& a) {
  if (a == a_) return;
  a_ = a;
  update_cross_paths();
}

void CompareView::update_cross_paths() {
  const bool on = comparing_ && a_ && b_ && a_->mdp && b_->mdp &&
                  a_->environment == b_->environment && a_->mdp->kind() == ScenarioKind::kMap &&
                  a_->root_path.size() > 1 && b_->root_path.size() > 1 &&
                  a_view_->overlays().controller_path;
  std::vector<render::FloorPath> in_a, in_b;
  if (on) {
    in_a.push_back(render::FloorPath{b_->root_path, kCompareRgbB, 0.04f});
    in_b.push_back(render::FloorPath{a_->root_path, kCompareRgbA, 0.04f});
  }
  a_view_->set_extra_paths(in_a);
  b_view_->set_extra_paths(in_b);
}

void CompareView::set_a_is_preview(bool on) {
  if (on == a_is_preview_) return;
  a_is_preview_ = on;
  // Beside a recording or a clip from the browser B has nothing to match: it waits, empty.
  show_b_take(on && b_);
  update_duration();
  sync_time();
}

void CompareView::show_b_take(bool shown) {
  b_playback_->set_path(shown ? b_->path : nullptr, shown ? b_->clips : QVector<int>(),
                        shown ? b_->label : QString());
  // B's bombs and floor tiles, drawn from its own rollout's states as A's are.
  std::vector<StateId> states;
  if (shown) {
    for (const Step& step : b_->trajectory.steps) states.push_back(step.state);
  }
  b_view_->set_shown_states(shown ? b_->mdp : nullptr, states,
                            shown ? b_playback_->path().get() : nullptr);
}

void CompareView::update_duration() {
  const bool stretch = comparing_ && a_is_preview_ && b_ && b_->path;
  a_playback_->set_min_duration(stretch ? b_->path->seconds() : 0.0);
}

void CompareView::sync_time() {
  if (!comparing_) return;
  b_playback_->seek(a_playback_->clock().time());
  b_view_->update();
}

void CompareView::snap_cameras() {
  a_view_->snap_camera();
  sync_cameras(true);
  b_view_->snap_camera();
  b_view_->update();
}

void CompareView::sync_toggles() {
  if (!comparing_) return;
  const OverlayToggles& a = a_view_->overlays();
  const OverlayToggles& b = b_view_->overlays();
  if (a.example_paths != b.example_paths || a.controller_path != b.controller_path ||
      a.value_map != b.value_map) {
    b_view_->set_overlays(a);
    update_cross_paths();
  }
  if (a_view_->show_state() != b_view_->show_state())
    b_view_->set_show_state(a_view_->show_state());
}

void CompareView::sync_cameras(bool from_a) {
  if (!comparing_) return;
  render::OrbitCamera& from = from_a ? a_view_->camera() : b_view_->camera();
  render::OrbitCamera& to = from_a ? b_view_->camera() : a_view_->camera();
  // Only a change made in `from` since the last sync is passed on (either pane may be turned).
  const bool follow = a_view_->follow();
  const bool moved = from.yaw != yaw_ || from.pitch != pitch_ || from.distance != distance_ ||
                     (!follow && from.target != target_);
  if (!moved) return;
  yaw_ = to.yaw = from.yaw;
  pitch_ = to.pitch = from.pitch;
  distance_ = to.distance = from.distance;
  if (!follow) target_ = to.target = from.target;
  (from_a ? b_view_ : a_view_)->update();
}

}  // namespace styleirl::studio
