#pragma once
// MotionController: the UI thread's side of the motion worker. It owns the worker's thread,
// sends it requests (load the project's motion library, bake a path of clips) and keeps only
// the newest request's result: each request bumps a generation and older results are dropped.
// While a request is out, busy() is true.

#include <QObject>
#include <QThread>
#include <QVector>

#include "app/import_helper/import_helper.h"
#include "app/project/project_data.h"
#include "app/studio/loaded_motion.h"

namespace styleirl::studio {

class MotionWorker;

class MotionController : public QObject {
  Q_OBJECT

 public:
  explicit MotionController(QObject* parent = nullptr);
  ~MotionController() override;

  const LoadedMotionPtr& motion() const { return motion_; }
  bool busy() const { return pending_load_ != 0 || pending_bake_ != 0; }

  // Loads data's motion library (unless it is the one loaded, with the same options); when it
  // is in, bakes the settings' wander path.
  void load_library(const ProjectData& data);
  // Bakes the wander path of the loaded library (see wander_path.h).
  void play_wander(const ProjectSettings& settings);
  // Off: play_wander does nothing (a project with styles previews them instead).
  void set_wander_enabled(bool on) { wander_enabled_ = on; }
  // Bakes one clip of the loaded library (the clip browser's preview).
  void play_clip(int clip);
  // The importer the next loads run (helper_import.h; the tests give one that crashes).
  void set_importer(const import_helper::HelperOptions& importer);

 signals:
  // motion is null when the project's library could not be loaded (warning says why).
  void library_changed(const styleirl::studio::LoadedMotionPtr& motion);
  // A path is baked; label says what it is ("walk 1/2", "wander"). Null with no library.
  void path_ready(const styleirl::studio::ClipPathPtr& path, const QVector<int>& clips,
                  const QString& label);
  void busy_changed(bool busy);
  // While a library loads, as each file starts: done of total files imported, and the file.
  void import_progress(int done, int total, const QString& file);
  void warning(const QString& text);

  // To the worker.
  void request_load(int generation, const QString& path, bool segment, bool mirror,
                    double threshold_m);
  void request_bake(int generation, const styleirl::studio::LoadedMotionPtr& motion,
                    const QVector<int>& clips);

 private:
  void bake(const QVector<int>& clips, const QString& label);
  void on_loaded(int generation, const LoadedMotionPtr& motion, const QString& error);
  void on_baked(int generation, const ClipPathPtr& path, const QString& error);

  QThread thread_;
  MotionWorker* worker_ = nullptr;  // lives on thread_, deleted when it finishes
  LoadedMotionPtr motion_;
  ProjectSettings wander_settings_;
  QString loaded_key_, requested_key_;  // path and options of motion_ / of the newest load
  int load_generation_ = 0, bake_generation_ = 0;
  int pending_load_ = 0, pending_bake_ = 0;
  bool wander_enabled_ = true;
  QVector<int> bake_clips_;
  QString bake_label_;
};

}  // namespace styleirl::studio
