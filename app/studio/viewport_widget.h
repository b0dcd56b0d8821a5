#pragma once
// ViewportWidget: the OpenGL view in the window's centre (after Qt's hellogl2). Each frame it
// samples the playback's pose, builds a render::Scene (the character, the selected
// environment's obstacles and goal, the ground grid) and draws it with render::GlRenderer. GL
// objects are made in initializeGL and freed when the context announces its destruction.
//
// Mouse: left drag orbits, right or middle drag pans (and stops following), the wheel zooms, a
// click picks what is under the cursor (in logical pixels, so high-DPI screens pick what they
// show). The follow camera keeps the character's root in view.

#include <functional>

#include <QElapsedTimer>
#include <QOpenGLWidget>

class QLabel;

#include "app/studio/environment_shapes.h"
#include "app/studio/preview_overlays.h"
#include "core/scenario/scenario_mdp.h"
#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/scene.h"

namespace styleirl::studio {

class Playback;

class ViewportWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit ViewportWidget(Playback* playback, QWidget* parent = nullptr);
  ~ViewportWidget() override;

  render::OrbitCamera& camera() { return camera_; }
  QString gl_renderer() const { return renderer_.renderer_name(); }
  bool follow() const { return follow_; }
  bool show_state() const { return show_state_; }
  // The scene of the current moment, as paintGL draws it.
  render::Scene build_scene() const;
  // Renders continuously (the next frame is requested when one is shown): --bench-frames.
  void set_continuous(bool on);
  // Puts the camera's target on the character at once (after a seek, or for a screenshot).
  void snap_camera();
  // Called on every frame's scene before it is drawn or picked (the environment editor's marks).
  void set_scene_decorator(std::function<void(render::Scene&)> decorate) {
    decorate_ = std::move(decorate);
  }

 public slots:
  void set_environment(const styleirl::studio::EnvironmentShapes& shapes);
  void set_grid_cell(double metres);
  void set_shadows(bool on);
  void set_follow(bool on);
  // The state overlay: the clip playing, the time, the character's position and cell.
  void set_show_state(bool on);
  // The preview whose paths, values and state the overlays show while its take plays.
  void set_preview(const styleirl::studio::PreviewResultPtr& preview);
  void set_overlays(const styleirl::studio::OverlayToggles& toggles);
  // Paths drawn on the floor beside the preview's (Compare: the other side's controller path).
  void set_extra_paths(const std::vector<render::FloorPath>& paths);
  // The MDP states the take `path` plays (its clip k from states[k]): while that take plays, the
  // scenario's bombs and floor tiles are drawn at the playback's time and the state overlay
  // gives their timers (hazard_overlays.h). Null mdp: none.
  void set_shown_states(const std::shared_ptr<const styleirl::ScenarioMdp>& mdp,
                        const std::vector<styleirl::StateId>& states, const void* path);

 public:
  const OverlayToggles& overlays() const { return overlays_; }

 signals:
  void follow_changed(bool on);
  void picked(const QString& description);
  void gl_failed(const QString& message);
  void frame_drawn();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void release_gl();
  void update_follow();
  QString describe_pick(float x, float y) const;
  void update_state_label();
  void draw_labels(const render::Scene& scene);
  QString hazard_line(int k) const;  // the state overlay's bomb or tile timers at clip k

  Playback* playback_;
  render::GlRenderer renderer_;
  render::OrbitCamera camera_;
  EnvironmentShapes shapes_;
  PreviewResultPtr preview_;
  std::shared_ptr<const ScenarioMdp> shown_mdp_;
  std::vector<StateId> shown_states_;
  const void* shown_path_ = nullptr;
  OverlayToggles overlays_;
  std::vector<render::FloorPath> extra_paths_;
  double grid_cell_ = 0.5;
  bool shadows_ = true, follow_ = true, show_state_ = false, continuous_ = false, snap_ = true;
  QPointF press_pos_, last_pos_;
  bool dragged_ = false;
  QElapsedTimer frame_timer_;
  std::function<void(render::Scene&)> decorate_;
  QLabel* state_label_ = nullptr;  // the state overlay, a child widget over the GL picture
  std::vector<QLabel*> labels_;    // the scene's labels (bomb and tile countdowns), children too
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::EnvironmentShapes)
