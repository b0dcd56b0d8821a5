// The MDP interchange format: reading the documented example, exact round trips, and one test
// per kind of bad input, each checking that the message names the file and the place.

#include <catch2/catch.hpp>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/mdp/mdp_json.h"
#include "core/mdp/random_mdp.h"
#include "tests/core/mdp/temp_dir.h"

using namespace styleirl;
using Catch::Contains;
using Catch::StartsWith;
using styleirl::testing::TempDir;

namespace {

const std::string kExample = R"({"format": "styleirl-mdp/1", "gamma": 0.9,
 "feature_names": ["f0", "f1"],
 "start_states": [0],
 "states": [{"actions": [{"next": 1, "phi": [0.0, 1.0]}, {"next": 0, "phi": [1.0, 0.0]}]},
            {"actions": [{"next": 0, "phi": [0.5, 0.5]}]}]})";

// text with its one occurrence of `from` replaced by `to`.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// The error parse_mdp_json gives for text, which must be one.
std::string error_of(const std::string& text) {
  Result<Mdp> r = parse_mdp_json(text, "mdp.json");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error(), StartsWith("mdp.json: "));
  CHECK(r.error().find('\n') == std::string::npos);
  return r.error();
}

// r.ok(), or a test failure that shows r's error.
template <typename T>
void require_ok(const Result<T>& r) {
  if (!r.ok()) FAIL(r.error());
}

template <typename T>
bool same_bits(std::span<const T> a, std::span<const T> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

// Every array and value of a and b is identical, bit for bit.
void require_identical(const Mdp& a, const Mdp& b) {
  REQUIRE(a.num_states() == b.num_states());
  REQUIRE(a.num_edges() == b.num_edges());
  REQUIRE(a.num_features() == b.num_features());
  CHECK(std::bit_cast<uint64_t>(a.gamma()) == std::bit_cast<uint64_t>(b.gamma()));
  CHECK(a.feature_names() == b.feature_names());
  CHECK(same_bits(a.row_offsets(), b.row_offsets()));
  CHECK(same_bits(a.next_states(), b.next_states()));
  CHECK(same_bits(a.features(), b.features()));
  CHECK(same_bits(a.start_states(), b.start_states()));
}

Mdp random_mdp(int64_t states, int actions, int features, uint64_t seed, int starts = 2) {
  RandomMdpSpec spec;
  spec.states = states;
  spec.actions = actions;
  spec.features = features;
  spec.seed = seed;
  spec.start_states = starts;
  spec.gamma = 0.5 + 0.49 * SplitMix64(seed).uniform();
  Result<Mdp> mdp = make_random_mdp(spec);
  REQUIRE(mdp.ok());
  return std::move(mdp).value();
}

}  // namespace

TEST_CASE("mdp json: the documented example reads with its values", "[mdp_json]") {
  Result<Mdp> r = parse_mdp_json(kExample, "mdp.json");
  require_ok(r);
  const Mdp& mdp = *r;
  CHECK(mdp.gamma() == 0.9);
  CHECK(mdp.feature_names() == std::vector<std::string>{"f0", "f1"});
  CHECK(mdp.num_states() == 2);
  CHECK(mdp.num_edges() == 3);
  CHECK(mdp.num_actions(0) == 2);
  CHECK(mdp.num_actions(1) == 1);
  CHECK(mdp.next(0) == 1);
  CHECK(mdp.next(1) == 0);
  CHECK(mdp.next(2) == 0);
  CHECK(std::vector<float>(mdp.features().begin(), mdp.features().end()) ==
        std::vector<float>{0.f, 1.f, 1.f, 0.f, 0.5f, 0.5f});
  CHECK(std::vector<StateId>(mdp.start_states().begin(), mdp.start_states().end()) ==
        std::vector<StateId>{0});
}

