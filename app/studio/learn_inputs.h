#pragma once
// The project's environments and examples as the learner needs them: the entries parsed with
// core/scenario's readers (an environment entry is a `styleirl-environment/1` object, an
// example entry a `styleirl-scenario-examples/1` example: docs/formats.md), and the
// environments built into ScenarioMdps, on the learn worker's thread, through the studio's
// MdpCache (mdp_cache.h), which the preview and the drive workers share: an environment the
// preview built is not built again to learn in it.

#include <map>
#include <memory>
#include <string>

#include <QString>
#include <QVector>

#include "app/project/project_data.h"
#include "app/studio/learn_request.h"
#include "app/studio/mdp_cache.h"
#include "app/studio/scenario_items.h"
#include "core/scenario/build_scenario.h"
#include "core/scenario/environment_json.h"

namespace styleirl::studio {

// The project's learning inputs for one scenario kind.
struct ProjectLearnJob {
  QString motion_library;             // ProjectData::motion_library
  QVector<ProjectItem> environments;  // the project's, all of them
  QVector<ProjectItem> examples;      // the project's, all of them
  QString scenario;                   // scenario_kind_name(): learn from this kind's examples
  LearnRequest request;               // everything but sets
};

// The learn worker's way to built scenarios: the MdpCache, on the project's clips. Those are the
// motion controller's (LoadedMotion::scenario_clips, the preview's and the recorder's too) once
// set_library() has them; before that, the library at the job's motion_library path is loaded
// here with the default import. Not thread-safe: one per worker (the cache itself is shared).
class ScenarioBuilds {
 public:
  explicit ScenarioBuilds(MdpCachePtr cache = MdpCache::shared()) : cache_(std::move(cache)) {}
  void set_library(std::shared_ptr<const ClipLibrary> library) { loaded_ = std::move(library); }
  Result<std::shared_ptr<const ScenarioMdp>> get(const QString& motion_library,
                                                 const Environment& env,
                                                 const std::atomic<bool>* cancel);

 private:
  Result<std::shared_ptr<const ClipLibrary>> library(const QString& path);
  MdpCachePtr cache_;
  std::shared_ptr<const ClipLibrary> loaded_;  // the project's, from the motion controller
  std::map<std::string, std::shared_ptr<const ClipLibrary>> libraries_;  // loaded by path
};

// The job's request with its sets filled: every example of the job's scenario kind, grouped
// by the environment it names, each environment built (cached). Entries that do not parse or
// name no environment of the project are errors naming them; environments of other kinds and
// environments without examples are left out.
Result<LearnRequest> make_learn_request(const ProjectLearnJob& job, ScenarioBuilds& builds,
                                        const std::atomic<bool>* cancel);

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::ProjectLearnJob)
