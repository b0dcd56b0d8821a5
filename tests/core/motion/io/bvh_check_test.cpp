// check_bvh_text: every malformed input one by one, each with one message naming the file
// and the line; and what a well-formed file reports.

#include <catch2/catch.hpp>

#include <string>

#include "core/motion/io/bvh_check.h"

using namespace styleirl;

namespace {

const std::string kHeader =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT LeftUpLeg\n"
    "  {\n"
    "    OFFSET 10 -5 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -40 0\n"
    "    }\n"
    "  }\n"
    "}\n";

const std::string kRows =
    "0 90 0 0 0 0 1 2 3\n"
    "1 90 0 0 0 0 1 2 3\n"
    "2 90 0 0 0 0 1 2 3\n";

std::string bvh(const std::string& header = kHeader, const std::string& frames = "3",
                const std::string& rows = kRows) {
  return header + "MOTION\nFrames: " + frames + "\nFrame Time: 0.0333333\n" + rows;
}

// The check fails with one line that starts with the name and contains `part`.
void fails_with(const std::string& text, const std::string& part) {
  INFO(text);
  Result<BvhSummary> r = check_bvh_text(text, "bad.bvh");
  REQUIRE_FALSE(r.ok());
  INFO(r.error());
  CHECK(r.error().rfind("bad.bvh: ", 0) == 0);
  CHECK(r.error().find('\n') == std::string::npos);
  CHECK(r.error().find(part) != std::string::npos);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a well-formed BVH text is summarized", "[motion][bvh_check]") {
  Result<BvhSummary> r = check_bvh_text(bvh(), "ok.bvh");
  REQUIRE(r.ok());
  CHECK(r->joint_names == std::vector<std::string>{"Hips", "LeftUpLeg"});
  CHECK(r->num_end_sites == 1);
  CHECK(r->num_channels == 9);
  CHECK(r->root_has_position_channels);
  CHECK(r->root_offset.isZero());
  CHECK(r->declared_frames == 3);
  CHECK(r->data_rows == 3);
  CHECK(r->frame_time == Approx(0.0333333));
  CHECK(r->warnings.empty());
}

TEST_CASE("BVH number and line-ending variants are accepted", "[motion][bvh_check]") {
  // Windows line endings, a leading '+', a missing leading zero (CMU files have ".0083333"),
  // exponents, tabs, blank lines between rows.
  std::string text =
      bvh(kHeader, "3", "+0 90 .5 1e-3 -0 0 1 2 3\n\n1\t90 0 0 0 0 1 2 3\n2 90 0 0 0 0 1 2 3");
  text = replace(text, "0.0333333", ".0333333");
  std::string crlf;
  for (const char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  for (const std::string& t : {text, crlf}) {
    Result<BvhSummary> r = check_bvh_text(t, "ok.bvh");
    REQUIRE(r.ok());
    CHECK(r->data_rows == 3);
    CHECK(r->frame_time == Approx(0.0333333));
  }
}

TEST_CASE("a root OFFSET is reported", "[motion][bvh_check]") {
  Result<BvhSummary> r =
      check_bvh_text(bvh(replace(kHeader, "OFFSET 0 0 0", "OFFSET 0 105.2 0")), "b.bvh");
  REQUIRE(r.ok());
  CHECK(r->root_offset.y() == Approx(105.2));
}

TEST_CASE("more rows than declared is a warning, not an error (Boxing_Toes)",
          "[motion][bvh_check]") {
  Result<BvhSummary> r = check_bvh_text(bvh(kHeader, "2"), "extra.bvh");
  REQUIRE(r.ok());
  CHECK(r->data_rows == 2);
  REQUIRE(r->warnings.size() == 1);
  CHECK(r->warnings[0] ==
        "extra.bvh: the header declares 2 frames but 3 rows follow; the last 1 row is ignored (as "
        "Assimp does)");
}

TEST_CASE("malformed hierarchies are rejected one by one", "[motion][bvh_check]") {
  fails_with("", "expected 'HIERARCHY' at the start of a BVH file, got the end of the file");
  fails_with("\xEF\xBB\xBF" + bvh(), "byte-order mark");
  fails_with("HIERARCHY\nJOINT Hips", "line 2: expected 'ROOT' after HIERARCHY, got 'JOINT'");
  fails_with(replace(bvh(), "ROOT Hips", "ROOT"), "line 3: ROOT has no name");
  fails_with(replace(bvh(), "ROOT Hips\n{", "ROOT Hips\n("),
             "line 3: expected '{' after the joint name 'Hips', got '('");
  fails_with(replace(bvh(), "  OFFSET 0 0 0\n", ""),
             "line 4: expected 'OFFSET' in joint 'Hips', got 'CHANNELS'");
  fails_with(replace(bvh(), "OFFSET 10 -5 0", "OFFSET 10 abc 0"),
             "line 8: OFFSET value 2 in joint 'LeftUpLeg' is not a number: 'abc'");
  fails_with(replace(bvh(), "OFFSET 10 -5 0", "OFFSET 10 nan 0"),
             "OFFSET value 2 in joint 'LeftUpLeg' is not finite: 'nan'");
  fails_with(replace(bvh(), "OFFSET 10 -5 0", "OFFSET 10 -5"),
             "OFFSET value 3 in joint 'LeftUpLeg' is not a number: 'CHANNELS'");
  fails_with(replace(bvh(), "CHANNELS 3", "CHANNELS 7"),
             "line 9: the channel count in joint 'LeftUpLeg' must be 0 to 6, got '7'");
  fails_with(replace(bvh(), "CHANNELS 3", "CHANNELS -1"), "must be 0 to 6, got '-1'");
  fails_with(replace(bvh(), "CHANNELS 3", "CHANNELS three"), "must be 0 to 6, got 'three'");
  fails_with(replace(bvh(), "CHANNELS 3 Zrotation", "CHANNELS 3 Wrotation"),
             "channel 1 of 3 in joint 'LeftUpLeg' is 'Wrotation'");
  fails_with(replace(bvh(), "CHANNELS 3 Zrotation Xrotation", "CHANNELS 3 Zrotation Zrotation"),
             "channel Zrotation repeats in joint 'LeftUpLeg'");
  fails_with(replace(bvh(), "CHANNELS 3 Zrotation Xrotation Yrotation",
                     "CHANNELS 4 Zrotation Xrotation Yrotation"),
             "channel 4 of 4 in joint 'LeftUpLeg' is 'End'");
  fails_with(replace(bvh(), "End Site", "End Point"),
             "line 10: expected 'Site' after 'End' in joint 'LeftUpLeg', got 'Point'");
  fails_with(replace(bvh(), "      OFFSET 0 -40 0\n", ""),
             "expected 'OFFSET' in the End Site in joint 'LeftUpLeg', got '}'");
  fails_with(replace(bvh(), "OFFSET 0 -40 0\n    }", "OFFSET 0 -40 0\n    CHANNELS 0\n    }"),
             "expected '}' closing the End Site in joint 'LeftUpLeg', got 'CHANNELS'");
  fails_with(replace(bvh(), "  }\n}\n", "  }\n"),
             "expected JOINT, End Site or '}' in joint 'Hips', got 'MOTION'");
  fails_with(replace(bvh(), "JOINT LeftUpLeg", "JOINT Hips"),
             "line 6: the joint name 'Hips' is used twice");
  // Found by fuzz_bvh: Assimp splits braces off a name, loses its place and leaks.
  fails_with(replace(bvh(), "JOINT LeftUpLeg", "JOINT }eftUpLeg"),
             "line 6: the joint name '}eftUpLeg' contains a brace");
  fails_with(replace(bvh(), "}\nMOTION", "}\nROOT Other\nMOTION"),
             "a second ROOT: only one skeleton per file is supported");
  fails_with(kHeader, "expected MOTION after the hierarchy, got the end of the file");
  fails_with(
      replace(
          replace(bvh(), "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                  "CHANNELS 0"),
          "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 0"),
      "the hierarchy declares no channels");
}

TEST_CASE("a hierarchy nested too deeply is rejected before Assimp sees it",
          "[motion][bvh_check]") {
  std::string text =
      "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  for (int d = 1; d <= kBvhMaxDepth + 1; ++d) {
    text += "JOINT J" + std::to_string(d) +
            "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  fails_with(text, "the hierarchy nests deeper than 128 joints");
}

TEST_CASE("malformed motion sections are rejected one by one", "[motion][bvh_check]") {
  fails_with(replace(bvh(), "Frames: 3", "Frame: 3"),
             "expected 'Frames:' after MOTION, got 'Frame:'");
  fails_with(bvh(kHeader, "-3"), "the frame count must be a whole number, got '-3'");
  fails_with(bvh(kHeader, "2.5"), "the frame count must be a whole number, got '2.5'");
  fails_with(bvh(kHeader, "0", ""), "declares 0 frames: there is no motion to import");
  fails_with(bvh(kHeader, "99999999999"), "declares an implausible 99999999999 frames");
  fails_with(replace(bvh(), "Frame Time: 0.0333333", "Frame Time: 0"),
             "the Frame Time must be from 0.0001 to 10 seconds, got 0");
  fails_with(replace(bvh(), "Frame Time: 0.0333333", "Frame Time: -0.1"),
             "the Frame Time must be from 0.0001 to 10 seconds, got -0.1");
  // A tiny Frame Time would be an infinite frame rate: refused with its line (issue 14).
  fails_with(replace(bvh(), "Frame Time: 0.0333333", "Frame Time: 1e-300"),
             "line 18: the Frame Time must be from 0.0001 to 10 seconds, got 1e-300");
  fails_with(replace(bvh(), "Frame Time: 0.0333333", "Frame Time: fast"),
             "the Frame Time is not a number: 'fast'");
  fails_with(replace(bvh(), "Frame Time: 0.0333333", "Time: 0.03"),
             "expected 'Frame' after the frame count, got 'Time:'");
}

TEST_CASE("bad frame rows are rejected with their line and frame", "[motion][bvh_check]") {
  // Lines: the header is 15 lines, then MOTION, Frames, Frame Time; rows start at line 19.
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2\n2 90 0 0 0 0 1 2 3\n"),
             "line 20 (frame 1) has 8 values, but the hierarchy declares 9 channels");
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3 4\n2 90 0 0 0 0 1 2 3\n"),
             "line 20 (frame 1) has 10 values, but the hierarchy declares 9 channels");
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 x 0 0 0 1 2 3\n2 90 0 0 0 0 1 2 3\n"),
             "line 20 (frame 1): value 3 is not a number: 'x'");
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n2 90 0 0 0 0 1 nan 3\n"),
             "line 21 (frame 2): value 8 is not finite: 'nan'");
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n2 90 0 0 -inf 0 1 2 3\n"),
             "line 21 (frame 2): value 5 is not finite: '-inf'");
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n2 90 0 0"),
             "truncated: line 21 (frame 2) has only 4 of 9 values and the file ends there");
  fails_with(bvh(kHeader, "3", "0 90 0 0 0 0 1 2 3\n1 90 0 0 0 0 1 2 3\n"),
             "truncated: the header declares 3 frames but the file holds only 2");
  fails_with(bvh(kHeader, "3", ""),
             "truncated: the header declares 3 frames but the file holds only 0");
}
