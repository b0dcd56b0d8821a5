#pragma once
// The MDP interchange format, "styleirl-mdp/1" (specified in docs/formats.md):
//
//   {"format": "styleirl-mdp/1", "gamma": 0.9,
//    "feature_names": ["f0", "f1"],
//    "start_states": [0],
//    "states": [{"actions": [{"next": 1, "phi": [0.0, 1.0]}, {"next": 0, "phi": [1.0, 0.0]}]},
//               {"actions": [{"next": 0, "phi": [0.5, 0.5]}]}]}
//
// Reading takes one of two paths to the same Mdp. Text laid out as the writer lays it out (its
// key order, any whitespace) is read by a fast path straight into the Mdp's arrays (a file is
// memory-mapped; numbers by std::from_chars). Anything else, and every file with a problem,
// goes through a streaming SAX parser into an MdpBuilder, which holds the MDP's own arrays
// plus one action's features, never a document tree, and writes the messages below. (A file
// that puts "feature_names" after "states" costs one extra copy of the arrays at the end,
// because the builder is made before the names are known; the writer always puts names first.)
//
// Every error is one line that starts with the file (or source) name and says what is wrong
// and where, e.g.
//   mdp.json: state 3, action 1: "next" is 7, but the file has 5 states
//   mdp.json: state 2, action 0: "phi" has 3 numbers, expected 2 (one per feature name)
//   mdp.json: not valid JSON at byte 120 (line 4, column 9): syntax error while parsing ...

#include <string>
#include <string_view>

#include "core/mdp/mdp.h"
#include "core/util/result.h"

namespace styleirl {

// The value of the "format" key of an MDP file.
inline constexpr std::string_view kMdpFormat = "styleirl-mdp/1";

// Reads the MDP file at path (at most kMaxInterchangeBytes, 8 GiB). Errors name the path.
Result<Mdp> load_mdp_json(const std::string& path);

// Parses MDP text; errors start with source_name.
Result<Mdp> parse_mdp_json(std::string_view text, const std::string& source_name);

// The streaming reader alone, without the fast path: the same results and messages, slower.
// For `bench load`, which times both, and for the tests that compare them.
Result<Mdp> load_mdp_json_streaming(const std::string& path);
Result<Mdp> parse_mdp_json_streaming(std::string_view text, const std::string& source_name);

// The MDP as text in the format above, one state per line. Reading it back gives an identical
// MDP: the same arrays bit for bit. Feature names are written as their bytes, so the text is
// valid JSON only when they are valid UTF-8 (save_mdp_json checks this).
std::string mdp_to_json(const Mdp& mdp);

// Writes mdp_to_json(mdp) to path, streaming (the text is never held whole). Fails when the
// file cannot be written, or when the MDP could not be read back: a feature name that is not
// valid UTF-8 (MdpBuilder allows any bytes; the format does not).
Status save_mdp_json(const Mdp& mdp, const std::string& path);

}  // namespace styleirl
