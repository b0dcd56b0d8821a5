// Foot contacts, segmentation into step clips and clip tags: rules on synthetic contact
// sequences, then known real takes (a steady walk, a jog, a jump, a kick with standing, a
// backward and a sideways dribble).

#include <catch2/catch.hpp>

#include <map>

#include "core/motion/graph/clip_tags.h"
#include "core/motion/graph/motion_library.h"
#include "core/motion/graph/segmentation.h"
#include "tests/core/motion/motion_test_util.h"

using namespace styleirl;

namespace {

// Contacts from two strings of 'x' (planted) and '.' (lifted), one character per frame.
FootContacts contacts(const std::string& left, const std::string& right) {
  FootContacts c;
  for (const char ch : left) c.left.push_back(ch == 'x');
  for (const char ch : right) c.right.push_back(ch == 'x');
  return c;
}

struct Take {
  Motion motion;
  TakeAnalysis analysis;
  std::vector<ClipRange> clips;
  std::vector<ClipTags> tags;
};

Take take(const std::string& file) {
  Take t;
  Result<Motion> m = load_motion(testing::mocap(file));
  REQUIRE(m.ok());
  t.motion = std::move(m).value();
  t.analysis = analyze_take(t.motion);
  t.clips = segment_at_contacts(t.motion.num_frames, t.motion.fps, t.analysis.contacts, 0);
  for (const ClipRange& c : t.clips) t.tags.push_back(tag_clip(t.motion, t.analysis, c));
  return t;
}

std::map<std::string, int> labels(const Take& t) {
  std::map<std::string, int> count;
  for (const ClipTags& tag : t.tags) ++count[tag.label()];
  return count;
}

}  // namespace

TEST_CASE("touch-downs are the frames a foot becomes planted", "[motion][segmentation]") {
  const FootContacts c = contacts("xxx....xxx..", "...xxx.....x");
  CHECK(touch_down_frames(c) == std::vector<int>{3, 7, 11});
}

TEST_CASE("clips are cut at touch-downs, sharing their boundary frames", "[motion][segmentation]") {
  // 10 fps: a touch-down every 5 frames (0.5 s).
  const FootContacts c = contacts("xxx.......xxx.......xxx..", ".....xxx.......xxx.......");
  const std::vector<ClipRange> clips = segment_at_contacts(25, 10, c, 4);
  REQUIRE(clips.size() == 5);
  CHECK(clips.front().first == 0);
  CHECK(clips.back().last == 24);
  for (size_t i = 0; i < clips.size(); ++i) {
    CHECK(clips[i].motion == 4);
    if (i > 0) CHECK(clips[i].first == clips[i - 1].last);
  }
  CHECK(clips[1].first == 5);
  CHECK(clips[2].first == 10);
}

TEST_CASE("cuts too close together or to the end are skipped", "[motion][segmentation]") {
  // Touch-downs at 5 and 6 (0.1 s apart), and at 18, 1 frame before the end.
  const FootContacts c = contacts(".....xxxxxxxxxxxxxxx", "......xxxxxx......xx");
  SegmentParams p;
  p.min_clip_s = 0.25;
  p.max_clip_s = 2;
  const std::vector<ClipRange> clips = segment_at_contacts(20, 10, c, 0, p);
  REQUIRE(clips.size() == 2);
  CHECK(clips[0].last == 5);
  CHECK(clips[1].last == 19);
}

TEST_CASE("long stretches without touch-downs are split evenly", "[motion][segmentation]") {
  const FootContacts standing = contacts(std::string(100, 'x'), std::string(100, 'x'));
  SegmentParams p;
  p.max_clip_s = 1.2;
  const std::vector<ClipRange> clips = segment_at_contacts(100, 30, standing, 0, p);
  REQUIRE(clips.size() == 3);  // 99 frames = 3.3 s into 3 pieces of 1.1 s
  for (const ClipRange& c : clips) CHECK(c.last - c.first == 33);
  // No feet at all: the same even cut.
  CHECK(segment_at_contacts(100, 30, FootContacts{}, 0, p).size() == 3);
  CHECK_FALSE(SegmentParams{0.5, 0.6}.validate().ok());
  CHECK(SegmentParams{0.25, 1.2}.validate().ok());
}

