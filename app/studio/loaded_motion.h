#pragma once
// LoadedMotion: a motion library as the studio plays it, made on the motion worker and then
// shared read-only (shared_ptr<const>) by the clip browser, the playback and the viewport.

#include <memory>
#include <string>
#include <vector>

#include <QMetaType>
#include <QString>
#include <QStringList>

#include "core/motion/graph/motion_graph.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/playback/clip_path.h"
#include "core/scenario/clip_library.h"

namespace styleirl::studio {

struct LoadedMotion {
  QString path;
  MotionLibrary library;  // with its takes kept (keep_motions)
  MotionGraph graph;
  QStringList clip_names;  // one per clip: the take's file name, and the clip's place in it
  QStringList warnings;    // files left out, takes with problems
  // The same clips, in the same order, as the scenarios build on them (clip_library.h); null
  // when they could not be made (a warning says why).
  std::shared_ptr<const ClipLibrary> scenario_clips;

  int num_clips() const { return static_cast<int>(library.clips.size()); }
};

using LoadedMotionPtr = std::shared_ptr<const LoadedMotion>;
using ClipPathPtr = std::shared_ptr<const ClipPath>;

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::LoadedMotionPtr)
Q_DECLARE_METATYPE(styleirl::studio::ClipPathPtr)