TEST_CASE("mdp json: the writer's text, one state per line", "[mdp_json]") {
  Result<Mdp> r = parse_mdp_json(kExample, "mdp.json");
  require_ok(r);
  CHECK(mdp_to_json(*r) ==
        "{\"format\": \"styleirl-mdp/1\",\n"
        " \"gamma\": 0.9,\n"
        " \"feature_names\": [\"f0\", \"f1\"],\n"
        " \"start_states\": [0],\n"
        " \"states\": [\n"
        "  {\"actions\": [{\"next\": 1, \"phi\": [0, 1]}, {\"next\": 0, \"phi\": [1, 0]}]},\n"
        "  {\"actions\": [{\"next\": 0, \"phi\": [0.5, 0.5]}]}\n"
        " ]}\n");
}

TEST_CASE("mdp json: random MDPs round-trip bit-exactly", "[mdp_json]") {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Mdp mdp =
        random_mdp(1 + static_cast<int64_t>(seed * 7 % 40), 1 + static_cast<int>(seed % 5),
                   1 + static_cast<int>(seed % 7), seed, 1 + static_cast<int>(seed % 3));
    Result<Mdp> back = parse_mdp_json(mdp_to_json(mdp), "roundtrip.json");
    require_ok(back);
    require_identical(mdp, *back);
  }
}

TEST_CASE("mdp json: every kind of finite float and name survives a round trip", "[mdp_json]") {
  std::vector<float> values = {
      0.0f,         -0.0f,         FLT_MIN,      -FLT_MIN,    FLT_MAX,     -FLT_MAX,
      FLT_TRUE_MIN, -FLT_TRUE_MIN, 0.1f,         1.0f / 3.0f, 16777216.0f, 16777218.0f,
      1e-45f,       3.4028235e38f, 123456792.0f, 1e10f,       -2.5e-40f};
  SplitMix64 rng(99);
  while (values.size() < 30000) {  // random bit patterns cover every exponent
    const float f = std::bit_cast<float>(static_cast<uint32_t>(rng.next()));
    if (std::isfinite(f)) values.push_back(f);
  }
  const int k = 3;
  MdpBuilder b({"plain", "quote\" back\\slash", "ctl\x01\t\n \xc3\xbc"});
  b.set_gamma(std::nextafter(1.0, 0.0));
  for (size_t i = 0; i < values.size(); i += k) {
    b.add_state();
    std::vector<float> phi(k, 0.0f);
    for (int j = 0; j < k && i + j < values.size(); ++j) phi[j] = values[i + j];
    b.add_action(static_cast<int64_t>(i / k), phi);
  }
  b.add_start_state(0);
  b.add_start_state(0);  // repeated start states are allowed
  Result<Mdp> mdp = b.build();
  REQUIRE(mdp.ok());
  Result<Mdp> back = parse_mdp_json(mdp_to_json(*mdp), "floats.json");
  require_ok(back);
  require_identical(*mdp, *back);

  for (double g : {0.1, 0.9, 0.99999, 5e-324, 0.30000000000000004}) {
    MdpBuilder c({"x"});
    c.set_gamma(g);
    c.add_state();
    c.add_action(0, std::vector<float>{1.0f});
    c.add_start_state(0);
    Result<Mdp> one = c.build();
    REQUIRE(one.ok());
    Result<Mdp> again = parse_mdp_json(mdp_to_json(*one), "gamma.json");
    require_ok(again);
    require_identical(*one, *again);
  }
}

TEST_CASE("mdp json: save and load a multi-megabyte file", "[mdp_json]") {
  TempDir dir;
  const Mdp mdp = random_mdp(30000, 4, 5, 7, 3);  // ~9 MB of text: many 1 MiB read chunks
  const std::string path = dir.file("big.json");
  REQUIRE(save_mdp_json(mdp, path).ok());
  CHECK(std::filesystem::file_size(path) > (size_t{4} << 20));
  CHECK(styleirl::testing::read_file(path) == mdp_to_json(mdp));
  Result<Mdp> back = load_mdp_json(path);
  require_ok(back);
  require_identical(mdp, *back);
}

