#include "app/studio/motion_worker.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("MotionWorker", text); }

QStringList clip_names(const MotionLibrary& lib) {
  QStringList names;
  std::vector<int> count(lib.takes.size(), 0), index(lib.takes.size(), 0);
  for (const LibraryClip& c : lib.clips) ++count[c.take];
  for (const LibraryClip& c : lib.clips) {
    const QString base = QFileInfo(QString::fromStdString(lib.takes[c.take].source)).baseName();
    const int k = ++index[c.take];
    names << (count[c.take] > 1 ? QStringLiteral("%1 %2/%3").arg(base).arg(k).arg(count[c.take])
                                : base);
  }
  return names;
}

}  // namespace

LoadOutcome load_motion_library(const LibraryRequest& request) {
  LoadOutcome out;
  Result<std::vector<std::string>> files = collect_motion_files({request.path.toStdString()});
  if (!files) {
    out.error = tr("motion library: %1").arg(QString::fromStdString(files.error()));
    return out;
  }
  if (files->empty()) {
    out.error =
        tr("motion library %1 holds no motion files (.bvh, .fbx, .gltf, .glb)").arg(request.path);
    return out;
  }
  if (const QString problem = importer_problem(request.importer); !problem.isEmpty()) {
    out.error = tr("motion library %1: %2").arg(request.path, problem);
    return out;
  }
  LibraryOptions options;
  options.keep_motions = true;
  options.segment = request.segment;
  options.mirror = request.mirror;
  MotionLibrary lib =
      build_library(*files, through_helper(options, request.importer, *files, request.progress));
  if (lib.clips.empty()) {
    out.error = tr("motion library %1: none of its %2 files could be used; the first: %3")
                    .arg(request.path)
                    .arg(files->size())
                    .arg(QString::fromStdString(lib.errors.front()));
    return out;
  }
  MotionGraphParams params;
  params.threshold_m = request.graph_threshold_m;
  Result<MotionGraph> graph = build_motion_graph(lib.poses, params);
  if (!graph) {
    out.error = tr("motion graph: %1").arg(QString::fromStdString(graph.error()));
    return out;
  }
  QStringList warnings;
  for (const std::string& e : lib.errors) warnings << QString::fromStdString(e);
  for (const LibraryTake& t : lib.takes) {
    for (const std::string& w : t.warnings) warnings << QString::fromStdString(w);
  }
  QStringList names = clip_names(lib);
  std::shared_ptr<const ClipLibrary> scenario_clips;
  if (Result<ClipLibrary> clips = ClipLibrary::make(lib, *graph); clips) {
    scenario_clips = std::make_shared<const ClipLibrary>(std::move(*clips));
  } else {
    warnings << tr("the scenarios cannot use this motion library: %1")
                    .arg(QString::fromStdString(clips.error()));
  }
  out.motion = std::make_shared<const LoadedMotion>(LoadedMotion{
      request.path, std::move(lib), std::move(*graph), names, warnings, scenario_clips});
  return out;
}

BakeOutcome bake_clip_path(const LoadedMotion& motion, const QVector<int>& clips) {
  BakeOutcome out;
  std::vector<ClipRange> ranges;
  for (const LibraryClip& c : motion.library.clips) ranges.push_back(c.range);
  const std::vector<int> ids(clips.begin(), clips.end());
  Result<std::vector<PathClip>> path = path_of_clips(ranges, ids);
  if (!path) {
    out.error = tr("clip path: %1").arg(QString::fromStdString(path.error()));
    return out;
  }
  Result<ClipPath> baked = ClipPath::build(motion.library.motions, *path);
  if (!baked) {
    out.error = tr("clip path: %1").arg(QString::fromStdString(baked.error()));
    return out;
  }
  out.path = std::make_shared<const ClipPath>(std::move(*baked));
  return out;
}

void MotionWorker::load(int generation, const QString& path, bool segment, bool mirror,
                        double threshold_m) {
  LibraryRequest request{path, segment, mirror, threshold_m, importer_, {}};
  request.progress = [this, generation](int done, int total, const std::string& file) {
    emit progress(generation, done, total, QString::fromStdString(file));
  };
  LoadOutcome out = load_motion_library(request);
  emit loaded(generation, out.motion, out.error);
}

void MotionWorker::bake(int generation, const LoadedMotionPtr& motion, const QVector<int>& clips) {
  if (!motion) return;
  BakeOutcome out = bake_clip_path(*motion, clips);
  emit baked(generation, out.path, out.error);
}

}  // namespace styleirl::studio
