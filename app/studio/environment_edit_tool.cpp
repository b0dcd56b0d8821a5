// EnvironmentEditor's viewport side (environment_editor.h): the mouse and key gestures on the
// viewport, seen through an event filter before the viewport's own camera handling, and the
// marks it adds to each frame's scene.

#include <cmath>
#include <numbers>

#include <QKeyEvent>
#include <QMouseEvent>

#include "app/studio/environment_editor.h"
#include "app/studio/environment_picking.h"
#include "app/studio/viewport_widget.h"
#include "render/picking.h"

namespace styleirl::studio {

namespace {

// Near black for the starts (the Okabe-Ito colour no limb, path or region uses), yellow for the
// selection, greys for edges.
constexpr render::Rgb kStartColor{0.08f, 0.08f, 0.10f};
constexpr render::Rgb kSelectionColor{0.95f, 0.90f, 0.25f};
constexpr render::Rgb kEdgeColor{0.35f, 0.35f, 0.38f};
constexpr render::Rgb kTileEdgeColor{0.55f, 0.55f, 0.58f};

void add_outline(render::Scene& scene, const ItemGeometry& g, const render::Rgb& c, float w) {
  const float x0 = float(g.min_x), z0 = float(g.min_z), x1 = float(g.max_x), z1 = float(g.max_z);
  scene.paths.push_back({{{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}, {x0, z0}}, c, w});
}

void add_ring(render::Scene& scene, float x, float z, float r, const render::Rgb& c, float w) {
  render::FloorPath ring{{}, c, w};
  for (int k = 0; k <= 24; ++k) {
    const float a = 2.0f * std::numbers::pi_v<float> * float(k) / 24.0f;
    ring.points.emplace_back(x + r * std::cos(a), z + r * std::sin(a));
  }
  scene.paths.push_back(std::move(ring));
}

bool is_delete(int key) { return key == Qt::Key_Delete || key == Qt::Key_Backspace; }

}  // namespace

render::Ray EnvironmentEditor::ray_at(const QPointF& pos) const {
  // Logical pixels over the logical size: the same ray as device pixels over the device size.
  return viewport_->camera().ray_through(float(pos.x()), float(pos.y()), float(viewport_->width()),
                                         float(viewport_->height()));
}

bool EnvironmentEditor::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_ || !active_) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      return mouse_press(static_cast<QMouseEvent*>(event));
    case QEvent::MouseMove:
      return mouse_move(static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonRelease:
      return mouse_release(static_cast<QMouseEvent*>(event));
    case QEvent::ShortcutOverride:
    case QEvent::KeyPress: {
      auto* key = static_cast<QKeyEvent*>(event);
      const bool mine = (is_delete(key->key()) && selection_.valid()) ||
                        (key->key() == Qt::Key_Escape &&
                         (placing_ != EnvPart::none || drag_ || selection_.valid()));
      if (!mine) return false;
      event->accept();
      if (event->type() == QEvent::ShortcutOverride) return true;
      if (is_delete(key->key())) {
        delete_selection();
      } else if (drag_) {
        drag_.reset();
        drag_env_.reset();
        if (env_) show_shapes(*env_);
        emit dragged();  // the inspector shows the numbers that stay
      } else if (placing_ != EnvPart::none) {
        placing_ = EnvPart::none;
        emit status(tr("Placing cancelled"));
      } else {
        select({});
      }
      return true;
    }
    default:
      return false;
  }
}

bool EnvironmentEditor::mouse_press(QMouseEvent* e) {
  if (!env_ || e->button() != Qt::LeftButton) return false;
  const render::Ray ray = ray_at(e->position());
  if (placing_ != EnvPart::none) {
    const std::optional<Eigen::Vector2f> ground = ray_plane(ray, 0.0f);
    if (ground) place(placing_, ground->x(), ground->y());
    return true;
  }
  std::optional<EnvPick> hit = pick_environment(*env_, ray);
  // The character in front of the item is the viewport's to pick (it names the joint).
  const std::optional<render::Hit> front = render::pick(viewport_->build_scene(), ray);
  if (hit && front && front->kind == render::HitKind::limb &&
      front->distance < (hit->point - ray.origin).norm()) {
    hit.reset();
  }
  if (!hit) {
    empty_press_ = e->position();
    return false;
  }
  select(hit->ref);
  Drag d;
  d.ref = hit->ref;
  d.original = *env_;
  d.start = *geometry_of(*env_, hit->ref);
  d.plane_y = hit->point.y();
  d.grab = Eigen::Vector2f(hit->point.x(), hit->point.z());
  d.resize = (e->modifiers() & Qt::ShiftModifier) && hit->ref.part != EnvPart::start;
  drag_ = d;
  return true;
}

