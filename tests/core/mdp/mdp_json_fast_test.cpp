// The MDP JSON reader's fast path (core/mdp/mdp_json_fast.h) against the streaming reader: it
// takes the writer's text, and on any text, canonical, edited or broken, the reader gives what
// the streaming reader alone gives: the same MDP bit for bit, or the same message.

#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "core/mdp/mdp_json.h"
#include "core/mdp/mdp_json_fast.h"
#include "core/mdp/random_mdp.h"
#include "tests/core/mdp/temp_dir.h"

using namespace styleirl;

namespace {

bool same_arrays(const Mdp& a, const Mdp& b) {
  auto eq = [](auto x, auto y) {
    return x.size() == y.size() &&
           (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return a.gamma() == b.gamma() && a.feature_names() == b.feature_names() &&
         eq(a.row_offsets(), b.row_offsets()) && eq(a.next_states(), b.next_states()) &&
         eq(a.features(), b.features()) && eq(a.start_states(), b.start_states());
}

// parse_mdp_json and the streaming reader alone agree on text.
void agree(const std::string& text) {
  INFO(text.substr(0, 300));
  Result<Mdp> both = parse_mdp_json(text, "m.json");
  Result<Mdp> streaming = parse_mdp_json_streaming(text, "m.json");
  REQUIRE(both.ok() == streaming.ok());
  if (both.ok()) {
    CHECK(same_arrays(*both, *streaming));
  } else {
    CHECK(both.error() == streaming.error());
  }
}

std::string small_text(int quantize = 0) {
  RandomMdpSpec spec;
  spec.states = 3;
  spec.actions = 2;
  spec.features = 2;
  spec.start_states = 2;
  spec.quantize = quantize;
  Result<Mdp> mdp = make_random_mdp(spec);
  REQUIRE(mdp.ok());
  return mdp_to_json(*mdp);
}

// text with the first `from` replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("the fast path reads the writer's text, bit for bit", "[mdp][json]") {
  for (const int quantize : {0, 4}) {
    RandomMdpSpec spec;
    spec.states = 500;
    spec.actions = 6;
    spec.features = 5;
    spec.start_states = 3;
    spec.quantize = quantize;
    Result<Mdp> mdp = make_random_mdp(spec);
    REQUIRE(mdp.ok());
    const std::string text = mdp_to_json(*mdp);
    std::optional<Mdp> fast = parse_mdp_json_fast(text);
    REQUIRE(fast.has_value());
    CHECK(same_arrays(*fast, *mdp));
    agree(text);
  }
}

TEST_CASE("the fast path reads a mapped file, and a file it does not take still loads",
          "[mdp][json]") {
  testing::TempDir dir;
  const std::string text = small_text();
  // "gamma" after "feature_names": the fast path gives up, the streaming reader reads it.
  const std::string gamma = text.substr(
      text.find("\"gamma\""), text.find(",\n \"feature_names\"") - text.find("\"gamma\""));
  const std::string reordered =
      edited(edited(text, gamma + ",\n ", ""), "\"start_states\"", gamma + ", \"start_states\"");
  REQUIRE_FALSE(parse_mdp_json_fast(reordered).has_value());
  Result<Mdp> a = load_mdp_json(dir.write("a.json", text));
  Result<Mdp> b = load_mdp_json(dir.write("b.json", reordered));
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(same_arrays(*a, *b));
  Result<Mdp> missing = load_mdp_json(dir.file("none.json"));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().find("none.json: cannot open for reading") != std::string::npos);
  Result<Mdp> empty = load_mdp_json(dir.write("empty.json", ""));
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error().find("the file is empty") != std::string::npos);
}

