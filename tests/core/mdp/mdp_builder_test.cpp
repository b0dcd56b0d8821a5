#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/mdp/mdp.h"

using namespace styleirl;

namespace {
MdpBuilder two_state_builder() {
  MdpBuilder b({"a", "b"});
  b.set_gamma(0.9);
  b.add_state();
  b.add_action(1, std::vector<float>{0.f, 1.f});
  b.add_action(0, std::vector<float>{1.f, 0.f});
  b.add_state();
  b.add_action(0, std::vector<float>{0.5f, 0.5f});
  b.add_start_state(0);
  return b;
}
}  // namespace

TEST_CASE("builder makes a CSR MDP with the given arrays", "[mdp]") {
  Result<Mdp> mdp = two_state_builder().build();
  REQUIRE(mdp.ok());
  CHECK(mdp->num_states() == 2);
  CHECK(mdp->num_edges() == 3);
  CHECK(mdp->num_features() == 2);
  CHECK(mdp->num_actions(0) == 2);
  CHECK(mdp->num_actions(1) == 1);
  CHECK(mdp->next(mdp->first_edge(0) + 1) == 0);
  CHECK(mdp->phi(2)[0] == 0.5f);
  CHECK(mdp->feature_names() == std::vector<std::string>{"a", "b"});
  CHECK(mdp->array_bytes() == 3 * 8 + 3 * 4 + 6 * 4 + 1 * 4);
}

TEST_CASE("builder rejects each invalid MDP with a message naming the problem", "[mdp]") {
  SECTION("gamma outside (0,1)") {
    for (double g : {0.0, 1.0, -0.5, 1.5, std::nan("")}) {
      MdpBuilder b = two_state_builder();
      b.set_gamma(g);
      Result<Mdp> r = b.build();
      REQUIRE_FALSE(r.ok());
      CHECK_THAT(r.error(), Catch::Contains("gamma"));
    }
  }
  SECTION("a state with no actions") {
    MdpBuilder b = two_state_builder();
    b.add_state();
    Result<Mdp> r = b.build();
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("state 2 has no actions"));
  }
  SECTION("next state out of range") {
    MdpBuilder b = two_state_builder();
    b.add_action(7, std::vector<float>{0.f, 0.f});
    Result<Mdp> r = b.build();
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("state 1, action 1") && Catch::Contains("next state 7"));
  }
  SECTION("negative next state") {
    MdpBuilder b = two_state_builder();
    b.add_action(-3, std::vector<float>{0.f, 0.f});
    Result<Mdp> r = b.build();
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("next state -3"));
  }
  SECTION("non-finite feature") {
    MdpBuilder b = two_state_builder();
    b.add_action(0, std::vector<float>{0.f, std::numeric_limits<float>::infinity()});
    Result<Mdp> r = b.build();
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("state 1, action 1: phi[1]"));
  }
  SECTION("no start states, or one out of range") {
    MdpBuilder b({"a"});
    b.add_state();
    b.add_action(0, std::vector<float>{1.f});
    Result<Mdp> r = b.build();
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("no start states"));
    MdpBuilder c = two_state_builder();
    c.add_start_state(2);
    Result<Mdp> r2 = c.build();
    REQUIRE_FALSE(r2.ok());
    CHECK_THAT(r2.error(), Catch::Contains("start state 2"));
  }
  SECTION("no states, no features") {
    MdpBuilder b({"a"});
    b.add_start_state(0);
    CHECK_THAT(b.build().error(), Catch::Contains("no states"));
    MdpBuilder c(0);
    c.add_state();
    c.add_action(0, std::vector<float>{});
    c.add_start_state(0);
    CHECK_THAT(c.build().error(), Catch::Contains("no features"));
  }
}

TEST_CASE("builder rejects empty and repeated feature names", "[mdp]") {
  for (const auto& names :
       {std::vector<std::string>{"a", ""}, std::vector<std::string>{"a", "a"}}) {
    MdpBuilder b(names);
    b.add_state();
    b.add_action(0, std::vector<float>{0.f, 0.f});
    b.add_start_state(0);
    Result<Mdp> r = b.build();
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("feature 1 has an empty name") ||
                              Catch::Contains("features 0 and 1 are both named \"a\""));
  }
}
