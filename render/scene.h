#pragma once
// Scene: one frame's snapshot of what the viewport draws, in world metres with +Y up. Plain
// data with no Qt and no GL: SceneBuilder (scene_builder.h) fills it from core's poses and
// environments, GlRenderer (gl_renderer.h) draws it, pick() (picking.h) finds what is under a
// ray. A Scene is rebuilt every frame; it owns nothing but small vectors.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace styleirl::render {

struct Rgb {
  float r = 0, g = 0, b = 0;
};

// The ground grid: square cells of `cell` metres, half_cells of them on each side of centre
// (x, z), with a major line every `major_every` cells.
struct Grid {
  float cell = 0.5f;
  int half_cells = 20;
  int major_every = 4;
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  float extent() const { return cell * static_cast<float>(half_cells); }
};

// A shaded limb: a capsule from a to b. joint is the skeleton joint at b; character says
// whose limb it is (several characters may share a scene).
struct Limb {
  Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
  float radius = 0.03f;
  Rgb color;
  int character = 0;
  int joint = 0;
};

// An axis-aligned box on the ground: an obstacle (solid, casts a shadow) or a goal region
// (drawn flat and translucent). item is the caller's id for picking.
enum class BoxKind { obstacle, goal };
struct Box {
  Eigen::Vector3f min = Eigen::Vector3f::Zero(), max = Eigen::Vector3f::Zero();
  Rgb color;
  BoxKind kind = BoxKind::obstacle;
  int item = 0;
};

// A path on the floor (an example's or the controller's root path), drawn as a flat ribbon of
// `width` metres through the points (x, z).
struct FloorPath {
  std::vector<Eigen::Vector2f> points;
  Rgb color;
  float width = 0.05f;
};

// A flat coloured rectangle on the floor from (min_x, min_z) to (max_x, max_z): a heat map's cell.
struct FloorTile {
  Eigen::Vector2f min = Eigen::Vector2f::Zero(), max = Eigen::Vector2f::Zero();
  Rgb color;
};

// A ball: a bomb (solid, casts a shadow) or a blast (alpha < 1: translucent, no shadow).
struct Ball {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float radius = 0.1f;
  Rgb color;
  float alpha = 1;
};

// A short text at a point of the world (a bomb's or a tile's countdown), drawn over the picture
// by the viewport widget.
struct Label {
  Eigen::Vector3f at = Eigen::Vector3f::Zero();
  std::string text;
  Rgb color;
};

struct Scene {
  Grid grid;
  std::vector<Limb> limbs;
  std::vector<Box> boxes;
  std::vector<FloorTile> tiles;  // under the paths and shadows
  std::vector<FloorPath> paths;
  // Scenario hazards: bombs and blasts; floor slabs falling away, drawn through the ground
  // (they fall into the pit a fallen tile's dark FloorTile marks) and never picked; labels.
  std::vector<Ball> balls;
  std::vector<Box> falling;
  std::vector<Label> labels;
  bool shadows = true;
  Rgb background{0.80f, 0.83f, 0.87f};
  Rgb ground{0.90f, 0.90f, 0.88f};
  // Direction the light travels (towards the ground); shadows fall along it onto y = 0.
  Eigen::Vector3f light = Eigen::Vector3f(-0.5f, -1.0f, -0.35f).normalized();
};

}  // namespace styleirl::render
