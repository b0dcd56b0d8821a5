#pragma once
// The project's environments and examples as the learner needs them: the entries parsed with
// core/scenario's readers (an environment entry is a `styleirl-environment/1` object, an
// example entry a `styleirl-scenario-examples/1` example: docs/formats.md), and the
// environments built into ScenarioMdps, on the learn worker's thread, with a small cache.
//
// The preview's scenario worker keeps its own cache for now; both build with core's
// build_scenario from the same entries, so they can be unified behind one cache later.

#include <map>
#include <memory>
#include <string>

#include <QString>
#include <QVector>

#include "app/project/project_data.h"
#include "app/studio/learn_request.h"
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

// The worker's built scenarios, by motion library and environment text; at most `capacity`
// kept (oldest out first). Not thread-safe: one per worker.
class ScenarioBuilds {
 public:
  explicit ScenarioBuilds(size_t capacity = 6) : capacity_(capacity) {}
  Result<std::shared_ptr<const ScenarioMdp>> get(const QString& motion_library,
                                                 const Environment& env,
                                                 const std::atomic<bool>* cancel);

 private:
  Result<std::shared_ptr<const ClipLibrary>> library(const QString& path);
  size_t capacity_;
  std::map<std::string, std::shared_ptr<const ClipLibrary>> libraries_;
  std::vector<std::pair<std::string, std::shared_ptr<const ScenarioMdp>>> built_;  // oldest first
};

// The job's request with its sets filled: every example of the job's scenario kind, grouped
// by the environment it names, each environment built (cached). Entries that do not parse or
// name no environment of the project are errors naming them; environments of other kinds and
// environments without examples are left out.
Result<LearnRequest> make_learn_request(const ProjectLearnJob& job, ScenarioBuilds& builds,
                                        const std::atomic<bool>* cancel);

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::ProjectLearnJob)
