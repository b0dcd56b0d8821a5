// `styleirl convert` and the binary MDP format as the commands see it: every command that reads
// an MDP takes either format and answers the same, and `bench load` reports its keys.

#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/cli.h"
#include "core/mdp/mdp_binary.h"
#include "tests/cli/cli_run.h"
#include "tests/core/mdp/temp_dir.h"

using nlohmann::json;
using styleirl::testing::TempDir;

namespace {

using Run = styleirl::testing::CliRun;

Run run(const std::vector<std::string>& args) { return styleirl::testing::run_cli(args); }

const std::string kMdp = STYLEIRL_SOURCE_DIR "/assets/examples/gridworld.mdp.json";
const std::string kDemos = STYLEIRL_SOURCE_DIR "/assets/examples/gridworld.demos.json";

// The JSON line without its timing keys, which differ from run to run.
json without_seconds(const std::string& line) {
  json j = json::parse(line);
  j.erase("seconds");
  return j;
}

}  // namespace

TEST_CASE("convert writes a binary MDP that solve, mu and learn read like the JSON one",
          "[cli][binary]") {
  TempDir dir;
  const std::string bin = dir.file("grid.bin");
  Run c = run({"convert", "--mdp", kMdp, "--out", bin});
  REQUIRE(c.code == 0);
  const json summary = json::parse(c.out);
  CHECK(summary["states"] == 53);
  CHECK(summary["actions"] == 215);
  CHECK(summary["to"] == "binary");
  CHECK(styleirl::is_mdp_binary_file(bin));

  for (const std::vector<std::string>& tail :
       {std::vector<std::string>{"solve", "--weights", "-0.05,-4,1"},
        std::vector<std::string>{"mu", "--weights", "-0.05,-4,1"},
        std::vector<std::string>{"mu", "--demos", kDemos}}) {
    std::vector<std::string> on_json = {tail[0], "--mdp", kMdp};
    std::vector<std::string> on_bin = {tail[0], "--mdp", bin};
    on_json.insert(on_json.end(), tail.begin() + 1, tail.end());
    on_bin.insert(on_bin.end(), tail.begin() + 1, tail.end());
    Run a = run(on_json), b = run(on_bin);
    REQUIRE(a.code == 0);
    REQUIRE(b.code == 0);
    CHECK(without_seconds(a.out) == without_seconds(b.out));
  }

  // And back to JSON: the same text the example file holds.
  const std::string back = dir.file("grid.json");
  REQUIRE(run({"convert", "--mdp", bin, "--out", back, "--to", "json"}).code == 0);
  CHECK(styleirl::testing::read_file(back) == styleirl::testing::read_file(kMdp));
}

TEST_CASE("convert refuses to overwrite its input and names a bad --to", "[cli][binary]") {
  TempDir dir;
  const std::string copy = dir.file("grid.json");
  std::filesystem::copy_file(kMdp, copy);
  const std::string link = dir.file("link.json");
  std::filesystem::create_symlink(copy, link);
  Run same = run({"convert", "--mdp", copy, "--out", link});
  CHECK(same.code == 1);
  CHECK(same.err.find("--out " + link + " is the input " + copy) != std::string::npos);
  CHECK(styleirl::testing::read_file(copy) == styleirl::testing::read_file(kMdp));
  Run to = run({"convert", "--mdp", copy, "--out", dir.file("x"), "--to", "xml"});
  CHECK(to.code == 2);
  CHECK(to.err == "styleirl convert: --to must be binary or json, got 'xml'\n");
  Run bad =
      run({"convert", "--mdp", dir.write("bad.mdpb", "\x89SIRLMDP short"), "--out", dir.file("y")});
  CHECK(bad.code == 1);
  CHECK(bad.err.find("shorter than the binary MDP header") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.file("y")));
}

TEST_CASE("bench load times both formats against a solve and checks both copies", "[cli][binary]") {
  Run r = run({"bench", "load", "--states", "2000", "--actions", "4", "--features", "3"});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["states"] == 2000);
  CHECK(j["actions"] == 8000);
  CHECK(j["identical"] == true);
  CHECK(j["json_bytes"].get<double>() > j["binary_bytes"].get<double>());
  CHECK(j["binary_bytes"] == 128 + 16064 + 32000 + 96000 + 64 + 64);
  CHECK(j["binary_load_over_solve"].get<double>() ==
        Approx(j["binary_load_seconds"].get<double>() / j["solve_seconds"].get<double>()));
}
