#include "app/studio/viewport_widget.h"

#include <cmath>

#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include "app/studio/hazard_overlays.h"
#include "app/studio/playback.h"
#include "render/picking.h"
#include "render/scene_builder.h"

namespace styleirl::studio {

ViewportWidget::ViewportWidget(Playback* playback, QWidget* parent)
    : QOpenGLWidget(parent), playback_(playback) {
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
  state_label_ = new QLabel(this);
  state_label_->setObjectName(QStringLiteral("StateOverlay"));
  state_label_->setStyleSheet(QStringLiteral(
      "QLabel { background: rgba(255, 255, 255, 210); color: black; padding: 4px 6px; }"));
  state_label_->move(10, 10);
  state_label_->hide();
  connect(playback_, &Playback::time_changed, this, &ViewportWidget::update_state_label);
  connect(playback_, &Playback::path_changed, this, &ViewportWidget::update_state_label);
  connect(playback_, &Playback::time_changed, this, qOverload<>(&QWidget::update));
  connect(playback_, &Playback::path_changed, this, [this] {
    snap_ = true;
    update();
  });
  connect(this, &QOpenGLWidget::frameSwapped, this, [this] {
    emit frame_drawn();
    if (continuous_) update();
  });
}

ViewportWidget::~ViewportWidget() {
  // The context outlives this body (QOpenGLWidget's destructor frees it): free the GL objects
  // now and stop listening, as the renderer is gone when the context announces its end.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  makeCurrent();
  release_gl();
  doneCurrent();
}

void ViewportWidget::release_gl() { renderer_.release(); }

void ViewportWidget::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    release_gl();
    doneCurrent();
  });
  QString error;
  if (!renderer_.initialize(&error)) emit gl_failed(tr("OpenGL: %1").arg(error));
}

render::Scene ViewportWidget::build_scene() const {
  render::SceneBuilder builder;
  render::Grid grid;
  grid.cell = static_cast<float>(grid_cell_);
  grid.half_cells = std::max(8, static_cast<int>(std::ceil(12.0 / grid_cell_)));
  const float major = grid.cell * static_cast<float>(grid.major_every);
  grid.centre = {std::round(camera_.target.x() / major) * major,
                 std::round(camera_.target.z() / major) * major};
  builder.set_grid(grid).set_shadows(shadows_);
  add_shapes(shapes_, builder);
  if (preview_ && playback_->path() == preview_->path) {
    add_preview_overlays(*preview_, overlays_, builder);
  }
  for (const render::FloorPath& p : extra_paths_)
    (void)builder.add_path(p.points, p.color, p.width);
  if (shown_mdp_ && playback_->path() && playback_->path().get() == shown_path_) {
    add_hazards(*shown_mdp_, shown_states_, *playback_->path(), playback_->clock().time(), builder);
  }
  if (const ClipPathPtr& path = playback_->path()) {
    const std::vector<Eigen::Vector3d> positions = playback_->world_positions();
    (void)builder.add_character(path->motion().skeleton, positions);
  }
  render::Scene scene = builder.take();
  if (decorate_) decorate_(scene);
  return scene;
}

void ViewportWidget::update_follow() {
  const double dt =
      frame_timer_.isValid() ? static_cast<double>(frame_timer_.restart()) * 1e-3 : 0.0;
  if (!frame_timer_.isValid()) frame_timer_.start();
  if (!follow_ || !playback_->path()) return;
  const std::vector<Eigen::Vector3d> p = playback_->world_positions();
  const Eigen::Vector3f root = p.front().cast<float>();
  // A jump (the take looping back, a seek far away) is followed at once, not glided across.
  const Eigen::Vector2f gap(root.x() - camera_.target.x(), root.z() - camera_.target.z());
  if (gap.norm() > 4.0f) snap_ = true;
  const float fraction = snap_ ? 1.0f : static_cast<float>(1.0 - std::exp(-3.0 * dt));
  camera_.follow(root, fraction);
  snap_ = false;
}

void ViewportWidget::snap_camera() {
  snap_ = true;
  update_follow();
}

void ViewportWidget::paintGL() {
  playback_->tick();
  update_follow();
  const qreal dpr = devicePixelRatioF();
  const render::Scene scene = build_scene();
  renderer_.draw(scene, camera_, static_cast<int>(std::lround(width() * dpr)),
                 static_cast<int>(std::lround(height() * dpr)));
  draw_labels(scene);
}

void ViewportWidget::draw_labels(const render::Scene& scene) {
  // Child labels over the GL picture (as the state overlay): they show in grabs and screenshots
  // alike. One per scene label, reused from frame to frame.
  size_t used = 0;
  for (const render::Label& l : scene.labels) {
    const std::optional<Eigen::Vector2f> at =
        camera_.project(l.at, static_cast<float>(width()), static_cast<float>(height()));
    if (!at) continue;
    if (used == labels_.size()) {
      auto* label = new QLabel(this);
      label->setObjectName(QStringLiteral("HazardLabel"));
      label->setAttribute(Qt::WA_TransparentForMouseEvents);
      labels_.push_back(label);
    }
    QLabel* label = labels_[used++];
    const QString color = QColor::fromRgbF(l.color.r, l.color.g, l.color.b).name();
    if (label->property("color").toString() != color) {  // a style sheet costs: only on change
      label->setProperty("color", color);
      label->setStyleSheet(QStringLiteral("QLabel { background: rgba(255, 255, 255, 215); "
                                          "color: %1; font-weight: bold; padding: 0px 4px; "
                                          "border-radius: 3px; }")
                               .arg(color));
    }
    label->setText(QString::fromStdString(l.text));
    label->adjustSize();
    label->move(static_cast<int>(at->x()) - label->width() / 2,
                static_cast<int>(at->y()) - label->height() / 2);
    label->show();
  }
  for (size_t i = used; i < labels_.size(); ++i) labels_[i]->hide();
}