TEST_CASE("mdp json: keys in any order, unknown keys ignored", "[mdp_json]") {
  SECTION("states and start states before feature names, phi before next") {
    const std::string text = R"({"states": [{"actions": [{"phi": [0.0, 1.0], "next": 1},
                                                      {"next": 0, "phi": [1.0, 0.0]}]},
                                            {"actions": [{"phi": [0.5, 0.5], "next": 0}]}],
                               "start_states": [1, 0], "gamma": 0.25,
                               "feature_names": ["speed", "height"],
                               "format": "styleirl-mdp/1"})";
    Result<Mdp> r = parse_mdp_json(text, "mdp.json");
    require_ok(r);
    CHECK(r->feature_names() == std::vector<std::string>{"speed", "height"});
    CHECK(r->gamma() == 0.25);
    CHECK(r->num_edges() == 3);
    CHECK(r->next(0) == 1);
    CHECK(r->phi(2)[1] == 0.5f);
    CHECK(r->start_states()[0] == 1);
    Result<Mdp> in_order = parse_mdp_json(kExample, "mdp.json");
    REQUIRE(in_order.ok());
    CHECK(same_bits(r->features(), in_order->features()));
    CHECK(same_bits(r->next_states(), in_order->next_states()));
  }
  SECTION("unknown keys, with values of any shape and depth, at every level") {
    std::string deep(100000, '[');
    deep += std::string(100000, ']');
    std::string text = replaced(kExample, "\"gamma\": 0.9,",
                                "\"gamma\": 0.9, \"comment\": {\"a\": [1, {\"b\": null}]}, "
                                "\"deep\": " +
                                    deep + ",");
    text = replaced(text, "{\"next\": 0, \"phi\": [0.5, 0.5]}",
                    "{\"label\": \"x\", \"next\": 0, \"phi\": [0.5, 0.5], \"w\": [[1e999999]]}");
    CHECK_THAT(error_of(text), Contains("1e999999"));  // an overflowing number stops the parser
    text = replaced(text, "1e999999", "[\"ok\"]");
    text = replaced(text, "{\"actions\": [{\"next\": 1,",
                    "{\"name\": [1, 2], \"actions\": [{\"next\": 1,");
    Result<Mdp> r = parse_mdp_json(text, "mdp.json");
    require_ok(r);
    CHECK(r->num_edges() == 3);
  }
  SECTION("integers are numbers too, and a UTF-8 byte order mark is skipped") {
    Result<Mdp> r =
        parse_mdp_json("\xEF\xBB\xBF" + replaced(kExample, "[0.5, 0.5]", "[2, -3]"), "mdp.json");
    require_ok(r);
    CHECK(r->phi(2)[0] == 2.0f);
    CHECK(r->phi(2)[1] == -3.0f);
  }
}

TEST_CASE("mdp json: not JSON at all", "[mdp_json]") {
  SECTION("NaN is not a JSON literal; the byte is named") {
    const std::string text = replaced(kExample, "[0.5, 0.5]", "[NaN, 0.5]");
    const size_t byte = text.find("NaN") + 1;  // counted from 1
    const std::string e = error_of(text);
    CHECK_THAT(e, StartsWith("mdp.json: not valid JSON at byte " + std::to_string(byte) +
                             " (line 5, column "));
    CHECK_THAT(e, Contains("invalid literal"));
  }
  SECTION("cut short") {
    CHECK_THAT(error_of(kExample.substr(0, 80)),
               StartsWith("mdp.json: not valid JSON: it ends early, after byte 80 (line 3, "));
    CHECK_THAT(error_of(kExample.substr(0, 80)), Contains("missing closing quote"));
    CHECK_THAT(error_of(kExample.substr(0, 81)), Contains("after byte 81"));
    CHECK_THAT(error_of(kExample.substr(0, kExample.size() - 1)),
               Contains("unexpected end of input"));
  }
  SECTION("trailing text") {
    CHECK_THAT(error_of(kExample + " x"), Contains("not valid JSON"));
    CHECK_THAT(error_of(kExample + " {}"), Contains("expected end of input"));
  }
  SECTION("empty, blank") {
    CHECK(error_of("") == "mdp.json: the file is empty");
    CHECK_THAT(error_of("  \n"),
               StartsWith("mdp.json: not valid JSON: it ends early, after byte 3"));
    CHECK_THAT(error_of("  \n"), Contains("unexpected end of input"));
  }
  SECTION("invalid UTF-8 in a string; raw bytes are escaped in the message") {
    const std::string e = error_of(replaced(kExample, "\"f1\"", "\"f\xff\""));
    CHECK_THAT(e, Contains("ill-formed UTF-8"));
    CHECK_THAT(e, Contains("\\xff"));
  }
  SECTION("the top level is not an object") {
    CHECK(error_of("[1, 2]") == "mdp.json: the top level must be an object, found an array");
    CHECK(error_of("3") == "mdp.json: the top level must be an object, found a number");
    CHECK(error_of("null") == "mdp.json: the top level must be an object, found null");
  }
}

