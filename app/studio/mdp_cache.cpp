#include "app/studio/mdp_cache.h"

#include <chrono>

#include <QCoreApplication>

#include "core/scenario/build_scenario.h"
#include "core/scenario/environment_json.h"

namespace styleirl::studio {

namespace {

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(); }

}  // namespace

const std::shared_ptr<MdpCache>& MdpCache::shared() {
  static const std::shared_ptr<MdpCache> cache = std::make_shared<MdpCache>();
  return cache;
}

std::string MdpCache::key_of(const Environment& env, const ClipLibrary* library) {
  return std::to_string(reinterpret_cast<uintptr_t>(library)) + '\n' + environment_to_json(env);
}

std::list<MdpCache::Slot>::iterator MdpCache::find(const std::string& key) {
  for (auto it = slots_.begin(); it != slots_.end(); ++it) {
    if (it->key == key) return it;
  }
  return slots_.end();
}

void MdpCache::trim() {
  size_t kept = 0;
  for (auto it = slots_.begin(); it != slots_.end();) {
    if (it->mdp && ++kept > capacity_) {
      it = slots_.erase(it);
    } else {
      ++it;
    }
  }
}

Result<MdpCache::Built> MdpCache::get(const Environment& env,
                                      const std::shared_ptr<const ClipLibrary>& library,
                                      const std::atomic<bool>* cancel) {
  // Building is long work: never on the UI thread.
  Q_ASSERT(!QCoreApplication::instance() ||
           QThread::currentThread() != QCoreApplication::instance()->thread());
  if (!library) return Error{"no motion library is loaded"};
  const std::string key = key_of(env, library.get());
  std::unique_lock lock(mutex_);
  for (;;) {
    auto it = find(key);
    if (it == slots_.end()) break;  // nobody has it: this thread builds it
    if (it->mdp) {
      slots_.splice(slots_.begin(), slots_, it);
      return Built{it->mdp, false, 0};
    }
    // Another worker is building it: wait for that build, checking this caller's cancel.
    if (cancelled(cancel)) return Error{"cancelled"};
    changed_.wait_for(lock, std::chrono::milliseconds(20));
  }
  slots_.push_front(Slot{key, library, nullptr});
  lock.unlock();

  const auto t0 = std::chrono::steady_clock::now();
  BuildOptions options;
  options.cancel = cancel;
  Result<std::shared_ptr<const ScenarioMdp>> mdp = build_scenario(env, library, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  lock.lock();
  auto it = find(key);
  // The slot is this call's: nobody else fills or removes a slot being built (clear() keeps it).
  if (!mdp) {
    if (it != slots_.end()) slots_.erase(it);
    changed_.notify_all();
    return Error{mdp.error()};
  }
  if (it != slots_.end()) {
    it->mdp = *mdp;
    slots_.splice(slots_.begin(), slots_, it);
  }
  ++builds_;
  last_thread_ = QThread::currentThreadId();
  trim();
  changed_.notify_all();
  return Built{*mdp, true, seconds};
}

size_t MdpCache::size() const {
  std::lock_guard lock(mutex_);
  size_t n = 0;
  for (const Slot& s : slots_) n += s.mdp ? 1 : 0;
  return n;
}

int MdpCache::builds() const {
  std::lock_guard lock(mutex_);
  return builds_;
}

Qt::HANDLE MdpCache::last_build_thread() const {
  std::lock_guard lock(mutex_);
  return last_thread_;
}

void MdpCache::clear() {
  std::lock_guard lock(mutex_);
  for (auto it = slots_.begin(); it != slots_.end();) {
    it = it->mdp ? slots_.erase(it) : std::next(it);
  }
}

}  // namespace styleirl::studio
