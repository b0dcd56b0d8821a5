#include <catch2/catch.hpp>

#include <algorithm>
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

const std::string kAssets = STYLEIRL_SOURCE_DIR "/assets";
const std::string kMdp = kAssets + "/examples/gridworld.mdp.json";
const std::string kDemos = kAssets + "/examples/gridworld.demos.json";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("styleirl_cli_test_" + std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("solve prints the policy, values and time as JSON", "[cli]") {
  Run r = run({"solve", "--mdp", kMdp, "--weights", "-0.05,-4,1"});
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  const json j = json::parse(r.out);
  REQUIRE(j["policy"].size() == 53);
  REQUIRE(j["values"].size() == 53);
  CHECK(j["seconds"].get<double>() >= 0.0);
  // The goal cell's best action is to stay: 1/(1-0.9) = 10.
  double vmax = -1e9;
  for (const auto& v : j["values"]) vmax = std::max(vmax, v.get<double>());
  CHECK(vmax == Approx(10.0));
}

TEST_CASE("solve --out writes the same JSON to a file", "[cli]") {
  TempDir tmp;
  const std::string out = (tmp.path / "sol.json").string();
  Run to_file = run({"solve", "--mdp", kMdp, "--weights", "0,0,1", "--out", out});
  REQUIRE(to_file.code == 0);
  CHECK(to_file.out.empty());
  Run to_stdout = run({"solve", "--mdp", kMdp, "--weights", "0,0,1"});
  json a = json::parse(read_file(out)), b = json::parse(to_stdout.out);
  CHECK(a["policy"] == b["policy"]);
  CHECK(a["values"] == b["values"]);
}

TEST_CASE("mu of the demonstrations and of the expert's policy agree on the example", "[cli]") {
  Run demos = run({"mu", "--mdp", kMdp, "--demos", kDemos});
  REQUIRE(demos.code == 0);
  Run policy = run({"mu", "--mdp", kMdp, "--weights", "-0.05,-4,1"});
  REQUIRE(policy.code == 0);
  const json a = json::parse(demos.out)["mu"], b = json::parse(policy.out)["mu"];
  REQUIRE(a.size() == 3);
  // 80 recorded steps against the infinite sum: they differ by at most gamma^80/(1-gamma).
  for (int k = 0; k < 3; ++k) CHECK(a[k].get<double>() == Approx(b[k].get<double>()).margin(3e-3));
  CHECK(a[1].get<double>() == 0.0);  // the example keeps its feet dry
}

TEST_CASE("bad command lines get one clear line and a non-zero exit", "[cli]") {
  struct Case {
    std::vector<std::string> args;
    int code;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, 2, "usage"},
      {{"frobnicate"}, 2, "unknown command 'frobnicate'"},
      {{"solve", "--weights", "1,2,3"}, 2, "option --mdp is required"},
      {{"solve", "--mdp", kMdp}, 2, "option --weights is required"},
      {{"solve", "--mdp", kMdp, "--weights", "1,x,3"}, 2, "entry 2 ('x') is not a finite number"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2"}, 1, "expected 3 weights"},
      {{"solve", "--mdp", kMdp, "--weights", "1,nan,2"}, 2, "not a finite number"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "--bogus", "1"}, 2, "unknown option --bogus"},
      {{"solve", "--mdp", kMdp, "--weights"}, 2, "needs a value"},
      {{"solve", "--mdp", "/nonexistent/x.json", "--weights", "1"}, 1, "/nonexistent/x.json"},
      {{"solve", "--mdp", kMdp, "--mdp", kMdp, "--weights", "1,2,3"}, 2, "more than once"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "--priority", "0,0"}, 2, "twice"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "--priority", "goal,goal"}, 2, "twice"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "--priority", "lava"},
       1,
       "--priority: no feature is named 'lava' (the features are 0 'move', 1 'water', 2 'goal')"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "--priority", "7"},
       1,
       "--priority: feature index 7 is out of range: the MDP has 3 features"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "--tie-tolerance", "2"},
       2,
       "--tie-tolerance"},
      {{"mu", "--mdp", kMdp, "--weights", "1,1,1", "--priority", "7"}, 1, "feature index 7"},
      {{"mu", "--mdp", kMdp, "--demos", kDemos, "--priority", "goal"}, 2, "not --demos"},
      {{"learn", "--mdp", kMdp, "--demos", kDemos, "--priority", "lava"}, 1, "'lava'"},
      {{"compare", "--mdp", kMdp, "--demos", kDemos, "--priority", "9"}, 1, "feature index 9"},
      {{"blend", "--mdp", kMdp, "--style", "1,0,0", "--style", "0,0,1", "--priority", "x"},
       1,
       "'x'"},
      {{"mu", "--mdp", kMdp}, 2, "exactly one of --weights"},
      {{"mu", "--mdp", kMdp, "--weights", "1,1,1", "--demos", kDemos}, 2, "exactly one of"},
      {{"mu", "--mdp", kMdp, "--demos", kMdp}, 1, kMdp},
      {{"bench", "solve", "--states", "0"}, 2, "--states must be between"},
      {{"bench", "solve", "--states", "ten"}, 2, "needs an integer"},
      {{"bench", "solve", "--gamma", "1.5", "--states", "10"}, 2, "--gamma must be in (0, 1)"},
      {{"demo", "--assets", "/nonexistent"}, 1, "/nonexistent"},
      {{"solve", "--mdp", kMdp, "--weights", "1,2,3", "stray"}, 2, "unexpected argument 'stray'"},
      {{"motion"}, 2, "styleirl motion: name a subcommand (info, graph, starter, bench, play"},
      {{"motion", "--units", "m"}, 2, "styleirl motion: name a subcommand"},
      {{"motion", "frob"}, 2, "styleirl motion: unknown subcommand 'frob' (info, graph,"},
      {{"bench"}, 2, "styleirl bench: name a subcommand (solve, load, learn, grid, blend)"},
      {{"solve", "--mdp", kMdp, "--weights", "1e308,1e308,1e308"},
       1,
       "--weights: the value of state 0 overflows a double"},
      {{"mu", "--mdp", kMdp, "--weights", "1e308,1e308,1e308"}, 1, "overflows a double"},
  };
  for (const Case& c : cases) {
    std::string joined;
    for (const auto& a : c.args) joined += a + " ";
    INFO("styleirl " << joined);
    Run r = run(c.args);
    CHECK(r.code == c.code);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    if (c.args.empty()) continue;                 // the usage text
    CHECK(r.err.find('\n') == r.err.size() - 1);  // exactly one line
    CHECK(r.out.empty());
  }
}

