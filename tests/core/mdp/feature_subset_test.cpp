// select_features: the same states, actions and next states with the chosen feature columns in
// the given order; every invalid selection refused by name.

#include <catch2/catch.hpp>

#include <vector>

#include "core/mdp/feature_subset.h"
#include "core/mdp/random_mdp.h"

using namespace styleirl;

namespace {

Mdp source() {
  RandomMdpSpec spec;
  spec.states = 50;
  spec.actions = 3;
  spec.features = 5;
  spec.start_states = 2;
  spec.gamma = 0.9;
  Result<Mdp> m = make_random_mdp(spec);
  REQUIRE(m);
  return std::move(*m);
}

}  // namespace

TEST_CASE("select_features keeps the structure and takes the chosen columns in order", "[mdp]") {
  const Mdp m = source();
  const std::vector<int> keep = {3, 0};
  Result<Mdp> s = select_features(m, keep);
  REQUIRE(s);
  CHECK(s->num_features() == 2);
  CHECK(s->feature_names() == std::vector<std::string>{m.feature_names()[3], m.feature_names()[0]});
  CHECK(s->num_states() == m.num_states());
  CHECK(s->num_edges() == m.num_edges());
  CHECK(s->gamma() == m.gamma());
  CHECK(std::vector<StateId>(s->start_states().begin(), s->start_states().end()) ==
        std::vector<StateId>(m.start_states().begin(), m.start_states().end()));
  for (EdgeId e = 0; e < static_cast<EdgeId>(m.num_edges()); ++e) {
    REQUIRE(s->next(e) == m.next(e));
    REQUIRE(s->phi(e)[0] == m.phi(e)[3]);
    REQUIRE(s->phi(e)[1] == m.phi(e)[0]);
  }
  for (StateId st = 0; st < static_cast<StateId>(m.num_states()); ++st) {
    REQUIRE(s->first_edge(st) == m.first_edge(st));
  }
}

TEST_CASE("select_features refuses an empty, out-of-range or repeated selection", "[mdp]") {
  const Mdp m = source();
  CHECK(select_features(m, std::vector<int>{}).error() == "no feature is selected");
  CHECK(select_features(m, std::vector<int>{1, 5}).error() ==
        "feature selection entry 1: index 5 is outside the MDP's 5 features");
  CHECK(select_features(m, std::vector<int>{-1}).error() ==
        "feature selection entry 0: index -1 is outside the MDP's 5 features");
  CHECK(select_features(m, std::vector<int>{2, 2}).error() ==
        "feature selection entry 1: feature '" + m.feature_names()[2] + "' is selected twice");
}