TEST_CASE("mdp json: format", "[mdp_json]") {
  CHECK(error_of(replaced(kExample, "\"styleirl-mdp/1\"", "\"x\"")) ==
        "mdp.json: \"format\" is \"x\", expected \"styleirl-mdp/1\"");
  CHECK(error_of(replaced(kExample, "\"styleirl-mdp/1\"", "\"styleirl-demos/1\"")) ==
        "mdp.json: \"format\" is \"styleirl-demos/1\", expected \"styleirl-mdp/1\"");
  CHECK(error_of(replaced(kExample, "\"styleirl-mdp/1\"", "\"a\\u0001\\\"\"")) ==
        "mdp.json: \"format\" is \"a\\x01\\\"\", expected \"styleirl-mdp/1\"");
  CHECK(error_of(replaced(kExample, "\"styleirl-mdp/1\"", "1")) ==
        "mdp.json: \"format\" must be the string \"styleirl-mdp/1\", found a number");
  CHECK_THAT(error_of(replaced(kExample, "\"format\": \"styleirl-mdp/1\", ", "")),
             StartsWith("mdp.json: missing \"format\""));
  CHECK_THAT(
      error_of(replaced(kExample, "\"styleirl-mdp/1\"", "\"" + std::string(500, 'y') + "\"")),
      Contains("yyy...\", expected"));
}

TEST_CASE("mdp json: gamma", "[mdp_json]") {
  for (const char* bad : {"0", "1", "1.5", "-0.5", "0.0", "1.0", "-1e999"}) {
    CHECK(error_of(replaced(kExample, "0.9", bad)) ==
          std::string("mdp.json: \"gamma\" is ") + bad + ", expected a number in (0, 1)");
  }
  CHECK(error_of(replaced(kExample, "0.9", "\"0.9\"")) ==
        "mdp.json: \"gamma\" must be a number in (0, 1), found a string");
  CHECK(error_of(replaced(kExample, "0.9", "null")) ==
        "mdp.json: \"gamma\" must be a number in (0, 1), found null");
  CHECK(error_of(replaced(kExample, "0.9", "[0.9]")) ==
        "mdp.json: \"gamma\" must be a number in (0, 1), found an array");
  CHECK(error_of(replaced(kExample, "0.9", "1e999")) ==
        "mdp.json: \"gamma\" is 1e999, expected a number in (0, 1)");
  CHECK_THAT(error_of(replaced(kExample, " \"gamma\": 0.9,", "")),
             StartsWith("mdp.json: missing \"gamma\""));
}

TEST_CASE("mdp json: feature names", "[mdp_json]") {
  const std::string names = "[\"f0\", \"f1\"]";
  CHECK(error_of(replaced(kExample, names, "[]")) ==
        "mdp.json: \"feature_names\" is empty; at least one feature is needed");
  CHECK(error_of(replaced(kExample, names, "[1, \"f1\"]")) ==
        "mdp.json: \"feature_names\"[0] must be a string, found a number");
  CHECK(error_of(replaced(kExample, names, "[\"f0\", null]")) ==
        "mdp.json: \"feature_names\"[1] must be a string, found null");
  CHECK(error_of(replaced(kExample, names, "[\"a\", \"a\"]")) ==
        "mdp.json: \"feature_names\"[1] is \"a\", the same as \"feature_names\"[0]; names must "
        "be distinct");
  CHECK(error_of(replaced(kExample, names, "[\"f0\", \"\"]")) ==
        "mdp.json: \"feature_names\"[1] is an empty string; names must not be empty");
  CHECK(error_of(replaced(kExample, names, "\"f0\"")) ==
        "mdp.json: \"feature_names\" must be an array of strings, found a string");
  CHECK(error_of(replaced(kExample, names, "{\"f0\": 1}")) ==
        "mdp.json: \"feature_names\" must be an array of strings, found an object");
  CHECK_THAT(error_of(replaced(kExample, " \"feature_names\": [\"f0\", \"f1\"],", "")),
             StartsWith("mdp.json: missing \"feature_names\""));
  std::string many = "[";
  for (int k = 0; k < 5000; ++k) many += (k ? ", \"n" : "\"n") + std::to_string(k) + "\"";
  many += "]";
  CHECK(error_of(replaced(kExample, names, many)) ==
        "mdp.json: \"feature_names\" has more than 4096 names, the most supported");
}

