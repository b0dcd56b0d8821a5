#pragma once
// FacetTable: Convex AL's bookkeeping per hull facet (Lee & Popovic 2010, Algorithm 1): the
// saturation mark, the amount n . mu_E - o by which mu_E is beyond the facet, and the exact
// distance from mu_E to the facet, and the choice of the facet to probe next:
//
//   - if some facet has n . mu_E - o > tolerance (mu_E is outside the hull), the non-saturated
//     facet with the largest n . mu_E - o;
//   - otherwise the non-saturated facet nearest mu_E, by exact point-to-facet distance
//     (min_norm_point.h on the facet's vertices). The plane distance o - n . mu_E is a lower
//     bound of it, so facets are taken in order of that bound and the exact distance computed
//     only until the bound exceeds the best exact one found (each is computed once per facet).
//
// The table mirrors the hull through FeatureHull::take_changes(), so an iteration costs the
// facets that changed, not all of them (10^5 in 8-D at 200 points): three heaps with lazy
// deletion (entries carry a generation; stale heap items are dropped when they surface, and the
// heaps are rebuilt when mostly stale). All coordinates are the learner's frame coordinates.

#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "core/learn/feature_hull.h"

namespace styleirl {

// Algorithm 1, line 13, as the Appendix proves it (Claims 3 and 4): whether `choice`, the open
// facet choose() returned, shows every point of Co(U) not yet found to be farther than t from
// mu_E. Every such point lies beyond an open facet (saturated facets support Co(U)), so:
//   - Claim 3 (mu_E inside or outside): if n . y_E - o < -t for every open facet, each such
//     point x has |y_E - x| >= n . (x - y_E) > o - n . y_E > t. Outside, the choice has the
//     largest n . y_E - o of the open facets.
//   - Claim 4 (mu_E inside the hull): the segment from y_E to x leaves the hull through an open
//     facet, so if every open facet is farther than t, so is x. (The printed line 13 has "<";
//     the proof needs ">".) Inside, the choice is the nearest open facet, by exact distance.
// t is the best distance found, in the frame's coordinates (t' = sqrt(t^2 - |mu_E_perp|^2) when
// mu_E lies off the span); margin, a rounding allowance, must also be exceeded.
bool certifies_best(bool outside, double beyond, double distance, double t, double margin);

class FacetTable {
 public:
  struct Entry {
    uint64_t id = 0;
    uint32_t generation = 0;
    bool alive = false;
    bool saturated = false;
    std::vector<double> normal;  // unit, outward
    double offset = 0.0;         // max over the vertices of normal . y (at least the plane's)
    double beyond = 0.0;         // normal . y_E - offset: > 0 when mu_E is beyond the facet
    double distance = -1.0;      // exact distance from y_E, -1 until computed
    std::vector<int> vertices;   // point labels
  };

  // What the table needs from the learner: point coordinates by label, mu_E's coordinates, and
  // whether a plane (normal, offset) is known to support Co(U) (some solved w equals it).
  struct Context {
    std::span<const Eigen::VectorXd> points;
    Eigen::VectorXd expert;
    std::function<bool(const std::vector<double>& normal, double offset)> known_saturated;
  };

  struct Choice {
    uint64_t id = 0;
    bool outside = false;        // mu_E is outside the hull (chosen by n . mu_E - o)
    std::vector<double> normal;  // frame coordinates
    double offset = 0.0;
    double beyond = 0.0;     // n . y_E - o: the largest over the open facets when outside
    double distance = -1.0;  // inside: the exact distance from y_E, the least over the open facets
  };

  void clear();
  void apply(const FeatureHull::Changes& changes, const Context& context);
  // The next facet to probe, or none when every facet is saturated (Algorithm 1, line 13).
  std::optional<Choice> choose(const Context& context, double outside_tolerance);
  void mark_saturated(uint64_t id);

  int64_t size() const { return live_; }
  int64_t open() const { return live_ - saturated_; }
  void for_each(const std::function<void(const Entry&)>& visit) const;

 private:
  struct Item {
    double key;
    uint32_t slot;
    uint32_t generation;
    bool exact;  // the distance heap: key is the exact distance, not the bound
  };
  struct MaxFirst {
    bool operator()(const Item& a, const Item& b) const { return a.key < b.key; }
  };
  struct MinFirst {
    bool operator()(const Item& a, const Item& b) const { return a.key > b.key; }
  };
  using MaxHeap = std::priority_queue<Item, std::vector<Item>, MaxFirst>;
  using MinHeap = std::priority_queue<Item, std::vector<Item>, MinFirst>;

  void insert(const FeatureHull::FacetList& list, size_t i, const Context& context,
              bool keep_saturated, bool saturated);
  void remove(uint64_t id);
  void fill(Entry& e, const Context& context) const;
  void push(uint32_t slot);
  bool valid(const Item& item, bool open_only) const;
  void compact_if_stale();

  std::vector<Entry> entries_;
  std::vector<uint32_t> free_;
  // Slot + 1 by the id's low 32 bits (0: none). Every live id shares one hull generation (the
  // table is cleared on a reset), so the low bits identify a facet.
  std::vector<uint32_t> slot_of_;
  uint32_t* slot_ref(uint64_t id);
  int64_t live_ = 0, saturated_ = 0;
  MaxHeap beyond_all_;   // every live facet, by n . y_E - o (is mu_E outside?)
  MaxHeap beyond_open_;  // non-saturated ones, same key (the outside choice)
  MinHeap near_open_;    // non-saturated ones, by distance bound or exact distance
};

}  // namespace styleirl
