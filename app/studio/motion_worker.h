#pragma once
// MotionWorker: loads motion libraries and bakes clip paths off the UI thread (it lives on the
// MotionController's QThread). Every motion file is imported in a helper process
// (helper_import.h), so a file that crashes the importer is one warning, not the studio's end. Each
// request carries a generation number that comes back with its result, so the controller can drop
// results a newer request has superseded. It reads only its arguments and owns no UI object.

#include <QObject>
#include <QVector>

#include "app/import_helper/import_helper.h"
#include "app/studio/helper_import.h"
#include "app/studio/loaded_motion.h"

namespace styleirl::studio {

struct LibraryRequest {
  QString path;
  bool segment = true;
  bool mirror = false;
  double graph_threshold_m = 0.1;
  import_helper::HelperOptions importer = default_import_options();
  ImportProgress progress = {};  // as each file starts, on the importing threads
};

class MotionWorker : public QObject {
  Q_OBJECT

 public:
  // The importer for the loads that follow (tests set one that crashes or hangs).
  void set_importer(const import_helper::HelperOptions& importer) { importer_ = importer; }

 public slots:
  void load(int generation, const QString& path, bool segment, bool mirror, double threshold_m);
  void bake(int generation, const styleirl::studio::LoadedMotionPtr& motion,
            const QVector<int>& clips);

 signals:
  // motion is null when nothing could be used; error then says why.
  void loaded(int generation, const styleirl::studio::LoadedMotionPtr& motion,
              const QString& error);
  void baked(int generation, const styleirl::studio::ClipPathPtr& path, const QString& error);
  // As each file of a load starts: done of total files imported, and the file.
  void progress(int generation, int done, int total, const QString& file);

 private:
  import_helper::HelperOptions importer_ = default_import_options();
};

// The work itself, callable from any thread (the worker's slots and the tests use it).
struct LoadOutcome {
  LoadedMotionPtr motion;
  QString error;
};
LoadOutcome load_motion_library(const LibraryRequest& request);
struct BakeOutcome {
  ClipPathPtr path;
  QString error;
};
BakeOutcome bake_clip_path(const LoadedMotion& motion, const QVector<int>& clips);

}  // namespace styleirl::studio
