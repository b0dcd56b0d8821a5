// Where two rollouts from one start part (Compare's "the paths part at clip k").

#include <catch2/catch.hpp>

#include "app/studio/compare_controller.h"

using styleirl::Step;
using styleirl::Trajectory;
using styleirl::studio::first_difference;

namespace {

Trajectory of(std::initializer_list<std::pair<int, int>> steps) {
  Trajectory t;
  for (const auto& [s, a] : steps) t.steps.push_back(Step{static_cast<styleirl::StateId>(s), a});
  return t;
}

}  // namespace

TEST_CASE("two rollouts part at the first step whose state or action differs") {
  CHECK(first_difference(of({{0, 1}, {4, 0}, {7, 2}}), of({{0, 1}, {4, 1}, {8, 0}})) == 1);
  CHECK(first_difference(of({{0, 1}, {4, 0}}), of({{3, 1}, {4, 0}})) == 0);
  CHECK(first_difference(of({{0, 1}, {4, 0}, {7, 2}}), of({{0, 1}, {4, 0}, {7, 3}})) == 2);
}

TEST_CASE("equal rollouts do not part, and one that is the other's beginning parts at its end") {
  CHECK_FALSE(first_difference(of({{0, 1}, {4, 0}}), of({{0, 1}, {4, 0}})).has_value());
  CHECK_FALSE(first_difference(Trajectory{}, Trajectory{}).has_value());
  CHECK(first_difference(of({{0, 1}}), of({{0, 1}, {4, 0}})) == 1);
  CHECK(first_difference(of({{0, 1}, {4, 0}}), Trajectory{}) == 0);
}