TEST_CASE("mu --priority takes feature names or indices, and ties give a vertex", "[cli]") {
  // The two-step tie of issue 12: for w = (1, 1) every policy ties; the vertices are
  // (2, 0.25) and (0.25, 2), and the middle point (1.25, 1) must never come back.
  TempDir dir;
  const fs::path mdp = dir.path / "tie.mdp.json";
  std::ofstream(mdp) << R"({"format": "styleirl-mdp/1", "gamma": 0.5,
    "feature_names": ["left", "right"], "start_states": [0], "states": [
    {"actions": [{"next": 1, "phi": [1, 0]}, {"next": 1, "phi": [0, 1]}]},
    {"actions": [{"next": 2, "phi": [0.5, 0]}, {"next": 3, "phi": [0, 0.5]}]},
    {"actions": [{"next": 2, "phi": [0, 2]}]},
    {"actions": [{"next": 3, "phi": [2, 0]}]}]})";
  auto mu = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"mu", "--mdp", mdp.string(), "--weights", "1,1"};
    args.insert(args.end(), extra.begin(), extra.end());
    Run r = run(args);
    REQUIRE(r.code == 0);
    return json::parse(r.out)["mu"].get<std::vector<double>>();
  };
  for (const auto& first :
       {std::vector<std::string>{}, {"--priority", "left"}, {"--priority", "0"}}) {
    const std::vector<double> m = mu(first);
    CHECK(m[0] == Approx(2.0));
    CHECK(m[1] == Approx(0.25));
  }
  for (const auto& second :
       {std::vector<std::string>{"--priority", "right"}, {"--priority", "1,0"}}) {
    const std::vector<double> m = mu(second);
    CHECK(m[0] == Approx(0.25));
    CHECK(m[1] == Approx(2.0));
  }
}

