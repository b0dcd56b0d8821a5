#pragma once
// DriveWorker: the recorder's work off the UI thread (it lives on DriveController's QThread):
// building the ScenarioMdp of the environment being driven in, and baking the recording's
// trajectory into a ClipPath as it grows. Each request carries a generation that comes back
// with its result, so the controller drops results a newer request superseded. It reads only
// its arguments (immutable, shared) and owns no UI object.

#include <memory>

#include <QJsonObject>
#include <QObject>
#include <QString>

#include "app/studio/loaded_motion.h"
#include "app/studio/mdp_cache.h"
#include "core/mdp/trajectory.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/environment.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl::studio {

using ScenarioMdpPtr = std::shared_ptr<const ScenarioMdp>;

// The core environment of a project's environment entry: an entry that is a
// `styleirl-environment/1` object (it has "format" or "size_m") is read as one; an entry of
// the navigation or open-ground scenario with no description of its own is the shipped
// navigation environment. The environment takes the entry's name (examples name it).
Result<Environment> environment_of_item(const QString& name, const QJsonObject& json);

// The MDP the recorder drives in, from the entry and the project's motion (whose clips, in
// order, are the ClipLibrary's: ScenarioMdp::library_clip() indexes LoadedMotion's clips),
// through the studio's MdpCache: the preview's MDP of the same environment, when it built one,
// is this one. The clips are the motion's scenario_clips; when it has none, a ClipLibrary made
// from it, kept in *library between calls (null: make one). Call it on a worker thread.
Result<ScenarioMdpPtr> build_drive_mdp(const QString& name, const QJsonObject& json,
                                       const LoadedMotionPtr& motion,
                                       std::shared_ptr<const ClipLibrary>* library,
                                       MdpCache& cache = *MdpCache::shared());

class DriveWorker : public QObject {
  Q_OBJECT

 public slots:
  void build(int generation, const QString& name, const QJsonObject& json,
             const styleirl::studio::LoadedMotionPtr& motion);
  void bake(int generation, const styleirl::studio::ScenarioMdpPtr& mdp,
            const styleirl::Trajectory& trajectory);

 signals:
  void built(int generation, const styleirl::studio::ScenarioMdpPtr& mdp, const QString& error);
  void baked(int generation, const styleirl::studio::ClipPathPtr& path, const QString& error);

 private:
  LoadedMotionPtr motion_;  // the motion library_ was made from
  std::shared_ptr<const ClipLibrary> library_;
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::ScenarioMdpPtr)
Q_DECLARE_METATYPE(styleirl::Trajectory)
