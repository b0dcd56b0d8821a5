// `styleirl motion info` and `styleirl motion graph`, run in-process: their JSON, their
// errors, and their options.

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/cli.h"
#include "core/motion/io/bvh_writer.h"
#include "tests/cli/cli_run.h"
#include "tests/core/motion/motion_test_util.h"

using nlohmann::json;
using namespace styleirl;

namespace {

using Run = styleirl::testing::CliRun;

Run run(const std::vector<std::string>& args) { return styleirl::testing::run_cli(args); }

std::vector<json> lines(const std::string& text) { return styleirl::testing::json_lines(text); }

// A 2 s walk of the test biped along +Z at 1 m/s, written in centimetres.
std::string write_walk(const testing::TempDir& dir, const std::string& name, double speed = 1) {
  Motion m = testing::make_biped(61, 30);
  for (Eigen::Vector3d& o : m.skeleton.offsets) o *= 100;
  for (int f = 0; f < m.num_frames; ++f)
    m.root_translations[f] = Eigen::Vector3d(0, 90, 100 * speed * f / 30.0);
  const std::string path = dir.file(name);
  REQUIRE(save_bvh(m, path).ok());
  return path;
}

}  // namespace

TEST_CASE("motion info prints one JSON line per file", "[cli][motion]") {
  testing::TempDir dir;
  const std::string walk = write_walk(dir, "walk.bvh");
  Run r = run({"motion", "info", walk, dir.file("missing.bvh")});
  CHECK(r.code == 1);
  CHECK(r.err == "styleirl motion info: 1 of 2 files could not be used; the first: " +
                     dir.file("missing.bvh") + ": no such file\n");
  const std::vector<json> j = lines(r.out);
  REQUIRE(j.size() == 2);
  CHECK(j[0]["file"] == walk);
  CHECK(j[0]["joints"] == 19);
  CHECK(j[0]["end_sites"] == 5);
  CHECK(j[0]["frames"] == 61);
  CHECK(j[0]["fps"] == 30);
  CHECK(j[0]["seconds"].get<double>() == Approx(2));
  CHECK(j[0]["units"] == "cm");
  CHECK(j[0]["units_detected"] == true);
  CHECK(j[0]["scale_to_metres"].get<double>() == Approx(0.01));
  CHECK(j[0]["up"] == "+y");
  CHECK(j[0]["root_travel_m"].get<double>() == Approx(2));
  CHECK(j[0]["mean_speed_mps"].get<double>() == Approx(1));
  CHECK(j[0]["warnings"].empty());
  CHECK(j[1]["file"] == dir.file("missing.bvh"));
  CHECK(j[1]["error"] == dir.file("missing.bvh") + ": no such file");
  CHECK_FALSE(j[1].contains("frames"));
}

TEST_CASE("motion info takes the units and the up axis when stated", "[cli][motion]") {
  testing::TempDir dir;
  const std::string walk = write_walk(dir, "walk.bvh");
  Run r = run({"motion", "info", "--units", "m", walk});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["units"] == "m");
  CHECK(j["units_detected"] == false);
  CHECK(j["root_travel_m"].get<double>() == Approx(200));
  CHECK(run({"motion", "info", walk, "--up", "+z"}).code == 0);
  Run bad = run({"motion", "info", walk, "--units", "furlong"});
  CHECK(bad.code == 2);
  CHECK(bad.err == "styleirl motion info: --units must be m, cm, mm, cmu or in, got 'furlong'\n");
  CHECK(run({"motion", "info", walk, "--up", "y"}).code == 2);
  CHECK(run({"motion", "info", walk, "--units"}).err ==
        "styleirl motion info: option --units needs a value\n");
  CHECK(run({"motion", "info"}).err == "styleirl motion info: name at least one motion file\n");
  CHECK(run({"motion", "info", "--help"}).code == 0);
}