namespace {

// A stream whose every write fails, as standard output does on a full disk or a closed pipe.
class FailingBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

}  // namespace

TEST_CASE("a failed write of the output is a failure with one line", "[cli]") {
  FailingBuffer failing;
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"solve", "--mdp", kMdp, "--weights", "0,0,1"},
                                             {"mu", "--mdp", kMdp, "--demos", kDemos}}) {
    std::ostream out(&failing);
    std::ostringstream err;
    INFO(args[0]);
    CHECK(styleirl::cli::run(args, out, err) == 1);
    CHECK_THAT(err.str(), Catch::StartsWith("styleirl " + args[0] + ": writing the output failed"));
    const std::string text = err.str();
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
  }
}

TEST_CASE("an --out that names an input is refused, by any path", "[cli]") {
  TempDir tmp;
  const fs::path mdp = tmp.path / "m.json", demos = tmp.path / "d.json";
  fs::copy_file(kMdp, mdp);
  fs::copy_file(kDemos, demos);
  const std::string before = read_file(mdp);
  fs::create_symlink(mdp, tmp.path / "link.json");
  fs::create_hard_link(demos, tmp.path / "hard.json");
  const std::string dotted = (tmp.path / "." / "m.json").string();
  for (const std::string& out : {mdp.string(), (tmp.path / "link.json").string(), dotted}) {
    INFO(out);
    Run r = run({"solve", "--mdp", mdp.string(), "--weights", "0,0,1", "--out", out});
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("--out " + out + " is the input " + mdp.string()));
  }
  Run learn = run({"learn", "--mdp", mdp.string(), "--demos", demos.string(), "--max-iter", "2",
                   "--out", (tmp.path / "hard.json").string()});
  CHECK(learn.code == 1);
  CHECK_THAT(learn.err, Catch::Contains("is the input " + demos.string()));
  Run compare = run({"compare", "--mdp", mdp.string(), "--demos", demos.string(), "--max-iter", "2",
                     "--out", mdp.string()});
  CHECK(compare.code == 1);
  CHECK(read_file(mdp) == before);
  CHECK(read_file(demos) == read_file(kDemos));
}

TEST_CASE("the --help text documents every command", "[cli]") {
  Run r = run({"--help"});
  REQUIRE(r.code == 0);
  for (const char* word : {"solve", "mu", "bench solve", "demo", "example"}) {
    CHECK_THAT(r.out, Catch::Contains(std::string("styleirl ") + word));
  }
  CHECK_THAT(r.out, Catch::Contains("2 bad usage, found from\n  the arguments alone"));
  Run motion = run({"motion", "--help"});
  CHECK(motion.code == 0);
  for (const char* word : {"info", "graph", "starter", "bench", "play", "import"}) {
    CHECK_THAT(motion.out, Catch::Contains(std::string("styleirl motion ") + word));
  }
  Run s = run({"solve", "--help"});
  CHECK(s.code == 0);
  CHECK_THAT(s.out, Catch::Contains("--weights"));
  CHECK_THAT(r.out, Catch::Contains("--tie-tolerance"));
  CHECK_THAT(r.out, Catch::Contains("--priority F1,F2,..."));
}