TEST_CASE("a steady walk: alternating contacts, one clip per step",
          "[motion][segmentation][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  const Take t = take("cmu_daz/16_15.bvh");
  // 3.86 s at 1.08 m/s: six touch-downs (right, left, right, left, right, left), counted by
  // hand from the foot heights, so seven clips of about one step (0.45 to 0.62 s).
  const std::vector<int> downs = touch_down_frames(t.analysis.contacts);
  REQUIRE(downs.size() == 6);
  for (size_t i = 0; i < downs.size(); ++i) {
    const bool left = t.analysis.contacts.left[downs[i]] && !t.analysis.contacts.left[downs[i] - 1];
    CHECK(left == (i % 2 == 1));
  }
  REQUIRE(t.clips.size() == 7);
  for (size_t i = 0; i < t.clips.size(); ++i) {
    const ClipTags& tag = t.tags[i];
    INFO("clip " << i);
    CHECK(tag.seconds > 0.4);
    CHECK(tag.seconds < 0.65);
    CHECK(tag.label() == "walk");
    CHECK(tag.speed_mps == Approx(1.08).margin(0.1));
    CHECK(std::abs(tag.dx) < 0.1);
    CHECK(tag.dz == Approx(tag.speed_mps * tag.seconds).margin(0.05));
    CHECK(std::abs(tag.travel_angle_deg) < 10);
    CHECK(std::abs(tag.head_yaw_to_body_deg) < 10);
    CHECK(tag.flight_s == 0);
  }
  // Interior steps are each one touch-down to the next: 0.55 to 0.62 s at 120 fps.
  for (size_t i = 1; i + 1 < t.clips.size(); ++i) CHECK(t.clips[i].first == downs[i - 1]);
}

TEST_CASE("real takes are tagged as what SOURCES.md says they are", "[motion][tags][mocap]") {
  STYLEIRL_REQUIRE_MOCAP();
  // A jog at 2.65 m/s: every step a run.
  const Take jog = take("cmu_daz/16_36.bvh");
  CHECK(labels(jog)["run"] == static_cast<int>(jog.clips.size()));
  // Standing, a two-foot forward jump (hips up 25 cm), standing.
  const Take jump = take("cmu_daz/13_32.bvh");
  REQUIRE(jump.tags.size() == 3);
  CHECK(jump.tags[0].label() == "stand");
  CHECK(jump.tags[1].label() == "jump");
  CHECK(jump.tags[1].flight_s > 0.3);
  CHECK(jump.tags[1].pelvis_rise_m > 0.2);
  CHECK(jump.tags[2].label() == "stand");
  // About 2 s standing before the run-up and kick.
  const Take kick = take("cmu_daz/10_02.bvh");
  CHECK(kick.tags[0].label() == "stand");
  CHECK(kick.tags[1].label() == "stand");
  CHECK(kick.tags[0].seconds + kick.tags[1].seconds > 2);
  // Walks, and the fast walk is not a run.
  for (const char* file : {"cmu_daz/07_03.bvh", "cmu_daz/08_08.bvh", "cmu_iclone/002_01.bvh"}) {
    const Take walk = take(file);
    INFO(file);
    CHECK(labels(walk)["walk"] == static_cast<int>(walk.clips.size()));
  }
  // The backward dribble steps backward; the sideways one mostly sidesteps.
  const Take back = take("cmu_iclone/006_06.bvh");
  CHECK(labels(back)["backward"] == static_cast<int>(back.clips.size()));
  for (const ClipTags& tag : back.tags) CHECK(std::abs(tag.travel_angle_deg) > 150);
  const Take side = take("cmu_iclone/006_08.bvh");
  int sideways = 0;
  for (const ClipTags& tag : side.tags) sideways += tag.sidestep ? 1 : 0;
  CHECK(sideways == static_cast<int>(side.clips.size()));
  // The 50 degree turn of 05_01 shows in its last clips.
  const Take turn = take("cmu_daz/05_01.bvh");
  CHECK(turn.tags.back().turn);
}