TEST_CASE("mdp json: start states", "[mdp_json]") {
  CHECK(error_of(replaced(kExample, "[0],", "[],")) ==
        "mdp.json: \"start_states\" is empty; at least one is needed");
  CHECK(error_of(replaced(kExample, "[0],", "[0, 2],")) ==
        "mdp.json: \"start_states\"[1] is 2, but the file has 2 states");
  CHECK(error_of(replaced(kExample, "[0],", "[0, -1],")) ==
        "mdp.json: \"start_states\"[1] is -1, expected a state index (a non-negative integer)");
  CHECK(error_of(replaced(kExample, "[0],", "[0.5],")) ==
        "mdp.json: \"start_states\"[0] is 0.5, expected a state index (a non-negative integer)");
  CHECK(error_of(replaced(kExample, "[0],", "[\"0\"],")) ==
        "mdp.json: \"start_states\"[0] must be a state index (a non-negative integer), found a "
        "string");
  CHECK(error_of(replaced(kExample, "[0],", "0,")) ==
        "mdp.json: \"start_states\" must be an array of state indices, found a number");
  CHECK(error_of(replaced(kExample, "[0],", "[4294967295],")) ==
        "mdp.json: \"start_states\"[0] is 4294967295, larger than any state index can be (at "
        "most 4294967294)");
  CHECK(error_of(replaced(kExample, "[0],", "[18446744073709551616],")) ==
        "mdp.json: \"start_states\"[0] is 18446744073709551616, expected a state index (a "
        "non-negative integer)");  // beyond uint64: the parser reads it as a float
  CHECK_THAT(error_of(replaced(kExample, " \"start_states\": [0],", "")),
             StartsWith("mdp.json: missing \"start_states\""));
}