TEST_CASE("bench solve reports speed, the memory bound and peak memory", "[cli]") {
  Run r = run({"bench", "solve", "--states", "20000", "--actions", "5", "--features", "3"});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["states"] == 20000);
  CHECK(j["edges"] == 100000);
  CHECK(j["features"] == 3);
  for (const char* key : {"solve_seconds", "resolve_seconds", "bound_seconds", "ratio",
                          "peak_rss_mb", "bandwidth_gb_per_s", "mdp_mb", "bare_sweep_seconds",
                          "full_evaluation_seconds", "floor_seconds", "floor_ratio"}) {
    INFO(key);
    REQUIRE(j.contains(key));
    CHECK(j[key].get<double>() > 0.0);
  }
  CHECK(j["ratio"].get<double>() ==
        Approx(j["solve_seconds"].get<double>() / j["bound_seconds"].get<double>()));
  // The floor: the bound, then the cold solve's sweeps and full evaluations at the lean passes.
  const int full_evaluations =
      j["solve_iterations"].get<int>() - j["solve_incremental_evaluations"].get<int>();
  CHECK(j["solve_full_evaluations"] == full_evaluations);
  CHECK(full_evaluations >= 1);
  CHECK(j["floor_seconds"].get<double>() ==
        Approx(j["bound_seconds"].get<double>() +
               j["solve_full_sweeps"].get<double>() * j["bare_sweep_seconds"].get<double>() +
               full_evaluations * j["full_evaluation_seconds"].get<double>()));
  CHECK(j["floor_ratio"].get<double>() ==
        Approx(j["floor_seconds"].get<double>() / j["bound_seconds"].get<double>()));
  // A cold solve's first sweep, from the myopic policy, needs no margins.
  CHECK(j["solve_sweeps_without_margins"].get<int>() >= 1);
}

TEST_CASE("the committed example files are what `styleirl example` makes", "[cli][assets]") {
  TempDir tmp;
  Run r = run({"example", "--assets", kAssets, "--out", tmp.path.string()});
  REQUIRE(r.code == 0);
  for (const char* name : {"gridworld.mdp.json", "gridworld.demos.json"}) {
    INFO(name);
    CHECK(read_file(tmp.path / name) == read_file(fs::path(kAssets) / "examples" / name));
  }
}

TEST_CASE("demo solves the bundled example and shows mu beside mu_E", "[cli]") {
  Run r = run({"demo", "--assets", kAssets});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("mu_E (examples)"));
  CHECK_THAT(r.out, Catch::Contains("53 states"));
  CHECK_THAT(r.out, Catch::Contains("with Convex AL"));
  // Convex AL ends by itself: no open facet left, or the Claims 3-4 certificate.
  CHECK_THAT(r.out, Catch::Contains("stopped: certified") || Catch::Contains("stopped: converged"));
}

TEST_CASE("blend solves the interpolated style; the ends equal the styles themselves", "[cli]") {
  const std::string dry = "-0.05,-4,1", wet = "0,1,1";
  Run ends = run({"blend", "--mdp", kMdp, "--style", dry, "--style", wet, "--mix", "1,0"});
  REQUIRE(ends.code == 0);
  Run alone = run({"solve", "--mdp", kMdp, "--weights", dry});
  REQUIRE(alone.code == 0);
  CHECK(json::parse(ends.out)["policy"] == json::parse(alone.out)["policy"]);

  Run half = run({"blend", "--mdp", kMdp, "--style", dry, "--style", wet});
  REQUIRE(half.code == 0);
  const json j = json::parse(half.out);
  double norm = 0.0;
  for (const auto& x : j["weights"]) norm += x.get<double>() * x.get<double>();
  CHECK(norm == Approx(1.0));
  CHECK(j["mu"].size() == 3);
  CHECK(j["policy"].size() == 53);

  // Bad usage exits 2; weights that do not fit the MDP are found after reading it: 1.
  for (const auto& [args, message] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"blend", "--mdp", kMdp, "--style", dry}, "at least two --style"},
           {{"blend", "--mdp", kMdp, "--style", dry, "--style", wet, "--mix", "1"}, "coefficient"},
           {{"blend", "--mdp", kMdp, "--style", dry, "--style", wet, "--mix", "1,-1"},
            "coefficient 1 must be a finite number >= 0"},
           {{"blend", "--mdp", kMdp, "--style", "1,2", "--style", "1,2"}, "expected 3 weights"},
           {{"blend", "--mdp", kMdp, "--style", dry, "--style", "x"}, "--style 2"}}) {
    INFO(message);
    Run r = run(args);
    CHECK(r.code == (message == "expected 3 weights" ? 1 : 2));
    CHECK_THAT(r.err, Catch::Contains(message));
  }
}
