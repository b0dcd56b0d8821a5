#pragma once
// Internal to core/mdp: the fast path of the MDP JSON reader (mdp_json.h).
//
// It reads text laid out as the writer lays it out, keys in the writer's order ("format",
// "gamma", "feature_names", "start_states", "states"; "actions"; "next", "phi"), with any JSON
// whitespace, straight into the Mdp's own arrays: numbers by std::from_chars, no allocation per
// value, no event stream. Anything else, or anything wrong — another key order, an unknown key,
// an escape or a byte >= 0x80 in a string, an integer written with a sign or of more than 18
// digits, a number outside its range, a "phi" of the wrong length, a bad index, trailing text —
// makes it give up (nullopt) without a message, and the caller then reads the same text with
// the streaming SAX reader, whose messages name the line, column and field.
//
// Contract: when it returns an Mdp, the streaming reader would return the same Mdp, array for
// array and bit for bit (numbers are the correctly rounded doubles nlohmann::json's strtod
// gives, integers converted as its integer tokens are; "phi" values then rounded to float).

#include <optional>
#include <string_view>

#include "core/mdp/mdp.h"

namespace styleirl {

std::optional<Mdp> parse_mdp_json_fast(std::string_view text);

}  // namespace styleirl
