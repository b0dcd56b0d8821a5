#pragma once
// MdpCache: the studio's one store of built ScenarioMdps, shared by the preview's scenario
// worker, the learn worker and the drive worker (ARCHITECTURE.md, "The data's way", 2).
//
// - Keyed by the environment's content (environment_to_json of the parsed Environment, so two
//   entries that read the same share one MDP) and the ClipLibrary object it is built on (the
//   LoadedMotion's scenario_clips; the slot keeps the library alive, so the key never names a
//   freed one).
// - Values are shared_ptr<const ScenarioMdp>: never copied, kept alive by whoever holds one
//   after the cache lets go of it.
// - Bounded: at most capacity() MDPs stay, the least recently used goes first.
// - Thread-safe. get() builds on the calling thread, which must be a worker's, never the
//   application's (asserted). Two workers asking for the same MDP at once build it once: the
//   second waits for the first, and builds itself only if the first failed or was cancelled.
//   A waiter whose own cancel flag is set stops waiting with the error "cancelled".
// - Failed builds are not kept: asking again builds again (and names the problem again).

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>

#include <QThread>

#include "core/scenario/clip_library.h"
#include "core/scenario/environment.h"
#include "core/scenario/scenario_mdp.h"
#include "core/util/result.h"

namespace styleirl::studio {

class MdpCache {
 public:
  static constexpr size_t kDefaultCapacity = 4;
  explicit MdpCache(size_t capacity = kDefaultCapacity) : capacity_(capacity ? capacity : 1) {}
  MdpCache(const MdpCache&) = delete;
  MdpCache& operator=(const MdpCache&) = delete;

  // The studio's cache: the workers use this one unless given another (tests give their own).
  static const std::shared_ptr<MdpCache>& shared();

  struct Built {
    std::shared_ptr<const ScenarioMdp> mdp;
    bool built = false;  // built by this call (not found in the cache)
    double seconds = 0;  // the build's time when built
  };
  // The MDP of env on library, from the cache or built now (build_scenario's errors pass
  // through; a set *cancel ends a build or a wait with "cancelled"). env must be valid.
  Result<Built> get(const Environment& env, const std::shared_ptr<const ClipLibrary>& library,
                    const std::atomic<bool>* cancel = nullptr);

  size_t capacity() const { return capacity_; }
  size_t size() const;  // MDPs kept built
  int builds() const;   // builds that succeeded since the cache was made
  // The thread that built last (null before the first build).
  Qt::HANDLE last_build_thread() const;
  void clear();  // drops every MDP kept (holders keep theirs); builds under way go on

 private:
  struct Slot {
    std::string key;
    std::shared_ptr<const ClipLibrary> library;
    std::shared_ptr<const ScenarioMdp> mdp;  // null while it is being built
  };
  static std::string key_of(const Environment& env, const ClipLibrary* library);
  std::list<Slot>::iterator find(const std::string& key);
  void trim();  // drops the least recently used built slots past capacity_

  const size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;  // a build ended (its slot filled or removed)
  std::list<Slot> slots_;            // most recently used first; slots being built included
  int builds_ = 0;
  Qt::HANDLE last_thread_ = nullptr;
};

using MdpCachePtr = std::shared_ptr<MdpCache>;

}  // namespace styleirl::studio