bool EnvironmentEditor::mouse_move(QMouseEvent* e) {
  if (!drag_) return false;
  const std::optional<Eigen::Vector2f> p = ray_plane(ray_at(e->position()), drag_->plane_y);
  if (!p) return true;
  const double dx = p->x() - drag_->grab.x(), dz = p->y() - drag_->grab.y();
  const double step = snap_step();
  const ItemGeometry& s = drag_->start;
  ItemGeometry g = s;
  if (drag_->resize) {
    const double least = std::max(step, 0.05);
    g.max_x = std::max(s.min_x + least, snap(s.max_x + dx, step));
    g.max_z = std::max(s.min_z + least, snap(s.max_z + dz, step));
  } else if (drag_->ref.part == EnvPart::start) {
    g.set_centre(snap(s.centre_x() + dx, step), snap(s.centre_z() + dz, step));
  } else {
    const double x0 = snap(s.min_x + dx, step), z0 = snap(s.min_z + dz, step);
    g.min_x = x0, g.max_x = x0 + s.width();
    g.min_z = z0, g.max_z = z0 + s.depth();
  }
  drag_->moved = drag_->moved || g.min_x != s.min_x || g.min_z != s.min_z || g.max_x != s.max_x ||
                 g.max_z != s.max_z;
  drag_env_ = with_geometry(drag_->original, drag_->ref, g);
  show_shapes(*drag_env_);
  emit dragged();
  return true;
}

bool EnvironmentEditor::mouse_release(QMouseEvent* e) {
  if (!drag_) {
    if (empty_press_ && e->button() == Qt::LeftButton &&
        (e->position() - *empty_press_).manhattanLength() <= 3) {
      select({});
    }
    empty_press_.reset();
    return false;
  }
  const Drag d = *drag_;
  const std::optional<Environment> after = drag_env_;
  drag_.reset();
  drag_env_.reset();
  if (!d.moved || !after) return true;
  const Environment& before = d.original;
  const QString what = describe(before, d.ref);
  commit(*after, d.ref, d.resize ? tr("Resize %1").arg(what) : tr("Move %1").arg(what));
  return true;
}

void EnvironmentEditor::decorate(render::Scene& scene) const {
  const std::optional<Environment>& shown = drag_env_ ? drag_env_ : env_;
  if (!shown || shown->kind == ScenarioKind::kNavigation) return;
  const Environment& env = *shown;
  ItemGeometry edge;
  edge.max_x = env.size_x, edge.max_z = env.size_z;
  add_outline(scene, edge, kEdgeColor, 0.03f);
  for (size_t i = 0; i < env.floor.tiles.size(); ++i) {
    add_outline(scene, *geometry_of(env, {EnvPart::tile, int(i)}), kTileEdgeColor, 0.02f);
  }
  for (size_t i = 0; i < env.starts.size(); ++i) {
    const ItemGeometry g = *geometry_of(env, {EnvPart::start, int(i)});
    const float x = float(g.centre_x()), z = float(g.centre_z()), r = float(0.5 * g.width());
    add_ring(scene, x, z, r, kStartColor, 0.04f);
    const double h = g.heading_deg * std::numbers::pi / 180.0;  // 0 faces +Z, + toward +X
    const Eigen::Vector2f tip(x + 2.2f * r * float(std::sin(h)), z + 2.2f * r * float(std::cos(h)));
    scene.paths.push_back({{{x, z}, tip}, kStartColor, 0.05f});
  }
  const std::optional<ItemGeometry> sel = geometry_of(env, selection_);
  if (!sel) return;
  if (selection_.part == EnvPart::start) {
    add_ring(scene, float(sel->centre_x()), float(sel->centre_z()),
             float(0.5 * sel->width()) + 0.08f, kSelectionColor, 0.07f);
    return;
  }
  add_outline(scene, *sel, kSelectionColor, 0.07f);
  for (render::Box& b : scene.boxes) {
    if (selection_.part == EnvPart::obstacle && b.kind == render::BoxKind::obstacle &&
        b.item == selection_.index) {
      b.color = {0.5f * (b.color.r + kSelectionColor.r), 0.5f * (b.color.g + kSelectionColor.g),
                 0.5f * (b.color.b + kSelectionColor.b)};
    }
  }
}

}  // namespace styleirl::studio
