// The learner commands (learn, compare, bench learn), run in-process like cli_test.cpp.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/cli.h"
#include "tests/cli/cli_run.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Run = styleirl::testing::CliRun;

Run run(const std::vector<std::string>& args) { return styleirl::testing::run_cli(args); }

const std::string kMdp = STYLEIRL_SOURCE_DIR "/assets/examples/gridworld.mdp.json";
const std::string kDemos = STYLEIRL_SOURCE_DIR "/assets/examples/gridworld.demos.json";

}  // namespace

TEST_CASE("learn prints the learned weights and the history as JSON", "[cli][learn]") {
  for (const std::string algo : {"convex", "projection", "maxmargin"}) {
    INFO(algo);
    Run r = run({"learn", "--mdp", kMdp, "--demos", kDemos, "--algo", algo, "--max-iter", "25"});
    REQUIRE(r.code == 0);
    CHECK(r.err.empty());
    const json j = json::parse(r.out);
    CHECK(j["algo"] == algo);
    CHECK(j["feature_names"] == json({"move", "water", "goal"}));
    REQUIRE(j["weights"].size() == 3);
    REQUIRE(j["mu_expert"].size() == 3);
    REQUIRE(j["mu"].size() == 3);
    double norm = 0.0;
    for (const auto& w : j["weights"]) norm += w.get<double>() * w.get<double>();
    CHECK(norm == Approx(1.0));
    const int iterations = j["iterations"];
    CHECK(iterations >= 1);
    CHECK(iterations <= 25);
    CHECK(j["seconds"].get<double>() >= 0.0);
    REQUIRE(j["history"].size() == static_cast<size_t>(iterations));
    double best = 1e300;
    for (const auto& h : j["history"]) {
      REQUIRE(h["weights"].size() == 3);
      REQUIRE(h["mu"].size() == 3);
      best = std::min(best, h["distance"].get<double>());
      CHECK(h["best_distance"].get<double>() == best);
    }
    CHECK(j["distance"].get<double>() == best);
    if (algo == "convex") {
      // The example ends by the Claims 3-4 certificate within 25 iterations (11 today).
      CHECK(j["stop"] == "certified");
      CHECK(j["certified"] == true);
      CHECK(j["hull"]["dimension"] == 3);
      CHECK(!j.contains("mixture"));
    } else {
      CHECK(j["certified"] == false);
      REQUIRE(j["mixture"]["weights"].size() == j["mixture"]["policies"].size());
      CHECK(j["mixture"]["distance"].get<double>() <= j["distance"].get<double>() + 1e-9);
    }
  }
}

TEST_CASE("learn takes several MDP and demonstrations pairs and writes --out", "[cli][learn]") {
  const fs::path out = fs::temp_directory_path() / "styleirl_learn_cli_test.json";
  Run r = run({"learn", "--mdp", kMdp, "--demos", kDemos, "--mdp", kMdp, "--demos", kDemos,
               "--max-iter", "5", "--out", out.string()});
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  std::ifstream in(out);
  const json j = json::parse(in);
  CHECK(j["examples"] == 2);
  CHECK(j["algo"] == "convex");  // the default
  fs::remove(out);
}

TEST_CASE("learn reports bad input in one line", "[cli][learn]") {
  // Bad usage (found from the arguments alone) exits 2, a failure after reading files 1.
  auto error = [](std::vector<std::string> args, int code = 2) {
    Run r = run(args);
    CHECK(r.code == code);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    return r.err;
  };
  CHECK(error({"learn", "--mdp", kMdp}).find("--mdp FILE --demos FILE pair") != std::string::npos);
  CHECK(error({"learn", "--mdp", kMdp, "--demos", kDemos, "--mdp", kMdp}).find("come in pairs") !=
        std::string::npos);
  CHECK(error({"learn", "--mdp", kMdp, "--demos", kDemos, "--algo", "gradient"})
            .find("unknown learner 'gradient'") != std::string::npos);
  CHECK(error({"learn", "--mdp", kMdp, "--demos", kDemos, "--horizon", "forever"})
            .find("--horizon") != std::string::npos);
  CHECK(error({"learn", "--mdp", kMdp, "--demos", kDemos, "--max-iter", "0"}).find("--max-iter") !=
        std::string::npos);
  CHECK(error({"learn", "--mdp", kMdp, "--demos", kDemos, "--initial", "1,2"}, 1)
            .find("initial_weights has 2 entries") != std::string::npos);
  CHECK(error({"learn", "--mdp", "/nonexistent.json", "--demos", kDemos}, 1)
            .find("/nonexistent.json") != std::string::npos);
  // Demonstrations that do not fit the MDP: a random MDP's demos against the grid world.
  CHECK(error({"learn", "--mdp", kMdp, "--demos", kMdp}, 1).find(kMdp) != std::string::npos);
}

