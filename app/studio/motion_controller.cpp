#include "app/studio/motion_controller.h"

#include "app/studio/motion_worker.h"
#include "app/studio/wander_path.h"

namespace styleirl::studio {

MotionController::MotionController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<LoadedMotionPtr>();
  qRegisterMetaType<ClipPathPtr>();
  qRegisterMetaType<QVector<int>>();
  worker_ = new MotionWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(this, &MotionController::request_load, worker_, &MotionWorker::load);
  connect(this, &MotionController::request_bake, worker_, &MotionWorker::bake);
  connect(worker_, &MotionWorker::loaded, this, &MotionController::on_loaded);
  connect(worker_, &MotionWorker::baked, this, &MotionController::on_baked);
  connect(worker_, &MotionWorker::progress, this,
          [this](int generation, int done, int total, const QString& file) {
            if (generation == load_generation_) emit import_progress(done, total, file);
          });
  thread_.setObjectName(QStringLiteral("motion worker"));
  thread_.start();
}

MotionController::~MotionController() {
  thread_.quit();
  thread_.wait();
}

namespace {
QString library_key(const ProjectData& d) {
  return QStringLiteral("%1|%2|%3|%4")
      .arg(d.motion_library)
      .arg(d.segment_clips)
      .arg(d.mirror_clips)
      .arg(d.graph_threshold_m, 0, 'g', 17);
}
}  // namespace

void MotionController::load_library(const ProjectData& data) {
  const bool was_busy = busy();
  wander_settings_ = data.settings;
  if (motion_ && !pending_load_ && library_key(data) == loaded_key_) {
    play_wander(data.settings);
    return;
  }
  requested_key_ = library_key(data);
  pending_load_ = ++load_generation_;
  ++bake_generation_;  // a path of the old library is no longer wanted
  pending_bake_ = 0;
  emit request_load(load_generation_, data.motion_library, data.segment_clips, data.mirror_clips,
                    data.graph_threshold_m);
  if (!was_busy) emit busy_changed(true);
}

void MotionController::set_importer(const import_helper::HelperOptions& importer) {
  QMetaObject::invokeMethod(
      worker_, [w = worker_, importer] { w->set_importer(importer); }, Qt::QueuedConnection);
}

void MotionController::play_wander(const ProjectSettings& settings) {
  wander_settings_ = settings;
  if (!motion_ || pending_load_ || !wander_enabled_) return;  // played when the library is in
  std::vector<ClipTags> tags;
  for (const LibraryClip& c : motion_->library.clips) tags.push_back(c.tags);
  const std::vector<int> ids = wander_path(motion_->graph, tags, settings.wander_clips,
                                           static_cast<unsigned>(settings.wander_seed));
  if (ids.empty()) {
    emit warning(tr("the motion graph has no cycle of clips to wander along"));
    return;
  }
  bake(QVector<int>(ids.begin(), ids.end()), tr("wander"));
}

void MotionController::play_clip(int clip) {
  if (!motion_ || clip < 0 || clip >= motion_->num_clips()) return;
  bake({clip}, motion_->clip_names[clip]);
}

void MotionController::bake(const QVector<int>& clips, const QString& label) {
  const bool was_busy = busy();
  pending_bake_ = ++bake_generation_;
  bake_clips_ = clips;
  bake_label_ = label;
  emit request_bake(bake_generation_, motion_, clips);
  if (!was_busy) emit busy_changed(true);
}

void MotionController::on_loaded(int generation, const LoadedMotionPtr& motion,
                                 const QString& error) {
  if (generation != load_generation_) return;  // superseded
  pending_load_ = 0;
  if (!motion) {
    // Nothing of the old library stays on show as if it were this project's.
    motion_.reset();
    loaded_key_.clear();
    emit warning(error);
    emit library_changed(nullptr);
    emit path_ready(nullptr, {}, QString());
    emit busy_changed(busy());
    return;
  }
  motion_ = motion;
  loaded_key_ = requested_key_;
  for (const QString& w : motion->warnings) emit warning(w);
  emit library_changed(motion_);
  play_wander(wander_settings_);
  if (!busy()) emit busy_changed(false);
}

void MotionController::on_baked(int generation, const ClipPathPtr& path, const QString& error) {
  if (generation != bake_generation_) return;
  pending_bake_ = 0;
  if (path) {
    emit path_ready(path, bake_clips_, bake_label_);
  } else {
    emit warning(error);
  }
  if (!busy()) emit busy_changed(false);
}

}  // namespace styleirl::studio
