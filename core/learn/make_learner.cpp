#include "core/learn/make_learner.h"

#include "core/learn/convex_learner.h"
#include "core/learn/max_margin_learner.h"
#include "core/learn/projection_learner.h"

namespace styleirl {

std::string_view to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kConvex:
      return "convex";
    case Algorithm::kProjection:
      return "projection";
    case Algorithm::kMaxMargin:
      return "maxmargin";
  }
  return "unknown";
}

Result<Algorithm> parse_algorithm(std::string_view name) {
  for (Algorithm a : kAllAlgorithms) {
    if (name == to_string(a)) return a;
  }
  return Error{"unknown learner '" + std::string(name) +
               "' (choose convex, projection or maxmargin)"};
}

AlgorithmChoice recommended_algorithm(int num_features) {
  const std::string k = std::to_string(num_features);
  if (num_features <= kConvexMaxFeatures) {
    return {Algorithm::kConvex, k + " features: Convex AL's hull stays practical (at most " +
                                    std::to_string(kConvexMaxFeatures) + ")"};
  }
  return {Algorithm::kProjection,
          k + " features: Convex AL's hull would grow too large (more than " +
              std::to_string(kConvexMaxFeatures) +
              "); projection AL scales with K, as the paper advises for large feature sets"};
}

Result<std::unique_ptr<Learner>> make_learner(Algorithm algorithm, LearningProblem problem,
                                              const LearnerOptions& options) {
  if (Status s = options.validate(problem.num_features()); !s) return Error{s.error()};
  for (const Mdp* mdp : problem.mdps()) {
    if (Status s = options.oracle.solve.validate(*mdp); !s) return Error{s.error()};
  }
  switch (algorithm) {
    case Algorithm::kConvex:
      return std::unique_ptr<Learner>(new ConvexLearner(std::move(problem), options));
    case Algorithm::kProjection:
      return std::unique_ptr<Learner>(new ProjectionLearner(std::move(problem), options));
    case Algorithm::kMaxMargin:
      return std::unique_ptr<Learner>(new MaxMarginLearner(std::move(problem), options));
  }
  return Error{"unknown learner"};
}

}  // namespace styleirl
