#pragma once
// Unit meshes the renderer instances with a model matrix: triangles as interleaved
// (position, normal) floats, six per vertex. Plain C++ so tests can check them.

#include <vector>

#include <Eigen/Core>

namespace styleirl::render {

// Unit sphere at the origin: `rings` bands of latitude, `segments` of longitude.
std::vector<float> sphere_mesh(int rings, int segments);
// Open cylinder of radius 1 along +Y from y = 0 to y = 1 (the capsule's spheres cap it).
std::vector<float> cylinder_mesh(int segments);
// The unit cube [0, 1]^3 with flat face normals.
std::vector<float> cube_mesh();
// The square [-1, 1]^2 in the plane y = 0, facing +Y.
std::vector<float> ground_mesh();

// Flat triangles on the plane y = height, normals +Y, appended to out: a ribbon of `width`
// through the points (x, z) (mitred joints; consecutive equal points are skipped), and a
// rectangle.
void append_ribbon(const std::vector<Eigen::Vector2f>& points, float width, float height,
                   std::vector<float>& out);
void append_rectangle(const Eigen::Vector2f& min, const Eigen::Vector2f& max, float height,
                      std::vector<float>& out);

// Line segments of a grid as (position, normal) vertices, two per segment, normals +Y.
// major selects the major lines (every major_every cells) or the minor ones.
struct Grid;
std::vector<float> grid_lines(const Grid& grid, bool major);

}  // namespace styleirl::render
