// The binary MDP format: exact round trips through memory and files, loading either format by
// content, and one test per kind of damaged or hostile file, each checking that the message
// names the source and what is wrong.

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/mdp/mdp_binary.h"
#include "core/mdp/mdp_json.h"
#include "core/mdp/random_mdp.h"
#include "tests/core/mdp/temp_dir.h"

using namespace styleirl;
using Catch::Contains;
using Catch::StartsWith;
using styleirl::testing::TempDir;

namespace {

Mdp random_mdp(int64_t states, int actions, int features) {
  RandomMdpSpec spec;
  spec.states = states;
  spec.actions = actions;
  spec.features = features;
  spec.start_states = 3;
  spec.seed = 7;
  Result<Mdp> mdp = make_random_mdp(spec);
  REQUIRE(mdp.ok());
  return std::move(mdp).value();
}

bool identical(const Mdp& a, const Mdp& b) {
  auto eq = [](auto x, auto y) { return std::equal(x.begin(), x.end(), y.begin(), y.end()); };
  return a.gamma() == b.gamma() && a.feature_names() == b.feature_names() &&
         eq(a.row_offsets(), b.row_offsets()) && eq(a.next_states(), b.next_states()) &&
         eq(a.features(), b.features()) && eq(a.start_states(), b.start_states());
}

// Header fields by byte offset (docs/formats.md).
constexpr size_t kStatesAt = 16, kEdgesAt = 24, kFeaturesAt = 32, kVersionAt = 8;
constexpr size_t kByteOrderAt = 12, kGammaAt = 40, kFileBytesAt = 56, kHeader = 128;

template <typename T>
void poke(std::string& bytes, size_t at, T value) {
  REQUIRE(at + sizeof(T) <= bytes.size());
  std::memcpy(bytes.data() + at, &value, sizeof(T));
}

std::string error_of(const std::string& bytes) {
  Result<Mdp> r = parse_mdp_binary(bytes, "m.mdpb");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error(), StartsWith("m.mdpb: "));
  CHECK(r.error().find('\n') == std::string::npos);
  return r.error();
}

}  // namespace

TEST_CASE("binary MDPs round-trip bit for bit, in memory and through files", "[mdp][binary]") {
  const Mdp mdp = random_mdp(300, 4, 5);
  const std::string bytes = mdp_to_binary(mdp);
  CHECK(bytes.size() % 64 == 0);
  Result<Mdp> back = parse_mdp_binary(bytes, "m.mdpb");
  REQUIRE(back.ok());
  CHECK(identical(*back, mdp));

  TempDir dir;
  const std::string path = dir.file("m.mdpb");
  REQUIRE(save_mdp_binary(mdp, path).ok());
  CHECK(testing::read_file(path) == bytes);
  CHECK_FALSE(std::filesystem::exists(path + ".partial"));
  Result<Mdp> loaded = load_mdp_binary(path);
  REQUIRE(loaded.ok());
  CHECK(identical(*loaded, mdp));
}

TEST_CASE("load_mdp chooses the format by content, not by name", "[mdp][binary]") {
  const Mdp mdp = random_mdp(50, 3, 2);
  TempDir dir;
  const std::string binary_named_json = dir.file("looks.json");
  const std::string json_named_binary = dir.file("looks.mdpb");
  REQUIRE(save_mdp_binary(mdp, binary_named_json).ok());
  REQUIRE(save_mdp_json(mdp, json_named_binary).ok());
  CHECK(is_mdp_binary_file(binary_named_json));
  CHECK_FALSE(is_mdp_binary_file(json_named_binary));
  for (const std::string& path : {binary_named_json, json_named_binary}) {
    Result<Mdp> loaded = load_mdp(path);
    REQUIRE(loaded.ok());
    CHECK(identical(*loaded, mdp));
  }
  Result<Mdp> missing = load_mdp(dir.file("missing.mdpb"));
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error(), Contains("missing.mdpb") && Contains("No such file"));
}

TEST_CASE("a damaged header is refused before anything is allocated", "[mdp][binary]") {
  const std::string good = mdp_to_binary(random_mdp(20, 2, 3));
  CHECK_THAT(error_of(good.substr(0, 100)), Contains("shorter than the binary MDP header"));
  CHECK_THAT(error_of(good.substr(0, good.size() - 64)), Contains("cut off or appended to"));
  CHECK_THAT(error_of(good + std::string(64, '\0')), Contains("cut off or appended to"));

  std::string magic = good;
  magic[1] = 'X';
  CHECK_THAT(error_of(magic), Contains("not a binary MDP file"));
  std::string version = good;
  poke<uint32_t>(version, kVersionAt, 2);
  CHECK_THAT(error_of(version), Contains("version 2; this build reads version 1"));
  std::string order = good;
  poke<uint32_t>(order, kByteOrderAt, 0x04030201);
  CHECK_THAT(error_of(order), Contains("other byte order"));

  // A 4 KB file that claims billions of states or actions: refused by size, not by allocation.
  std::string states = good;
  poke<uint64_t>(states, kStatesAt, uint64_t{4000000000});
  CHECK_THAT(error_of(states), Contains("need more bytes than the file has"));
  std::string edges = good;
  poke<uint64_t>(edges, kEdgesAt, std::numeric_limits<uint64_t>::max() / 2);
  CHECK_THAT(error_of(edges), Contains("need more bytes than the file has"));
  std::string huge_states = good;
  poke<uint64_t>(huge_states, kStatesAt, std::numeric_limits<uint64_t>::max());
  CHECK_THAT(error_of(huge_states), Contains("at most 2^32-1"));
  std::string features = good;
  poke<uint32_t>(features, kFeaturesAt, 0);
  CHECK_THAT(error_of(features), Contains("between 1 and 4096"));
  std::string sizes = good;
  poke<uint64_t>(sizes, kEdgesAt, uint64_t{1});
  CHECK_THAT(error_of(sizes), Contains("do not add up"));
}

