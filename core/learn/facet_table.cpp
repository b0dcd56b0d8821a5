#include "core/learn/facet_table.h"

#include <algorithm>
#include <cassert>

#include "core/learn/min_norm_point.h"

namespace styleirl {

void FacetTable::clear() {
  entries_.clear();
  free_.clear();
  std::fill(slot_of_.begin(), slot_of_.end(), 0);
  live_ = saturated_ = 0;
  beyond_all_ = {};
  beyond_open_ = {};
  near_open_ = {};
}

void FacetTable::fill(Entry& e, const Context& context) const {
  const Eigen::Map<const Eigen::VectorXd> n(e.normal.data(),
                                            static_cast<Eigen::Index>(e.normal.size()));
  for (int v : e.vertices) e.offset = std::max(e.offset, n.dot(context.points[v]));
  e.beyond = n.dot(context.expert) - e.offset;
  e.distance = -1.0;
}

void FacetTable::push(uint32_t slot) {
  const Entry& e = entries_[slot];
  beyond_all_.push({e.beyond, slot, e.generation, false});
  if (e.saturated) return;
  beyond_open_.push({e.beyond, slot, e.generation, false});
  near_open_.push({std::max(0.0, -e.beyond), slot, e.generation, false});
}

void FacetTable::insert(const FeatureHull::FacetList& list, size_t i, const Context& context,
                        bool keep_saturated, bool saturated) {
  uint32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    free_.pop_back();
  } else {
    slot = static_cast<uint32_t>(entries_.size());
    entries_.emplace_back();
  }
  Entry& e = entries_[slot];  // a recycled slot keeps its vectors' capacity
  e.id = list.id(i);
  ++e.generation;
  e.alive = true;
  e.normal.assign(list.normal(i).begin(), list.normal(i).end());
  e.offset = list.offset(i);
  e.vertices.assign(list.labels(i).begin(), list.labels(i).end());
  fill(e, context);
  e.saturated = keep_saturated ? saturated : context.known_saturated(e.normal, e.offset);
  *slot_ref(e.id) = slot + 1;
  ++live_;
  if (e.saturated) ++saturated_;
  push(slot);
}

void FacetTable::remove(uint64_t id) {
  uint32_t* ref = slot_ref(id);
  if (*ref == 0 || entries_[*ref - 1].id != id) return;
  const uint32_t slot = *ref - 1;
  Entry& e = entries_[slot];
  e.alive = false;
  ++e.generation;
  --live_;
  if (e.saturated) --saturated_;
  e.saturated = false;
  free_.push_back(slot);
  *ref = 0;
}

uint32_t* FacetTable::slot_ref(uint64_t id) {
  const uint64_t low = id & 0xffffffffULL;
  if (low >= slot_of_.size()) slot_of_.resize(std::max<size_t>(low + 1, 2 * slot_of_.size()), 0);
  return &slot_of_[low];
}

void FacetTable::apply(const FeatureHull::Changes& changes, const Context& context) {
  if (changes.reset) clear();
  for (uint64_t id : changes.removed) remove(id);
  for (size_t i = 0; i < changes.added.size(); ++i) insert(changes.added, i, context, false, false);
  for (size_t i = 0; i < changes.modified.size(); ++i) {
    // A merge changed the facet's vertices but not its plane: the same saturation.
    const uint32_t slot = *slot_ref(changes.modified.id(i));
    const bool saturated = slot != 0 && entries_[slot - 1].saturated;
    remove(changes.modified.id(i));
    insert(changes.modified, i, context, true, saturated);
  }
  compact_if_stale();
}

bool FacetTable::valid(const Item& item, bool open_only) const {
  const Entry& e = entries_[item.slot];
  return e.alive && e.generation == item.generation && !(open_only && e.saturated);
}

void FacetTable::compact_if_stale() {
  const size_t limit = 4 * static_cast<size_t>(live_) + 4096;
  if (beyond_all_.size() < limit && beyond_open_.size() < limit && near_open_.size() < limit)
    return;
  beyond_all_ = {};
  beyond_open_ = {};
  near_open_ = {};
  for (uint32_t slot = 0; slot < entries_.size(); ++slot) {
    if (!entries_[slot].alive) continue;
    push(slot);
    const Entry& e = entries_[slot];
    if (!e.saturated && e.distance >= 0.0) near_open_.push({e.distance, slot, e.generation, true});
  }
}

void FacetTable::mark_saturated(uint64_t id) {
  const uint32_t slot = *slot_ref(id);
  if (slot == 0 || entries_[slot - 1].id != id) return;
  Entry& e = entries_[slot - 1];
  if (e.saturated) return;
  e.saturated = true;  // its open-heap items become stale
  ++saturated_;
}

bool certifies_best(bool outside, double beyond, double distance, double t, double margin) {
  if (outside) return beyond < -(t + margin);  // Claim 3
  return distance > t + margin;                // Claim 4
}

std::optional<FacetTable::Choice> FacetTable::choose(const Context& context,
                                                     double outside_tolerance) {
  if (open() == 0) return std::nullopt;
  while (!beyond_all_.empty() && !valid(beyond_all_.top(), false)) beyond_all_.pop();
  const bool outside = !beyond_all_.empty() && beyond_all_.top().key > outside_tolerance;
  uint32_t slot = 0;
  if (outside) {
    while (!valid(beyond_open_.top(), true)) beyond_open_.pop();
    slot = beyond_open_.top().slot;
  } else {
    while (true) {
      const Item top = near_open_.top();
      if (!valid(top, true)) {
        near_open_.pop();
        continue;
      }
      if (top.exact) {
        slot = top.slot;
        break;
      }
      near_open_.pop();
      Entry& e = entries_[top.slot];
      if (e.distance < 0.0) {
        Eigen::MatrixXd vertices(context.expert.size(),
                                 static_cast<Eigen::Index>(e.vertices.size()));
        for (size_t i = 0; i < e.vertices.size(); ++i) {
          vertices.col(static_cast<Eigen::Index>(i)) = context.points[e.vertices[i]];
        }
        e.distance =
            (nearest_point_in_hull(vertices, context.expert).point - context.expert).norm();
        near_open_.push({e.distance, top.slot, e.generation, true});
      }
    }
  }
  const Entry& e = entries_[slot];
  return Choice{e.id, outside, e.normal, e.offset, e.beyond, outside ? -1.0 : e.distance};
}

void FacetTable::for_each(const std::function<void(const Entry&)>& visit) const {
  for (const Entry& e : entries_) {
    if (e.alive) visit(e);
  }
}

}  // namespace styleirl
