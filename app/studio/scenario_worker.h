#pragma once
// ScenarioWorker: previews a style in an environment off the UI thread (it lives on the
// PreviewController's QThread). For a request it
// 1. takes the environment's ScenarioMdp from the studio's MdpCache (mdp_cache.h: built there
//    on this thread when it is not in, shared_ptr<const>, never copied);
// 2. solves the style's weights, or a blend of several styles' (blend.h, Lee & Popovic 2010,
//    Figure 1f), warm from the last solution on that MDP (optimal_policy.h);
// 3. rolls the policy out from a start and bakes the clips and warps into a ClipPath;
// 4. replays the environment's examples for the overlays, and takes the value per cell.
// Each request carries a generation; one that a newer request superseded before it began is
// skipped, and a newer request cancels a running build or solve (the shared PreviewCancel).
// It reads only its arguments and owns no UI object.

#include <atomic>
#include <list>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <QMap>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QVector>

#include "app/project/project_data.h"
#include "app/studio/loaded_motion.h"
#include "app/studio/mdp_cache.h"
#include "app/studio/scenario_items.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/scenario_mdp.h"
#include "core/solve/optimal_policy.h"

namespace styleirl::studio {

using ScenarioMdpPtr = std::shared_ptr<const ScenarioMdp>;
using ClipLibraryPtr = std::shared_ptr<const ClipLibrary>;

// Shared by the controller (writes) and the worker (reads).
struct PreviewCancel {
  std::atomic<int> latest{0};       // the newest request's generation
  std::atomic<bool> cancel{false};  // set when a newer request supersedes the running one
};

struct NamedExample {
  QString name, style;  // the project entry's name and the style it shows
  ScenarioExample example;
};

struct PreviewRequest {
  int generation = 0;
  ProjectItem environment;
  ClipLibraryPtr library;
  // The styles and their blend coefficients (one style: coefficient 1).
  std::vector<StyleEntry> styles;
  std::vector<double> coefficients;
  QString label;           // what the playback shows ("playful in map_crates")
  int start = 0;           // index into the environment's starts
  int steps = 80;          // the rollout's length in clips (it stops at the goal)
  int solver_threads = 0;  // ThreadCap for the solve; 0: no cap
  // The examples recorded in this environment, each replayed; those of `style` (the previewed
  // style; empty for a blend) are the overlay's paths.
  std::vector<NamedExample> examples;
  QString style;
};

// The state the character is in while path clip k plays.
struct PreviewStep {
  QString clip;  // the clip's library name (TAKE:K)
  ScenarioState state;
  WorldPose pose;
};

struct PreviewResult {
  int generation = 0;
  QString environment, label;
  QString error;  // set when nothing could be previewed
  ScenarioMdpPtr mdp;
  ClipPathPtr path;
  QVector<int> clips;  // library clip per path clip
  std::vector<PreviewStep> steps;
  Trajectory trajectory;
  std::vector<WorldPose> controller_path;             // per clip boundary
  std::vector<Eigen::Vector2f> root_path;             // the take's root (x, z) at 10 Hz
  std::vector<std::vector<WorldPose>> example_paths;  // one per request example that replays
  QStringList example_problems;                       // the others, one line each
  // Every request example by name: empty when it replays, else why not.
  QMap<QString, QString> replays;
  std::vector<double> weights;  // in the MDP's feature order
  uint64_t policy_hash = 0;     // FNV-1a of the policy's actions
  // The value per map cell (max over clips and headings), nz rows of nx; empty for navigation.
  int value_nx = 0, value_nz = 0;
  std::vector<float> cell_values;
  bool built = false;  // the MDP was built for this request (not from the cache)
  double build_seconds = 0, solve_seconds = 0, bake_seconds = 0;
  int solve_iterations = 0;
  Qt::HANDLE work_thread = nullptr;  // the thread that built and solved
};
using PreviewResultPtr = std::shared_ptr<const PreviewResult>;

class ScenarioWorker : public QObject {
  Q_OBJECT

 public:
  explicit ScenarioWorker(std::shared_ptr<PreviewCancel> cancel,
                          MdpCachePtr cache = MdpCache::shared())
      : cancel_(std::move(cancel)), cache_(std::move(cache)) {}
  // The most MDPs whose solver workspace and last solution are kept (for warm solves).
  static constexpr int kSolveStates = 3;

 public slots:
  void preview(const styleirl::studio::PreviewRequest& request);

 signals:
  void previewed(const styleirl::studio::PreviewResultPtr& result);

 private:
  struct Entry;
  Entry* mdp_for(const PreviewRequest& r, PreviewResult& out);

  std::shared_ptr<PreviewCancel> cancel_;
  MdpCachePtr cache_;
  std::list<std::shared_ptr<Entry>> solves_;  // most recently used first
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::PreviewRequest)
Q_DECLARE_METATYPE(styleirl::studio::PreviewResultPtr)