TEST_CASE("mdp json: states and actions", "[mdp_json]") {
  const std::string state1 = "{\"actions\": [{\"next\": 0, \"phi\": [0.5, 0.5]}]}";
  SECTION("the states array") {
    CHECK(error_of(replaced(kExample, " \"states\"", " \"other\"")) ==
          "mdp.json: missing \"states\"");
    const size_t at = kExample.find("\"states\": ") + 10;
    CHECK(error_of(kExample.substr(0, at) + "[]}") ==
          "mdp.json: \"states\" is empty; at least one state is needed");
    CHECK(error_of(kExample.substr(0, at) + "{}}") ==
          "mdp.json: \"states\" must be an array of objects, found an object");
    CHECK(error_of(replaced(kExample, state1, "7")) ==
          "mdp.json: state 1 must be an object, found a number");
  }
  SECTION("a state") {
    CHECK(error_of(replaced(kExample, state1, "{}")) == "mdp.json: state 1: missing \"actions\"");
    CHECK(error_of(replaced(kExample, state1, "{\"actions\": []}")) ==
          "mdp.json: state 1 has no actions");
    CHECK(error_of(replaced(kExample, state1, "{\"actions\": 3}")) ==
          "mdp.json: state 1: \"actions\" must be an array of objects, found a number");
    CHECK(error_of(replaced(kExample, state1, "{\"actions\": [[0, 1]]}")) ==
          "mdp.json: state 1, action 0 must be an object, found an array");
    CHECK(error_of(replaced(kExample, state1,
                            state1 + ", " + state1 + ", " + state1 + ", {\"actions\": []}")) ==
          "mdp.json: state 4 has no actions");
  }
  SECTION("next") {
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": 7")) ==
          "mdp.json: state 0, action 0: \"next\" is 7, but the file has 2 states");
    // Several out of range: the largest is named.
    CHECK(error_of(replaced(replaced(kExample, "\"next\": 1", "\"next\": 3"),
                            "{\"next\": 0, "
                            "\"phi\": [0.5",
                            "{\"next\": 9, \"phi\": [0.5")) ==
          "mdp.json: state 1, action 0: \"next\" is 9, but the file has 2 states");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": -1")) ==
          "mdp.json: state 0, action 0: \"next\" is -1, expected a state index (a non-negative "
          "integer)");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": 1.5")) ==
          "mdp.json: state 0, action 0: \"next\" is 1.5, expected a state index (a non-negative "
          "integer)");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": 1.0")) ==
          "mdp.json: state 0, action 0: \"next\" is 1.0, expected a state index (a non-negative "
          "integer)");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": 1e999")) ==
          "mdp.json: state 0, action 0: \"next\" is 1e999, expected a state index (a "
          "non-negative integer)");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": \"1\"")) ==
          "mdp.json: state 0, action 0: \"next\" must be a state index (a non-negative "
          "integer), found a string");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": true")) ==
          "mdp.json: state 0, action 0: \"next\" must be a state index (a non-negative "
          "integer), found true or false");
    CHECK(error_of(replaced(kExample, "\"next\": 1", "\"next\": 99999999999")) ==
          "mdp.json: state 0, action 0: \"next\" is 99999999999, larger than any state index "
          "can be (at most 4294967294)");
    CHECK(error_of(replaced(kExample, "{\"next\": 0, \"phi\": [1.0", "{\"phi\": [1.0")) ==
          "mdp.json: state 0, action 1: missing \"next\"");
  }
  SECTION("phi") {
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "[0.5, 0.5, 1]")) ==
          "mdp.json: state 1, action 0: \"phi\" has 3 numbers, expected 2 (one per feature "
          "name)");
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "[0.5]")) ==
          "mdp.json: state 1, action 0: \"phi\" has 1 numbers, expected 2 (one per feature "
          "name)");
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "[]")) ==
          "mdp.json: state 1, action 0: \"phi\" has 0 numbers, expected 2 (one per feature "
          "name)");
    CHECK(error_of(replaced(kExample, ", \"phi\": [0.5, 0.5]", "")) ==
          "mdp.json: state 1, action 0: missing \"phi\"");
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "0.5")) ==
          "mdp.json: state 1, action 0: \"phi\" must be an array of numbers, found a number");
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "[0.5, \"x\"]")) ==
          "mdp.json: state 1, action 0: \"phi\"[1] must be a number, found a string");
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "[0.5, [1]]")) ==
          "mdp.json: state 1, action 0: \"phi\"[1] must be a number, found an array");
    CHECK(error_of(replaced(kExample, "[0.5, 0.5]", "[null, 1]")) ==
          "mdp.json: state 1, action 0: \"phi\"[0] must be a number, found null");
  }
  SECTION("phi not finite as a 32-bit float") {
    for (const char* big : {"1e999", "-1e999", "1e39", "-3.5e38"}) {
      CHECK(error_of(replaced(kExample, "[0.5, 0.5]", std::string("[0.5, ") + big + "]")) ==
            std::string("mdp.json: state 1, action 0: \"phi\"[1] is ") + big +
                ", outside the range of 32-bit floats (magnitude at most 3.4028235e38)");
    }
    Result<Mdp> edge =
        parse_mdp_json(replaced(kExample, "[0.5, 0.5]", "[3.4028235e38, 1e-50]"), "mdp.json");
    require_ok(edge);
    CHECK(edge->phi(2)[0] == FLT_MAX);
    CHECK(edge->phi(2)[1] == 0.0f);  // underflow rounds to zero, which is finite
  }
}

