#include "app/studio/environment_picking.h"

#include <cmath>

#include "render/picking.h"

namespace styleirl::studio {

std::optional<Eigen::Vector2f> ray_plane(const render::Ray& ray, float height) {
  const float dy = ray.direction.y();
  if (std::abs(dy) < 1e-6f) return std::nullopt;
  const float t = (height - ray.origin.y()) / dy;
  if (!(t > 0)) return std::nullopt;
  const Eigen::Vector3f p = ray.origin + t * ray.direction;
  return Eigen::Vector2f(p.x(), p.z());
}

std::optional<EnvPick> pick_environment(const Environment& env, const render::Ray& ray) {
  std::optional<EnvPick> best;
  float best_t = 0;
  // rank breaks ties between flat items: lower wins.
  int best_rank = 0;
  auto offer = [&](EnvItemRef ref, float t, int rank) {
    if (!(t >= 0)) return;
    const bool closer = !best || t < best_t - 1e-4f;
    const bool tie = best && std::abs(t - best_t) <= 1e-4f && rank < best_rank;
    if (!closer && !tie) return;
    best = EnvPick{ref, ray.origin + t * ray.direction};
    best_t = t;
    best_rank = rank;
  };
  auto box = [&](const ItemGeometry& g, float top) {
    return render::ray_box(ray, Eigen::Vector3f(float(g.min_x), 0.0f, float(g.min_z)),
                           Eigen::Vector3f(float(g.max_x), top, float(g.max_z)));
  };
  for (size_t i = 0; i < env.obstacles.size(); ++i) {
    const EnvItemRef ref{EnvPart::obstacle, static_cast<int>(i)};
    offer(ref, box(*geometry_of(env, ref), static_cast<float>(env.obstacles[i].height_m)), 0);
  }
  // Flat items: where the ray meets the ground, inside the item.
  const std::optional<Eigen::Vector2f> ground = ray_plane(ray, 0.0f);
  if (!ground) return best;
  const float t_ground = (0.0f - ray.origin.y()) / ray.direction.y();
  auto inside = [&](const ItemGeometry& g) {
    return ground->x() >= g.min_x && ground->x() <= g.max_x && ground->y() >= g.min_z &&
           ground->y() <= g.max_z;
  };
  if (env.kind != ScenarioKind::kNavigation) {
    for (size_t i = 0; i < env.starts.size(); ++i) {
      const EnvItemRef ref{EnvPart::start, static_cast<int>(i)};
      const ItemGeometry g = *geometry_of(env, ref);
      const double dx = ground->x() - g.centre_x(), dz = ground->y() - g.centre_z();
      if (std::hypot(dx, dz) <= 0.5 * g.width()) offer(ref, t_ground, 1);
    }
  }
  if (env.goal && inside(*geometry_of(env, {EnvPart::goal, 0}))) {
    offer({EnvPart::goal, 0}, t_ground, 2);
  }
  for (size_t i = 0; i < env.floor.tiles.size(); ++i) {
    const EnvItemRef ref{EnvPart::tile, static_cast<int>(i)};
    if (inside(*geometry_of(env, ref))) offer(ref, t_ground, 3);
  }
  return best;
}

}  // namespace styleirl::studio