TEST_CASE("learn --algo auto picks by the feature count and says so", "[cli][learn]") {
  Run r = run({"learn", "--mdp", kMdp, "--demos", kDemos, "--algo", "auto", "--max-iter", "5"});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["algo"] == "convex");
  CHECK(j["note"].get<std::string>().find("auto picked convex: 3 features") == 0);
  Run bad = run({"learn", "--mdp", kMdp, "--demos", kDemos, "--algo", "best"});
  CHECK(bad.code == 2);  // bad usage: the arguments alone show it
  CHECK(bad.err.find("or auto") != std::string::npos);
}

TEST_CASE("compare prints the table and the best-distance curves", "[cli][compare]") {
  const fs::path out = fs::temp_directory_path() / "styleirl_compare_cli_test.json";
  Run r =
      run({"compare", "--mdp", kMdp, "--demos", kDemos, "--max-iter", "12", "--out", out.string()});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("learner     iterations  best distance") == 0);
  for (const char* name : {"convex", "projection", "maxmargin"}) {
    CHECK(r.out.find(std::string("\n") + name) != std::string::npos);
  }
  CHECK(r.out.find("best distance by iteration (Figure 5)") != std::string::npos);
  std::ifstream in(out);
  const json j = json::parse(in);
  REQUIRE(j["learners"].size() == 3);
  CHECK(j["learners"][0]["algo"] == "convex");
  CHECK(j["learners"][0]["certified"] == (j["learners"][0]["stop"] == "certified"));
  CHECK(j["learners"][1]["certified"] == false);
  fs::remove(out);
}

TEST_CASE("bench learn prints one JSON line per learner", "[cli][bench]") {
  Run r = run({"bench", "learn", "--states", "300", "--actions", "3", "--features", "3",
               "--max-iter", "15", "--refine"});
  REQUIRE(r.code == 0);
  std::istringstream lines(r.out);
  std::string line;
  std::vector<json> rows;
  while (std::getline(lines, line)) rows.push_back(json::parse(line));
  REQUIRE(rows.size() == 4);
  for (int i = 0; i < 3; ++i) {
    for (const char* key : {"learner", "iterations", "distance", "solve_seconds",
                            "geometry_seconds", "peak_rss_mb", "states", "features"}) {
      CHECK(rows[i].contains(key));
    }
    CHECK(rows[i]["states"] == 300);
  }
  CHECK(rows[0]["learner"] == "convex");
  CHECK(rows[3]["learner"] == "convex-refine");
  CHECK(rows[3]["refine_seconds"].get<double>() >= 0.0);
  CHECK(rows[3].contains("scratch_seconds"));
}

TEST_CASE("bench learn with a styled expert learns a style with slips", "[cli][bench]") {
  // The styled expert follows a hidden reward's optimal policy except for random slips, so it
  // is far closer to a deterministic policy than a random walk is.
  auto distance = [](const std::string& expert) {
    Run r = run({"bench", "learn", "--states", "2000", "--actions", "4", "--features", "3",
                 "--max-iter", "30", "--learners", "convex", "--expert", expert});
    REQUIRE(r.code == 0);
    const json row = json::parse(r.out);
    CHECK(row["expert"] == expert);
    return row["distance"].get<double>();
  };
  CHECK(distance("styled") < 0.75 * distance("walk"));  // 3.1 against 6.4 here
  Run bad = run({"bench", "learn", "--states", "300", "--expert", "perfect"});
  CHECK(bad.code != 0);
  CHECK(bad.err.find("--expert must be walk or styled") != std::string::npos);
}
