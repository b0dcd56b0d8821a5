#include "render/meshes.h"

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

}  // namespace styleirl::render