void ViewportWidget::set_shown_states(const std::shared_ptr<const ScenarioMdp>& mdp,
                                      const std::vector<StateId>& states, const void* path) {
  shown_mdp_ = mdp;
  shown_states_ = states;
  shown_path_ = path;
  update_state_label();
  update();
}

QString ViewportWidget::hazard_line(int k) const {
  if (!shown_mdp_ || playback_->path().get() != shown_path_ || k < 0 ||
      k >= static_cast<int>(shown_states_.size())) {
    return {};
  }
  const QString text = hazard_state_text(*shown_mdp_, shown_states_[static_cast<size_t>(k)]);
  return text.isEmpty() ? text : QStringLiteral("\n") + text;
}

void ViewportWidget::update_state_label() {
  const ClipPathPtr& path = playback_->path();
  state_label_->setVisible(show_state_ && path);
  if (!state_label_->isVisible()) return;
  const Eigen::Vector3d root = playback_->world_positions().front();
  const int k = playback_->current_clip();
  const QVector<int>& clips = playback_->clips();
  state_label_->setText(
      tr("%1\nclip %2 of %3%4\nt = %5 s\nroot x %6 m, z %7 m, cell (%8, %9)")
          .arg(playback_->label())
          .arg(k + 1)
          .arg(path->num_clips())
          .arg(k < clips.size()
                   ? tr(": %1 (library clip %2)").arg(playback_->clip_name(k)).arg(clips[k])
                   : QString())
          .arg(playback_->clock().time(), 0, 'f', 2)
          .arg(root.x(), 0, 'f', 2)
          .arg(root.z(), 0, 'f', 2)
          .arg(static_cast<int>(std::floor(root.x() / grid_cell_)))
          .arg(static_cast<int>(std::floor(root.z() / grid_cell_))) +
      (preview_ && path == preview_->path ? QStringLiteral("\n") + preview_state_text(*preview_, k)
                                          : QString()) +
      hazard_line(k));
  state_label_->adjustSize();
}

void ViewportWidget::set_show_state(bool on) {
  show_state_ = on;
  update_state_label();
}

void ViewportWidget::set_preview(const PreviewResultPtr& preview) {
  preview_ = preview;
  update_state_label();
  update();
}

void ViewportWidget::set_overlays(const OverlayToggles& toggles) {
  overlays_ = toggles;
  update();
}

void ViewportWidget::set_extra_paths(const std::vector<render::FloorPath>& paths) {
  extra_paths_ = paths;
  update();
}

void ViewportWidget::set_continuous(bool on) {
  continuous_ = on;
  if (on) update();
}

void ViewportWidget::set_environment(const EnvironmentShapes& shapes) {
  shapes_ = shapes;
  update();
}

void ViewportWidget::set_grid_cell(double metres) {
  if (metres == grid_cell_ || !(metres > 0)) return;
  grid_cell_ = metres;
  update();
}

void ViewportWidget::set_shadows(bool on) {
  if (on == shadows_) return;
  shadows_ = on;
  update();
}

void ViewportWidget::set_follow(bool on) {
  if (on == follow_) return;
  follow_ = on;
  snap_ = false;
  emit follow_changed(on);
  update();
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
  press_pos_ = last_pos_ = event->position();
  dragged_ = false;
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
  const QPointF d = event->position() - last_pos_;
  last_pos_ = event->position();
  if ((event->position() - press_pos_).manhattanLength() > 3) dragged_ = true;
  if (event->buttons() & Qt::LeftButton) {
    camera_.orbit(static_cast<float>(-d.x()) * 0.01f, static_cast<float>(d.y()) * 0.01f);
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    set_follow(false);
    const float k = camera_.distance * 0.0015f;
    camera_.pan(static_cast<float>(-d.x()) * k, static_cast<float>(d.y()) * k);
  }
  update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragged_ && event->button() == Qt::LeftButton) {
    emit picked(describe_pick(static_cast<float>(event->position().x()),
                              static_cast<float>(event->position().y())));
  }
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
  camera_.zoom(std::pow(0.9f, static_cast<float>(event->angleDelta().y()) / 120.0f));
  update();
}

QString ViewportWidget::describe_pick(float x, float y) const {
  const render::Scene scene = build_scene();
  const render::Ray ray =
      camera_.ray_through(x, y, static_cast<float>(width()), static_cast<float>(height()));
  const std::optional<render::Hit> hit = render::pick(scene, ray);
  if (!hit) return tr("Nothing there");
  switch (hit->kind) {
    case render::HitKind::limb: {
      const int joint = scene.limbs[hit->index].joint;
      return tr("Joint %1")
          .arg(QString::fromStdString(playback_->path()->motion().skeleton.names[joint]));
    }
    case render::HitKind::box:
      return scene.boxes[hit->index].kind == render::BoxKind::goal
                 ? tr("The goal")
                 : tr("Obstacle %1").arg(scene.boxes[hit->index].item + 1);
    case render::HitKind::ground:
      break;
  }
  const double cell = grid_cell_;
  return tr("Ground at x %1 m, z %2 m (cell %3, %4)")
      .arg(hit->point.x(), 0, 'f', 2)
      .arg(hit->point.z(), 0, 'f', 2)
      .arg(static_cast<int>(std::floor(hit->point.x() / cell)))
      .arg(static_cast<int>(std::floor(hit->point.z() / cell)));
}

}  // namespace styleirl::studio