TEST_CASE("mdp json: states before feature_names", "[mdp_json]") {
  const std::string first = R"({"format": "styleirl-mdp/1", "gamma": 0.5, "start_states": [0],
    "states": [{"actions": [{"next": 0, "phi": [1, 2]}, {"next": 0, "phi": [1, 2, 3]}]}],
    "feature_names": ["a", "b"]})";
  CHECK(error_of(first) ==
        "mdp.json: state 0, action 1: \"phi\" has 3 numbers, but the first action's \"phi\" has 2 "
        "(every \"phi\" needs one number per feature)");
  CHECK(error_of(replaced(replaced(first, "[1, 2, 3]", "[1, 2]"), "[\"a\", \"b\"]",
                          "[\"a\", \"b\", \"c\"]")) ==
        "mdp.json: \"feature_names\" has 3 names, but the actions' \"phi\" arrays have 2 numbers");
  CHECK(error_of(replaced(first, "[1, 2]}, ", "[]}, ")) ==
        "mdp.json: state 0, action 0: \"phi\" is empty; it needs one number per feature");
  std::string wide = "[0";
  for (int k = 1; k < 5000; ++k) wide += ", 0";
  wide += "]";
  CHECK(error_of(replaced(first, "[1, 2]}, ", wide + "}, ")) ==
        "mdp.json: state 0, action 0: \"phi\" has more than 4096 numbers; at most 4096 features "
        "are supported");
  Result<Mdp> ok = parse_mdp_json(replaced(first, "[1, 2, 3]", "[3, 4]"), "mdp.json");
  require_ok(ok);
  CHECK(ok->feature_names() == std::vector<std::string>{"a", "b"});
  CHECK(ok->phi(1)[1] == 4.0f);
}

TEST_CASE("mdp json: duplicate keys", "[mdp_json]") {
  CHECK(error_of(replaced(kExample, "\"gamma\": 0.9,", "\"gamma\": 0.9, \"gamma\": 0.8,")) ==
        "mdp.json: the key \"gamma\" appears twice");
  CHECK(error_of(
            replaced(kExample, "\"gamma\": 0.9,", "\"note\": 1, \"gamma\": 0.9, \"note\": 2,")) ==
        "mdp.json: the key \"note\" appears twice");
  CHECK(error_of(replaced(kExample, "{\"next\": 1,", "{\"next\": 1, \"next\": 1,")) ==
        "mdp.json: state 0, action 0: the key \"next\" appears twice");
  CHECK(error_of(replaced(kExample, "[0.5, 0.5]}", "[0.5, 0.5], \"phi\": [1, 1]}")) ==
        "mdp.json: state 1, action 0: the key \"phi\" appears twice");
  CHECK(error_of(replaced(kExample, "{\"actions\": [{\"next\": 0, \"phi\": [0.5",
                          "{\"actions\": [], \"actions\": [{\"next\": 0, \"phi\": [0.5")) ==
        "mdp.json: state 1: the key \"actions\" appears twice");
}