TEST_CASE("motion graph summarizes clips, edges and components; --out has them all",
          "[cli][motion]") {
  testing::TempDir dir;
  for (const std::string name : {"a.bvh", "b.bvh", "c.bvh"}) write_walk(dir, name);
  dir.write("notes.txt", "not motion");  // ignored in a directory
  const std::string out = dir.file("graph.json");
  Run r = run({"motion", "graph", dir.path().string(), "--out", out, "--no-segment"});
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["files"] == 3);
  CHECK(j["takes"] == 3);
  CHECK(j["skeletons"] == 1);
  CHECK(j["clips"] == 3);  // --no-segment: one clip per file
  // Three copies of one steady walk: every clip's end matches every clip's start, itself included.
  CHECK(j["edges"].get<int>() == 9);
  CHECK(j["components"].get<int>() == 1);
  CHECK(j["largest_component"].get<int>() == 3);
  CHECK(j["seconds"].get<double>() >= 0);
  CHECK(j["errors"].empty());
  const json full = json::parse(testing::read_file(out));
  REQUIRE(full["clip_list"].size() == 3);
  CHECK(full["edge_list"].size() == j["edges"].get<size_t>());
  // (The biped glides on its feet without stepping, so its tag is no walk.)
  CHECK(full["clip_list"][0]["label"].is_string());
  CHECK(full["clip_list"][0]["dz"].get<double>() == Approx(2));

  Run missing = run({"motion", "graph", dir.file("nowhere")});
  CHECK(missing.code == 1);
  CHECK(missing.err ==
        "styleirl motion graph: " + dir.file("nowhere") + ": no such file or directory\n");
  testing::TempDir empty;
  CHECK(run({"motion", "graph", empty.path().string()}).err ==
        "styleirl motion graph: no motion files (.bvh, .fbx, .gltf, .glb) found\n");
  CHECK(run({"motion", "graph", dir.path().string(), "--threshold", "-1"}).code == 2);
}

TEST_CASE("motion info and graph on the real cmu_daz set", "[cli][motion][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  Run info = run({"motion", "info", testing::mocap("cmu_daz/16_15.bvh")});
  REQUIRE(info.code == 0);
  const json j = json::parse(info.out);
  CHECK(j["joints"] == 43);
  CHECK(j["units"] == "cm");
  CHECK(j["root_travel_m"].get<double>() == Approx(4.23).margin(0.1));
  CHECK(j["mean_speed_mps"].get<double>() == Approx(1.1).margin(0.1));
  Run graph = run({"motion", "graph", testing::mocap("cmu_daz")});
  REQUIRE(graph.code == 0);
  const json g = json::parse(graph.out);
  CHECK(g["takes"] == 9);
  CHECK(g["clips"].get<int>() > 40);
  CHECK(g["largest_component"].get<int>() > 10);
}

TEST_CASE("motion starter writes the library; motion bench times a generated set",
          "[cli][motion]") {
  testing::TempDir dir;
  Run starter = run({"motion", "starter", "--out", dir.path().string()});
  REQUIRE(starter.code == 0);
  const json s = json::parse(starter.out);
  CHECK(s["clips"].get<int>() >= 40);
  CHECK(s["stale"].empty());
  CHECK(testing::read_file(dir.file("walk.bvh")) ==
        testing::read_file(STYLEIRL_SOURCE_DIR "/assets/motions/walk.bvh"));
  Run bench = run({"motion", "bench", "--clips", "12", "--fps", "30"});
  REQUIRE(bench.code == 0);
  const json b = json::parse(bench.out);
  CHECK(b["files"] == 12);
  CHECK(b["clips"].get<int>() >= 12);
  CHECK(b["seconds"].get<double>() > 0);
  CHECK(run({"motion", "bench", "--clips", "0"}).code == 2);
}