TEST_CASE("numbers are valued as the streaming reader values them", "[mdp][json]") {
  const std::string text = small_text();
  const std::vector<std::string> numbers = {"-0",
                                            "-0.0",
                                            "0",
                                            "1",
                                            "-1",
                                            "0.1",
                                            "1e5",
                                            "1E5",
                                            "1e+5",
                                            "1e-5",
                                            "2.5e-3",
                                            "1e-40",
                                            "1e-320",
                                            "1e-400",
                                            "3.4028235e38",
                                            "3.4028236e38",
                                            "1e39",
                                            "-3.5e38",
                                            "1e999",
                                            "123456789012345678",
                                            "1234567890123456789",
                                            "12345678901234567890",
                                            "123456789012345678901234567890",
                                            "-123456789012345678901",
                                            "01",
                                            "1.",
                                            ".5",
                                            "+1",
                                            "-",
                                            "1e",
                                            "1e+",
                                            "0x10",
                                            "NaN",
                                            "Infinity",
                                            "1.5e308",
                                            "4.9e-324",
                                            "0.000000000000000000001",
                                            "9007199254740993",
                                            "1.00000001192092896",
                                            "\"1\"",
                                            "true",
                                            "null",
                                            "[1]",
                                            "{}",
                                            " 7 "};
  const std::vector<std::string> indices = {"0",
                                            "1",
                                            "2",
                                            "3",
                                            "-0",
                                            "-1",
                                            "1.0",
                                            "1e0",
                                            "01",
                                            "00",
                                            "4294967294",
                                            "4294967295",
                                            "99999999999999999999",
                                            "\"0\"",
                                            "null",
                                            "",
                                            "2 3"};
  // The first value after `prefix` (up to the next ',' or ']') replaced by `value`.
  auto with_value = [&](const std::string& prefix, const std::string& value) {
    std::string t = text;
    const size_t at = t.find(prefix) + prefix.size();
    return t.replace(at, t.find_first_of(",]", at) - at, value);
  };
  for (const std::string& n : numbers) {
    agree(with_value("\"phi\": [", n));
    agree(with_value("\"gamma\": ", n));
  }
  for (const std::string& i : indices) {
    agree(with_value("\"next\": ", i));
    agree(with_value("\"start_states\": [", i));
  }
  for (const std::string gamma : {"0", "1", "0.5", "1e-1", "-0.5", "0.99999999999999999"}) {
    agree(with_value("\"gamma\": ", gamma));
  }
}

TEST_CASE("every edit of a byte gives what the streaming reader gives", "[mdp][json]") {
  const std::string text = small_text(4);
  const std::vector<std::string> inserts = {
      "",         "0", "-", ".", "e", "\"", "\\",   " ",
      "\t",       "}", "]", ",", ":", "x",  "\x80", std::string(1, '\0'),
      "\xc3\xa9", "[", "{"};
  for (size_t i = 0; i <= text.size(); ++i) {
    for (const std::string& s : inserts) {
      std::string inserted = text;
      inserted.insert(i, s);
      agree(inserted);
      if (i < text.size()) {
        std::string replaced = text;
        replaced.replace(i, 1, s);
        agree(replaced);
      }
    }
  }
  agree(text + "   \n");
  agree(text + "x");
  agree("\xef\xbb\xbf" + text);  // a byte-order mark
  agree(text.substr(0, text.size() / 2));
  agree("");
}

TEST_CASE("names, counts and shapes the fast path leaves to the streaming reader", "[mdp][json]") {
  const std::string text = small_text();
  agree(edited(text, "\"feature_names\": [\"f0\"", "\"feature_names\": [\"f1\""));  // twice
  agree(edited(text, "\"feature_names\": [\"f0\"", "\"feature_names\": [\"\""));
  agree(edited(text, "\"feature_names\": [\"f0\"", "\"feature_names\": [\"caf\xc3\xa9\""));
  agree(edited(text, "\"feature_names\": [\"f0\"", "\"feature_names\": [\"a\\u0041\""));
  agree(edited(text, "\"feature_names\": [\"f0\", \"f1\"]", "\"feature_names\": [\"f0\"]"));
  agree(edited(text, "\"feature_names\": [\"f0\", \"f1\"]", "\"feature_names\": []"));
  agree(edited(text, "\"start_states\": [", "\"start_states\": [], \"s\": ["));
  agree(edited(text, "\"format\": \"styleirl-mdp/1\"", "\"format\": \"styleirl-mdp/2\""));
  agree(edited(text, "{\"actions\": [", "{\"actions\": [], \"more\": ["));
  agree(edited(text, "\"phi\": [", "\"phi\": [0.5, "));
  agree(edited(text, "\"states\": [", "\"states\": [], \"other\": ["));
  agree(edited(text, "]}\n ]}", "]}, {\"actions\": [{\"next\": 9, \"phi\": [0, 0]}]}\n ]}"));
  agree(edited(text, "{\"format\"", "{\"format\": \"styleirl-mdp/1\", \"format\""));
  agree(edited(text, "{\"next\": ", "{\"phi\": [0, 0], \"next\": "));
  agree(edited(text, " ]}\n", " ], \"extra\": {\"a\": [1, 2]}}\n"));
  const std::string long_name(size_t{1} << 20, 'n');
  agree(edited(text, "\"feature_names\": [\"f0\"", "\"feature_names\": [\"" + long_name + "\""));
}
