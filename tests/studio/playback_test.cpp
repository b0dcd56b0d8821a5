// The playback clock, the studio's options and the preview's wander over the motion graph.

#include <catch2/catch.hpp>

#include <cmath>

#include "app/studio/motion_worker.h"
#include "app/studio/playback_clock.h"
#include "app/studio/studio_options.h"
#include "app/studio/wander_path.h"

using namespace styleirl;
using namespace styleirl::studio;

TEST_CASE("the clock moves only while playing, at its speed, and loops") {
  PlaybackClock c;
  c.set_duration(2.0);
  CHECK_FALSE(c.advance(0.5));
  CHECK(c.time() == 0);
  c.play();
  c.set_speed(2.0);
  CHECK(c.advance(0.5));
  CHECK(c.time() == Approx(1.0));
  CHECK(c.advance(0.75));
  CHECK(c.time() == Approx(0.5));  // 2.5 wrapped
  c.set_looping(false);
  c.advance(10);
  CHECK(c.time() == Approx(2.0));
  CHECK_FALSE(c.playing());
}

TEST_CASE("the clock clamps seeks and speeds and ignores what is not a number") {
  PlaybackClock c;
  c.set_duration(3.0);
  c.seek(5);
  CHECK(c.time() == 3.0);
  c.seek(-1);
  CHECK(c.time() == 0.0);
  c.seek(std::nan(""));
  CHECK(c.time() == 0.0);
  c.set_speed(100);
  CHECK(c.speed() == 4.0);
  c.set_speed(std::nan(""));
  CHECK(c.speed() == 4.0);
  c.set_duration(1.0);
  c.seek(0.9);
  c.set_duration(0.5);
  CHECK(c.time() == 0.5);
}

namespace {
ParsedOptions parse(std::vector<const char*> args) {
  args.insert(args.begin(), "styleirl-studio");
  return parse_studio_options(static_cast<int>(args.size()), args.data());
}
}  // namespace

TEST_CASE("options: the project, --screenshot/--at, --bench-frames and Qt's own") {
  ParsedOptions p = parse({"demo.styleirl", "--screenshot", "a.png", "--at", "2.5", "-style",
                           "fusion", "-platform", "xcb"});
  REQUIRE(p.options);
  CHECK(p.options->project == "demo.styleirl");
  CHECK(p.options->screenshot == "a.png");
  CHECK(p.options->at_seconds == 2.5);
  CHECK(p.options->qt_args ==
        std::vector<std::string>{"styleirl-studio", "-style", "fusion", "-platform", "xcb"});
  p = parse({"--bench-frames", "300"});
  REQUIRE(p.options);
  CHECK(p.options->bench_frames == 300);
}

TEST_CASE("options: mistakes are named") {
  CHECK(parse({"--screenshot"}).error.find("--screenshot") != std::string::npos);
  CHECK(parse({"--screenshot", "a.png", "--at", "soon"}).error.find("--at") != std::string::npos);
  CHECK(parse({"--at", "2"}).error.find("--screenshot") != std::string::npos);
  CHECK(parse({"--bench-frames", "0"}).error.find("--bench-frames") != std::string::npos);
  CHECK(parse({"--bench-frames", "3x"}).error.find("--bench-frames") != std::string::npos);
  CHECK(parse({"a", "b"}).error.find("more than one project") != std::string::npos);
  CHECK(parse({"--preview"}).error.find("unknown option --preview") != std::string::npos);
  CHECK(parse({"--screenshot", "a", "--bench-frames", "3"}).error.find("together") !=
        std::string::npos);
}

TEST_CASE("the wander walks the starter graph's edges inside its largest component") {
  const LoadOutcome loaded =
      load_motion_library({QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/motions")});
  REQUIRE(loaded.motion);
  const LoadedMotion& m = *loaded.motion;
  CHECK(m.num_clips() == 125);
  std::vector<ClipTags> tags;
  for (const LibraryClip& c : m.library.clips) tags.push_back(c.tags);
  const std::vector<int> walk = wander_path(m.graph, tags, 30, 7);
  REQUIRE(walk.size() == 30);
  CHECK(tags[walk[0]].walk);
  for (size_t i = 0; i + 1 < walk.size(); ++i) {
    const auto next = m.graph.successors(walk[i]);
    CHECK(std::find(next.begin(), next.end(), walk[i + 1]) != next.end());
    CHECK(m.graph.component(walk[i + 1]) == 0);
  }
  CHECK(wander_path(m.graph, tags, 30, 7) == walk);
  CHECK(wander_path(m.graph, tags, 30, 8) != walk);
  // Baked, it is one take with a clip per step.
  const BakeOutcome baked = bake_clip_path(m, QVector<int>(walk.begin(), walk.end()));
  REQUIRE(baked.path);
  CHECK(baked.path->num_clips() == 30);
  CHECK(baked.path->seconds() > 10);
}

TEST_CASE("a missing motion library and a clip that does not exist are named") {
  const LoadOutcome missing = load_motion_library({QStringLiteral("/nonexistent/motions")});
  CHECK_FALSE(missing.motion);
  CHECK(missing.error.contains(QStringLiteral("/nonexistent/motions")));
  const LoadOutcome loaded =
      load_motion_library({QStringLiteral(STYLEIRL_SOURCE_DIR "/assets/motions")});
  REQUIRE(loaded.motion);
  const BakeOutcome bad = bake_clip_path(*loaded.motion, {0, 999});
  CHECK_FALSE(bad.path);
  CHECK(bad.error.contains(QStringLiteral("999")));
}
