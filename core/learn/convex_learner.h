#pragma once
// Convex apprenticeship learning (Lee & Popovic 2010, Section 4.3, Algorithm 1).
//
// U is the set of feature expectations of policies optimal for some w; solving w returns the
// point of U that maximizes w . x, so Co(U) is known only through such queries. The learner
// keeps H, the convex hull of the points found so far (feature_hull.h, incremental Qhull).
// Facet f of H has outward unit normal n(f) and offset o(f): n . x <= o on H.
//
//   Phase 1 ("initial", "al"): the projection method (Abbeel & Ng) until the points span K
//     dimensions (Algorithm 1, line 1).
//   Phase 1b ("probe"), when AL stops adding dimensions (its new point lies in the current
//     affine span, or its mixture reaches mu_E): solve w = +u and -u for each u of an
//     orthonormal basis of the span's orthogonal complement. A point off the span raises the
//     dimension; if all 2(K - d) probes return points on the span, every x in Co(U) has
//     u . x constant for all such u, so Co(U) lies in the d-dimensional affine span and the
//     learner works there (affine_frame.h; degenerate features, K = 1, single-action MDPs).
//   Phase 2 ("outside" / "inside"): per iteration (Algorithm 1's loop),
//     - if mu_E is outside H (some facet has n . mu_E - o > tolerance): pick the non-saturated
//       facet maximizing n(f) . mu_E - o(f); otherwise the non-saturated facet nearest mu_E,
//       by the exact point-to-facet distance (min_norm_point.h on the facet's vertices,
//       branch-and-bound over facets ordered by their plane distance, distances cached per
//       facet);
//     - solve w = n(f), giving mu(n(f)); if n(f) . mu(n(f)) <= o(f) + tolerance, f is
//       saturated: its plane supports Co(U), so f is a facet of Co(U) (Appendix, Claims 3-4)
//       and no later point lies beyond it; else mu(n(f)) is new and goes into H;
//     - stop (line 13) when no non-saturated facet remains ("converged": then H = Co(U), every
//       vertex of Co(U) has been found), or as soon as the chosen open facet proves by Claim 3
//       (mu_E outside) or Claim 4 (inside) that every vertex not yet found is farther from
//       mu_E than the best one found ("certified", facet_table.h: certifies_best). In the
//       reduced frame the test uses mu_E's projection and t' = sqrt(t^2 - |mu_E_perp|^2).
//       Either way the answer is the nearest to mu_E of all the policies the solver can return
//       (the vertices of Co(U) under the tie rule), not of every deterministic policy; and
//       only if no facet was closed by the rounding guard and mu is the infinite-horizon one
//       (with --horizon example mu(w) is not the maximiser of w . mu: result().certified is
//       false). After refinement the proof starts over.
//   The result is the discovered w with the smallest ||mu_E - mu(w)|| (Eq. 8).
//
// Saturation marks stay valid across insertions: a saturated facet's plane supports Co(U), so
// no later point is beyond it and Qhull keeps the facet (and its id). Marks are kept per facet
// id (facet_table.h, which follows the hull's changes instead of rescanning it); a facet seen
// for the first time (after a rebuild) is saturated when some solved w equals its normal
// (within 1e-8) with w . mu(w) <= o + tolerance, since every solved w gives a supporting plane
// of Co(U).
//
// Refinement (Section 4.4): every policy's mu changes with the new examples, so the hull is
// rebuilt once from the updated points (one Qhull construction, no re-solving of old examples)
// and the saturation marks are recovered from the solved w's as above; then the loop resumes.
//
// Tolerances (LearnerOptions, relative to mu_scale()): saturation_tolerance for saturation,
// "outside" and duplicate points; span_tolerance for the affine span. The span tolerance is
// coarser (1e-6) because features are floats: a feature that is a linear combination of others
// in exact arithmetic is one only to float rounding (~1e-7 relative), and a hull across that
// rounding noise would be a sliver whose facet normals measure nothing but noise.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/learn/affine_frame.h"
#include "core/learn/facet_table.h"
#include "core/learn/feature_hull.h"
#include "core/learn/learner.h"
#include "core/learn/projection_learner.h"

namespace styleirl {

class ConvexLearner : public Learner {
 public:
  // options must pass options.validate(problem.num_features()).
  ConvexLearner(LearningProblem problem, const LearnerOptions& options);
  std::string_view name() const override { return "convex"; }

  // Introspection (tests, UI): the current hull's facets in feature space.
  struct Facet {
    std::vector<double> normal;  // unit, K entries
    double offset = 0.0;         // normal . x <= offset on the hull
    bool saturated = false;
    std::vector<size_t> policies;  // the policies whose mu are the facet's vertices
  };
  std::vector<Facet> facets() const;
  int span_dimension() const { return frame_.dim(); }
  bool hull_built() const { return hull_.has_value(); }
  const FeatureHull* hull() const { return hull_ ? &*hull_ : nullptr; }
  size_t num_points() const { return points_.size(); }
  size_t point_policy(int label) const { return points_[label].policy; }  // hull label -> policy
  int64_t forced_saturations() const { return forced_saturations_; }
  // The claim that certified the stop (3: mu_E outside, 4: inside), 0 if none did.
  int certifying_claim() const { return certifying_claim_; }

 private:
  enum class Phase { kInitial, kAl, kProbe, kHull };

  Result<Outcome> iterate(LearnerReport& report) override;
  void on_examples_added() override;

  // Adds policy j's mu as a point unless it duplicates one, and into the hull if it is built.
  // kGrew: the span's dimension grew (the hull is dropped, to be rebuilt in the new frame).
  enum class Insert { kDuplicate, kAdded, kNotOutside, kGrew };
  Result<Insert> add_point(size_t policy);
  Status build_hull();
  FacetTable::Context context() const;
  // Some solved w is this facet's normal and supports Co(U) at its offset (frame coordinates).
  bool known_saturated(const std::vector<double>& normal, double offset) const;
  void note_solved();  // adds the policies solved since the last call to solved_
  void reset_probes();

  AffineFrame frame_;
  Phase phase_ = Phase::kInitial;
  ProjectionMixture mixture_;
  struct Point {
    size_t policy;
    std::vector<double> x;  // mu, K entries
  };
  std::vector<Point> points_;
  std::vector<Eigen::VectorXd> coords_;  // the points' frame coordinates (hull labels index both)
  std::vector<Eigen::VectorXd> probes_;  // pending probe directions (K-space)
  bool probes_ready_ = false;
  std::optional<FeatureHull> hull_;
  FacetTable table_;
  std::vector<std::pair<double, size_t>> solved_;  // (w[0], policy), sorted: known_saturated
  int64_t forced_saturations_ = 0;  // facets closed by the rounding guard in iterate()
  int certifying_claim_ = 0;
  double last_insert_seconds_ = 0.0;  // the last hull insertion's Qhull and table time
  bool proves_answer() const override;
  // Claims 3-4 for the chosen facet, with the best distance in the frame (see facet_table.h).
  bool certified_by(const FacetTable::Choice& choice) const;
};

}  // namespace styleirl