TEST_CASE("the arrays are validated as the JSON reader validates them", "[mdp][binary]") {
  const Mdp mdp = random_mdp(20, 2, 3);  // 20 states, 40 actions, K = 3
  const std::string good = mdp_to_binary(mdp);
  const size_t offsets_at = kHeader;
  const size_t next_at = offsets_at + 192;  // 21 x 8 = 168 bytes, padded to 192
  const size_t phi_at = next_at + 192;      // 40 x 4 = 160, padded to 192

  std::string next = good;
  poke<uint32_t>(next, next_at + 4 * 5, 20);
  CHECK_THAT(error_of(next), Contains("state 2, action 1: next state 20 is out of range"));
  std::string nan = good;
  poke<float>(nan, phi_at + 4 * 7, std::numeric_limits<float>::quiet_NaN());
  CHECK_THAT(error_of(nan), Contains("state 1, action 0: phi[1] is not a finite number"));
  std::string decreasing = good;
  poke<uint64_t>(decreasing, offsets_at + 8 * 3, 1);
  CHECK_THAT(error_of(decreasing), Contains("row offsets decrease at state 2"));
  std::string first = good;
  poke<uint64_t>(first, offsets_at, 1);
  CHECK_THAT(error_of(first), Contains("do not start at 0"));
  std::string gamma = good;
  poke<double>(gamma, kGammaAt, 1.0);
  CHECK_THAT(error_of(gamma), Contains("gamma must be in (0, 1)"));
  std::string size_field = good;
  poke<uint64_t>(size_field, kFileBytesAt, good.size() + 1);
  CHECK_THAT(error_of(size_field), Contains("the header says the file has"));
}

TEST_CASE("feature names survive any bytes, and a damaged name block is refused", "[mdp][binary]") {
  MdpBuilder b(std::vector<std::string>{"goal", std::string("a\0b", 3), "\xff"});
  b.set_gamma(0.5);
  b.add_start_state(0);
  b.add_state();
  b.add_action(0, std::vector<float>{1, 2, 3});
  Result<Mdp> mdp = b.build();
  REQUIRE(mdp.ok());
  const std::string good = mdp_to_binary(*mdp);
  Result<Mdp> back = parse_mdp_binary(good, "m.mdpb");
  REQUIRE(back.ok());
  CHECK(back->feature_names() == mdp->feature_names());

  // The name block follows four 64-byte sections; its first length is "goal"'s 4.
  const size_t names_at = kHeader + 4 * 64;
  std::string long_name = good;
  poke<uint32_t>(long_name, names_at, 1000);
  CHECK_THAT(error_of(long_name), Contains("feature name 0 runs past the end of its block"));

  MdpBuilder two(std::vector<std::string>{"ab", "cd"});
  two.add_start_state(0);
  two.add_state();
  two.add_action(0, std::vector<float>{1, 2});
  Result<Mdp> named = two.build();
  REQUIRE(named.ok());
  std::string duplicate = mdp_to_binary(*named);
  std::memcpy(duplicate.data() + names_at + 4 + 2 + 4, "ab", 2);  // "cd" -> "ab"
  CHECK_THAT(error_of(duplicate), Contains("features 0 and 1 are both named \"ab\""));
  std::string extra = mdp_to_binary(*named);
  poke<uint32_t>(extra, names_at + 4 + 2, 1);  // "cd" read as "c", leaving "d" over
  CHECK_THAT(error_of(extra), Contains("bytes after its 2 names"));
}

TEST_CASE("a failed save leaves the previous file untouched and nothing partial", "[mdp][binary]") {
  const Mdp mdp = random_mdp(20, 2, 3);
  TempDir dir;
  const std::string path = dir.file("kept.mdpb");
  REQUIRE(save_mdp_binary(mdp, path).ok());
  const std::string before = testing::read_file(path);
  std::filesystem::create_directory(path + ".partial");  // the temporary cannot be opened
  Status failed = save_mdp_binary(random_mdp(30, 2, 3), path);
  REQUIRE_FALSE(failed.ok());
  CHECK_THAT(failed.error(), StartsWith(path + ": cannot open for writing"));
  CHECK(testing::read_file(path) == before);
  std::filesystem::remove(path + ".partial");
  CHECK(save_mdp_binary(mdp, path).ok());
}
