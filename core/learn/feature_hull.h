#pragma once
// FeatureHull: the convex hull of the feature expectations Convex AL has found (Lee & Popovic
// 2010, Section 4.3, Algorithm 1), kept incrementally: each new point goes into the existing
// hull (Qhull's qh_addpoint on the same qhT context), so an iteration costs the facets the point
// sees, not a rebuild. The hull is built by Qhull (Barber, Dobkin & Huhdanpaa 1996), reentrant
// C API (libqhull_r).
//
// Qhull options: "qhull Qs Pp". Qhull's default precision handling merges facets that are
// coplanar or not clearly convex ("C-0" in 2-4 dimensions, "Qx" from 5), so coplanar points and
// facets that would be degenerate under exact triangulation come out as one non-simplicial
// facet with all its coplanar vertices; facet normals are unit and outward, and every hull
// point is on the inner side of every facet within Qhull's rounding. "Qs" searches all points
// for the initial simplex (the default shortcut can call thin 8-D inputs singular); "Pp" keeps
// precision warnings out of the error text. Not used: "Qt" (triangulated output is a
// post-process after which points cannot be added, and it makes zero-area facets) and "QJ"
// (joggle perturbs the input and restarts the whole construction, so it cannot be
// incremental). QJ is the fallback: if Qhull ever reports an error, the hull is rebuilt from all
// its points with the same options and, failing that, with "QJ" (and from then on rebuilt with
// QJ for every added point). A hull that cannot be built even so returns the error.
//
// Qhull reports errors by longjmp to qh->errexit, and calls exit() if no handler is set. Every
// call into Qhull here is either qh_new_qhull (which sets its own handler) or runs under a
// setjmp with qh->NOerrexit cleared, so Qhull never ends the process. Its messages go to an
// in-memory stream and come back in the Error.
//
// Dimension 1 (points on a line) is handled without Qhull: two "facets", the extreme points,
// with normals -1 and +1. Dimension 0 is not a hull (the learner handles a single point).
//
// Facet ids are unique for the lifetime of the FeatureHull; a facet that survives an insertion
// keeps its id. rebuilds() counts reconstructions (error recovery): after one every id is new.
//
// Change tracking: take_changes() returns the facets removed, added and modified since the last
// call, so a caller can keep per-facet data without scanning every facet each iteration (the
// hull of 200 points in 8-D has ~10^5 facets; an insertion touches a few thousand). Removed
// facets are the ones the new point sees (found before qh_addpoint with Qhull's own visibility
// test, as qh_findhorizon does); added and modified ones are the tail of Qhull's facet list,
// where qh_addpoint puts the new facets and the old ones it merged, back to the last facet the
// point did not see. If the facet count then disagrees with Qhull's, or the walk goes wrong, the
// changes fall back to a reset listing every facet (rescans() counts these); a full comparison
// every 64 insertions (verify()) bounds what a miss could cost.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace styleirl {

class FeatureHull {
 public:
  struct FacetView {
    uint64_t id = 0;                 // unique within this hull (across rebuilds, too)
    std::span<const double> normal;  // unit, outward, dim() entries
    double offset = 0.0;             // the facet's plane is normal . x = offset
    int num_vertices = 0;
    const void* handle = nullptr;  // for vertex_labels()
  };

  // The hull of n points (row-major n x dim) with the given labels. dim >= 1 and the points
  // must span dim dimensions (so n >= dim + 1); otherwise, or if Qhull fails, an error.
  static Result<FeatureHull> build(int dim, std::span<const double> points,
                                   std::span<const int> labels);

  FeatureHull(FeatureHull&&) noexcept;
  FeatureHull& operator=(FeatureHull&&) noexcept;
  ~FeatureHull();

  int dim() const;
  // Adds a point (dim entries). Returns true when it was outside and is now a hull vertex,
  // false when it was inside or on the hull (within Qhull's tolerance) and was ignored.
  Result<bool> add(std::span<const double> point, int label);

  // Facets as flat arrays (an insertion in 8-D makes thousands; no allocation per facet).
  class FacetList {
   public:
    size_t size() const { return ids_.size(); }
    uint64_t id(size_t i) const { return ids_[i]; }
    std::span<const double> normal(size_t i) const {
      return {normals_.data() + i * dim_, static_cast<size_t>(dim_)};
    }
    double offset(size_t i) const { return offsets_[i]; }  // normal . x = offset on the plane
    std::span<const int> labels(size_t i) const {
      return {labels_.data() + starts_[i], static_cast<size_t>(starts_[i + 1] - starts_[i])};
    }
    void push(uint64_t id, std::span<const double> normal, double offset,
              std::span<const int> labels);
    void clear(int dim);

   private:
    int dim_ = 0;
    std::vector<uint64_t> ids_;
    std::vector<double> normals_;
    std::vector<double> offsets_;
    std::vector<int> starts_{0};
    std::vector<int> labels_;
  };
  struct Changes {
    bool reset = false;  // every earlier facet is gone; `added` lists all facets
    std::vector<uint64_t> removed;
    FacetList added;
    FacetList modified;  // same id, other vertices (a merge)
  };
  // The changes since the last clear_changes() (the first after build() is a reset). Apply
  // removed, then added, then modified. Clearing keeps the lists' memory for the next insertion.
  const Changes& changes() const;
  void clear_changes();
  Changes take_changes();  // changes(), moved out, then clear_changes()
  // Compares the tracked facets with a full scan and turns the pending changes into a reset if
  // they differ (add() does this every 64 insertions; callers may before trusting "no facet
  // left"). Returns true if they agreed.
  bool verify();
  int rescans() const;

  // Calls visit for every facet (a full scan). Views are valid only during the call.
  void for_each_facet(const std::function<void(const FacetView&)>& visit) const;
  // The labels of a facet's vertices (cleared first).
  void vertex_labels(const FacetView& facet, std::vector<int>& out) const;

  int64_t num_facets() const;
  int64_t num_vertices() const;
  int rebuilds() const;  // constructions after the first (error recovery)
  bool joggled() const;  // the "QJ" fallback is in use
  const std::string& options() const;

 private:
  struct Impl;
  explicit FeatureHull(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace styleirl
