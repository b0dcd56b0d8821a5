#include "render/meshes.h"

#include <algorithm>
#include <cmath>

#include "render/scene.h"

namespace styleirl::render {

namespace {

constexpr float kPi = 3.14159265f;

void push(std::vector<float>& v, float x, float y, float z, float nx, float ny, float nz) {
  for (float f : {x, y, z, nx, ny, nz}) v.push_back(f);
}

void push_unit(std::vector<float>& v, float theta, float phi) {
  const float x = std::sin(theta) * std::cos(phi), y = std::cos(theta);
  const float z = std::sin(theta) * std::sin(phi);
  push(v, x, y, z, x, y, z);
}

}  // namespace

std::vector<float> sphere_mesh(int rings, int segments) {
  std::vector<float> v;
  for (int i = 0; i < rings; ++i) {
    const float t0 = kPi * static_cast<float>(i) / static_cast<float>(rings);
    const float t1 = kPi * static_cast<float>(i + 1) / static_cast<float>(rings);
    for (int j = 0; j < segments; ++j) {
      const float p0 = 2 * kPi * static_cast<float>(j) / static_cast<float>(segments);
      const float p1 = 2 * kPi * static_cast<float>(j + 1) / static_cast<float>(segments);
      push_unit(v, t0, p0);
      push_unit(v, t1, p1);
      push_unit(v, t1, p0);
      push_unit(v, t0, p0);
      push_unit(v, t0, p1);
      push_unit(v, t1, p1);
    }
  }
  return v;
}

std::vector<float> cylinder_mesh(int segments) {
  std::vector<float> v;
  for (int j = 0; j < segments; ++j) {
    const float p0 = 2 * kPi * static_cast<float>(j) / static_cast<float>(segments);
    const float p1 = 2 * kPi * static_cast<float>(j + 1) / static_cast<float>(segments);
    const float x0 = std::cos(p0), z0 = std::sin(p0), x1 = std::cos(p1), z1 = std::sin(p1);
    push(v, x0, 0, z0, x0, 0, z0);
    push(v, x1, 1, z1, x1, 0, z1);
    push(v, x1, 0, z1, x1, 0, z1);
    push(v, x0, 0, z0, x0, 0, z0);
    push(v, x0, 1, z0, x0, 0, z0);
    push(v, x1, 1, z1, x1, 0, z1);
  }
  return v;
}

std::vector<float> cube_mesh() {
  std::vector<float> v;
  // Each face: normal axis k, sign s; the two other axes span it.
  for (int k = 0; k < 3; ++k) {
    for (int s = 0; s < 2; ++s) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      float n[3] = {0, 0, 0};
      n[k] = s ? 1.0f : -1.0f;
      auto corner = [&](float u, float w) {
        float p[3];
        p[k] = static_cast<float>(s);
        p[a] = u;
        p[b] = w;
        push(v, p[0], p[1], p[2], n[0], n[1], n[2]);
      };
      // Counter-clockwise seen from outside.
      if (s) {
        corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 0), corner(1, 1), corner(0, 1);
      } else {
        corner(0, 0), corner(1, 1), corner(1, 0), corner(0, 0), corner(0, 1), corner(1, 1);
      }
    }
  }
  return v;
}

std::vector<float> ground_mesh() {
  std::vector<float> v;
  push(v, -1, 0, -1, 0, 1, 0);
  push(v, -1, 0, 1, 0, 1, 0);
  push(v, 1, 0, 1, 0, 1, 0);
  push(v, -1, 0, -1, 0, 1, 0);
  push(v, 1, 0, 1, 0, 1, 0);
  push(v, 1, 0, -1, 0, 1, 0);
  return v;
}

std::vector<float> grid_lines(const Grid& grid, bool major) {
  std::vector<float> v;
  const float e = grid.extent(), cx = grid.centre.x(), cz = grid.centre.y();
  const int every = grid.major_every > 0 ? grid.major_every : 1;
  for (int i = -grid.half_cells; i <= grid.half_cells; ++i) {
    if ((i % every == 0) != major) continue;
    const float d = static_cast<float>(i) * grid.cell;
    push(v, cx + d, 0, cz - e, 0, 1, 0);
    push(v, cx + d, 0, cz + e, 0, 1, 0);
    push(v, cx - e, 0, cz + d, 0, 1, 0);
    push(v, cx + e, 0, cz + d, 0, 1, 0);
  }
  return v;
}

namespace {

void flat_vertex(const Eigen::Vector2f& p, float height, std::vector<float>& out) {
  out.insert(out.end(), {p.x(), height, p.y(), 0.0f, 1.0f, 0.0f});
}

void flat_quad(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c,
               const Eigen::Vector2f& d, float height, std::vector<float>& out) {
  for (const Eigen::Vector2f* p : {&a, &b, &c, &a, &c, &d}) flat_vertex(*p, height, out);
}

}  // namespace

void append_ribbon(const std::vector<Eigen::Vector2f>& points, float width, float height,
                   std::vector<float>& out) {
  std::vector<Eigen::Vector2f> p;
  for (const Eigen::Vector2f& q : points) {
    if (p.empty() || (q - p.back()).norm() > 1e-5f) p.push_back(q);
  }
  if (p.size() < 2) return;
  const float h = 0.5f * width;
  auto normal = [&](size_t i) {  // of segment i to i + 1
    const Eigen::Vector2f d = (p[i + 1] - p[i]).normalized();
    return Eigen::Vector2f(-d.y(), d.x());
  };
  // The offset at each point: the mitre of its two segments, bounded at sharp turns.
  std::vector<Eigen::Vector2f> offset(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2f n0 = normal(i == 0 ? 0 : i - 1);
    const Eigen::Vector2f n1 = normal(i + 1 < p.size() ? i : i - 1);
    const Eigen::Vector2f m = (n0 + n1).normalized();
    const float cos_half = std::max(0.35f, m.dot(n1));
    offset[i] = m.allFinite() ? m * (h / cos_half) : n1 * h;
  }
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    flat_quad(p[i] - offset[i], p[i + 1] - offset[i + 1], p[i + 1] + offset[i + 1],
              p[i] + offset[i], height, out);
  }
}

void append_rectangle(const Eigen::Vector2f& min, const Eigen::Vector2f& max, float height,
                      std::vector<float>& out) {
  flat_quad(min, Eigen::Vector2f(max.x(), min.y()), max, Eigen::Vector2f(min.x(), max.y()), height,
            out);
}

}  // namespace styleirl::render