TEST_CASE("motion play writes a path of clips as one BVH take, its feet planted", "[cli][motion]") {
  testing::TempDir dir;
  const std::string m = STYLEIRL_SOURCE_DIR "/assets/motions/";
  const std::vector<std::string> files = {m + "stand_idle.bvh", m + "walk_start.bvh",
                                          m + "walk.bvh"};
  auto play = [&](std::vector<std::string> options) {
    std::vector<std::string> args = {"motion", "play"};
    args.insert(args.end(), files.begin(), files.end());
    args.insert(args.end(), options.begin(), options.end());
    return run(args);
  };
  // Clips 0-1 stand, 2-3 start walking, 4-5 walk (motion graph's clip_list ids); 5 -> 2 is not
  // an edge.
  const std::string out = dir.file("take.bvh");
  Run r = play({"--path", "0,1,2,3,4,5,2", "--out", out});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["out"] == out);
  CHECK(j["clips"] == 7);
  CHECK(j["frames"] == 30 + 30 + 16 + 16 + 16 + 16 + 16 + 1);
  CHECK(j["seconds"].get<double>() == Approx(140 / 30.0));
  REQUIRE(j["transitions"].size() == 6);
  CHECK(j["transitions"][1]["edge"] == true);
  CHECK(j["transitions"][1]["blend_frames"] == 6);
  CHECK(j["transitions"][5]["edge"] == false);
  CHECK(j["transitions"][5]["cost"].is_null());
  CHECK(j["foot_slide_before_m"].get<double>() > 0.01);
  CHECK(j["foot_slide_after_m"].get<double>() < 0.001);
  CHECK(j["cleaned"] == true);
  // The take reads back with every frame.
  Run info = run({"motion", "info", out});
  REQUIRE(info.code == 0);
  CHECK(json::parse(info.out)["frames"] == 141);
  // Without the cleanup the feet slide as before.
  Run raw = play({"--path", "0,1,2,3,4,5,2", "--no-cleanup"});
  REQUIRE(raw.code == 0);
  const json k = json::parse(raw.out);
  CHECK(k["out"].is_null());
  CHECK(k["foot_slide_after_m"] == j["foot_slide_before_m"]);
}

TEST_CASE("motion play refuses bad paths and options with one line", "[cli][motion]") {
  const std::string walk = STYLEIRL_SOURCE_DIR "/assets/motions/walk.bvh";
  auto err = [&](std::vector<std::string> options) {
    std::vector<std::string> args = {"motion", "play", walk};
    args.insert(args.end(), options.begin(), options.end());
    const Run r = run(args);
    CHECK(r.code != 0);
    return r.err;
  };
  CHECK(err({}).find("--path") != std::string::npos);
  CHECK(err({"--path", "0,x"}) ==
        "styleirl motion play: --path: \"x\" is not a clip id (a whole number, 0 or more)\n");
  CHECK(err({"--path", "0,-1"}).find("\"-1\" is not a clip id") != std::string::npos);
  CHECK(err({"--path", "0,9"}) ==
        "styleirl motion play: --path: clip 9 does not exist; there are 2 clips (0-1)\n");
  CHECK(
      err({"--path", "0,1", "--blend", "-0.2"}) ==
      "styleirl motion play: --blend must be between 0 and 10 seconds, got -0.20000000000000001\n");
  CHECK(err({"--path", "0,1", "--blend", "1e9"}) ==
        "styleirl motion play: --blend must be between 0 and 10 seconds, got 1000000000\n");
  CHECK(
      err({"--path", "0,1", "--foot-blend", "11"}).find("--foot-blend must be between 0 and 10") !=
      std::string::npos);
  CHECK(err({"--path", "0", "--out", "/nonexistent/dir/take.bvh"}).find("/nonexistent/dir") !=
        std::string::npos);
  CHECK(run({"motion", "play", "--path", "0"}).err ==
        "styleirl motion play: name at least one motion file or directory\n");
}

TEST_CASE("motion graph --mirror adds every take mirrored", "[cli][motion][mirror]") {
  const std::string starter = std::string(STYLEIRL_SOURCE_DIR) + "/assets/motions";
  Run plain = run({"motion", "graph", starter});
  Run mirrored = run({"motion", "graph", starter, "--mirror"});
  REQUIRE(plain.code == 0);
  REQUIRE(mirrored.code == 0);
  const json a = json::parse(plain.out), b = json::parse(mirrored.out);
  CHECK(b["files"] == a["files"]);
  CHECK(b["takes"].get<int>() == 2 * a["takes"].get<int>());
  CHECK(b["clips"].get<int>() == 2 * a["clips"].get<int>());
  CHECK(b["largest_component"].get<int>() >= 2 * a["largest_component"].get<int>());
}