TEST_CASE("mdp json: files", "[mdp_json]") {
  TempDir dir;
  SECTION("missing, a directory, empty, a stream with nothing in it") {
    const std::string missing = dir.file("missing.json");
    Result<Mdp> r = load_mdp_json(missing);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() == missing + ": cannot open for reading: No such file or directory");
    CHECK(load_mdp_json(dir.path().string()).error() ==
          dir.path().string() + ": is a directory, not a file");
    const std::string empty = dir.write("empty.json", "");
    CHECK(load_mdp_json(empty).error() == empty + ": the file is empty");
    CHECK(load_mdp_json("/dev/null").error() == "/dev/null: the file is empty");
  }
  SECTION("larger than the limit: refused before reading") {
    const std::string huge = dir.file("huge.json");
    { std::ofstream create(huge); }
    std::filesystem::resize_file(huge, (uintmax_t{8} << 30) + 1);  // sparse: no disk used
    CHECK(load_mdp_json(huge).error() ==
          huge + ": the file is 8589934593 bytes, larger than the limit of 8 GiB");
  }
  SECTION("errors inside a file name the file") {
    const std::string bad = dir.write("bad.json", replaced(kExample, "\"next\": 1", "\"next\": 7"));
    CHECK(load_mdp_json(bad).error() ==
          bad + ": state 0, action 0: \"next\" is 7, but the file has 2 states");
    const std::string cut = dir.write("cut.json", kExample.substr(0, 100));
    CHECK_THAT(load_mdp_json(cut).error(),
               StartsWith(cut + ": not valid JSON: it ends early, after byte 100"));
  }
  SECTION("saving: unwritable places and names the format cannot hold") {
    Result<Mdp> mdp = parse_mdp_json(kExample, "mdp.json");
    REQUIRE(mdp.ok());
    const std::string nowhere = dir.file("no/such/dir/mdp.json");
    CHECK(save_mdp_json(*mdp, nowhere).error() ==
          nowhere + ": cannot open for writing: No such file or directory");
    CHECK(save_mdp_json(*mdp, "/dev/full").error() ==
          "/dev/full: cannot write: No space left on device");
    // Empty and repeated names never get this far (MdpBuilder refuses them); bytes that are
    // not UTF-8 are a concern of the format only.
    MdpBuilder b(std::vector<std::string>{"\xc3", "b"});
    b.add_state();
    b.add_action(0, std::vector<float>{1.f, 2.f});
    b.add_start_state(0);
    Result<Mdp> odd = b.build();
    REQUIRE(odd.ok());
    const std::string path = dir.file("odd.json");
    CHECK(save_mdp_json(*odd, path).error() == path + ": feature name 0 is not valid UTF-8");
  }
}

TEST_CASE("mdp json: ignored values cost constant memory in files", "[mdp_json]") {
  TempDir dir;
  auto load = [&](const std::string& text) { return load_mdp_json(dir.write("m.json", text)); };
  // Strings under unknown keys past 1 MiB are skipped unread, whatever they hold: ASCII, UTF-8
  // multi-byte characters and escapes (a cut never splits a character or a surrogate pair).
  for (const std::string& unit : {std::string("x"), std::string("\xC3\xA9"),
                                  std::string("\\uD83D\\uDE00"), std::string("\\\"")}) {
    std::string big;
    while (big.size() < (uint64_t{3} << 20)) big += unit;
    Result<Mdp> r =
        load(replaced(kExample, "\"gamma\": 0.9,", "\"gamma\": 0.9, \"note\": \"" + big + "\","));
    require_ok(r);
    CHECK(r->num_edges() == 3);
  }
  {
    std::string big(64 << 20, 'y');
    Result<Mdp> r =
        load(replaced(kExample, "\"gamma\": 0.9,", "\"gamma\": 0.9, \"note\": \"" + big + "\","));
    require_ok(r);
  }
  // A syntax error after a skipped string is reported at its byte in the file.
  {
    const std::string text =
        replaced(kExample, "\"gamma\": 0.9,",
                 "\"gamma\": 0.9, \"note\": \"" + std::string(3 << 20, 'z') + "\", ]");
    Result<Mdp> r = load(text);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Contains("at byte " + std::to_string(text.find(", ]") + 3)));
  }
  // A raw control character inside the skipped part is still reported.
  {
    std::string big(3 << 20, 'w');
    big[2 << 20] = '\x01';
    Result<Mdp> r =
        load(replaced(kExample, "\"gamma\": 0.9,", "\"gamma\": 0.9, \"note\": \"" + big + "\","));
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Contains("not valid JSON"));
  }
  // A name the reader keeps must be shorter than 1 MiB (so a cut string is never kept).
  {
    Result<Mdp> r = load(replaced(kExample, "\"f1\"", "\"" + std::string(2 << 20, 'n') + "\""));
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Contains("\"feature_names\"[1] is 1 MiB or longer"));
  }
  // An endless run of '[' under an unknown key ends at the nesting limit, not in memory.
  {
    Result<Mdp> r = load(replaced(kExample, "\"gamma\": 0.9,",
                                  "\"gamma\": 0.9, \"deep\": " + std::string(1'200'000, '[')));
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error(), Contains("values nest deeper than 1000000 levels (at byte "));
  }
}