TEST_CASE("motion commands keep the exit-status contract on hostile input", "[cli][motion]") {
  testing::TempDir dir;
  const std::string walk = write_walk(dir, "walk.bvh");
  const std::string before = testing::read_file(walk);
  // --out onto the take played, by its name or through a link: refused, the take unchanged.
  testing::TempDir elsewhere;
  std::filesystem::create_symlink(walk, elsewhere.file("link.bvh"));
  for (const std::string& out : {walk, elsewhere.file("link.bvh")}) {
    Run r = run({"motion", "play", dir.path().string(), "--path", "0", "--out", out});
    CHECK(r.code == 1);
    CHECK(r.err == "styleirl motion play: --out " + out + " is the input " + walk +
                       "; writing it would replace it (choose another file)\n");
  }
  CHECK(testing::read_file(walk) == before);
  // motion info repeats the first file's reason on stderr.
  const std::string gltf = dir.write(
      "passwd.gltf",
      R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4, "uri": "../../../etc/passwd"}]})");
  Run info = run({"motion", "info", gltf});
  CHECK(info.code == 1);
  CHECK(info.err == "styleirl motion info: 1 of 1 files could not be used; the first: " + gltf +
                        ": buffer 0's uri '../../../etc/passwd' climbs out of the glTF's folder\n");
  CHECK(json::parse(info.out)["error"].get<std::string>().find("climbs out") != std::string::npos);
  // A tiny Frame Time is refused with its line, not reported as an infinite frame rate.
  std::string text = before;
  const size_t at = text.find("Frame Time:");
  REQUIRE(at != std::string::npos);
  text.replace(at, text.find('\n', at) - at, "Frame Time: 1e-300");
  const std::string fast = dir.write("fast.bvh", text);
  Run tiny = run({"motion", "info", fast});
  CHECK(tiny.code == 1);
  CHECK_THAT(tiny.err, Catch::Contains(fast + ": line "));
  CHECK_THAT(tiny.err,
             Catch::Contains("the Frame Time must be from 0.0001 to 10 seconds, got 1e-300"));
  // --blend far beyond a transition is bad usage.
  Run blend = run({"motion", "play", walk, "--path", "0", "--blend", "1e9"});
  CHECK(blend.code == 2);
  CHECK(blend.out.empty());
}

TEST_CASE("motion graph over a folder survives any one bad file in it", "[cli][motion]") {
  testing::TempDir dir;
  write_walk(dir, "walk.bvh");
  std::string deep =
      "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (int k = 1; k < 200000; ++k) deep += "JOINT j" + std::to_string(k) + "\n{\nOFFSET 0 1 0\n";
  std::string claims = "glTF";
  claims += std::string("\x02\0\0\0\xff\xff\xff\xff", 8);
  claims.resize(4096, '\0');
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"deep.glb", deep},
      {"claims.glb", claims},
      {"nested.gltf", R"({"asset": {"version": "2.0"}, "extras": )" + std::string(200000, '[') +
                          std::string(200000, ']') + "}"},
      {"obj.fbx", "v 0 0 0\n"},
      {"empty.bvh", ""},
      {"binary.fbx", std::string("Kaydara FBX Binary  \0\x1a\0\xe8\x1c\0\0\xff\xff\xff\x7f", 31)},
  };
  for (const auto& [name, content] : bad) dir.write(name, content);
  Run r = run({"motion", "graph", dir.path().string(), "--no-segment"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["files"] == 7);
  CHECK(j["takes"] == 1);
  REQUIRE(j["errors"].size() == bad.size());
  for (const auto& e : j["errors"]) {
    const std::string line = e.get<std::string>();
    CHECK(line.find('\n') == std::string::npos);
    CHECK(line.rfind(dir.path().string() + "/", 0) == 0);
  }
}
