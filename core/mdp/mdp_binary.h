#pragma once
// The binary MDP format, "styleirl-mdp-binary/1" (specified in docs/formats.md): the Mdp's own
// arrays as they lie in memory, behind a fixed 128-byte header, for MDPs too large to read
// quickly as JSON. Little-endian; every array starts at a multiple of 64 bytes from the start of
// the file, so the file can also be memory-mapped and its arrays used in place.
//
//   offset  size  field
//        0     8  magic: 0x89 'S' 'I' 'R' 'L' 'M' 'D' 'P'
//        8     4  version (1)
//       12     4  byte-order mark 0x01020304 (reads as 0x04030201 on a big-endian writer)
//       16     8  N, states            24     8  E, actions (edges)
//       32     4  K, features          36     4  S, start states
//       40     8  gamma (IEEE double)  48     8  bytes of the feature-name block
//       56     8  total file size      64    64  zero
//   then, each padded with zeros to a multiple of 64 bytes:
//     row offsets (N+1 x u64), next states (E x u32), features (E x K x f32, edge-major),
//     start states (S x u32), feature names (each a u32 length followed by its bytes).
//
// Reading checks every size in the header against the file's real size before it allocates
// anything, so a hostile header costs nothing; then the arrays are validated exactly as the JSON
// reader validates them (MdpBuilder::build). Errors are one line starting with the path.

#include <string>
#include <string_view>

#include "core/mdp/mdp.h"
#include "core/util/result.h"

namespace styleirl {

inline constexpr std::string_view kMdpBinaryFormat = "styleirl-mdp-binary/1";

// True when the file at path starts with the binary format's magic bytes.
bool is_mdp_binary_file(const std::string& path);

Result<Mdp> load_mdp_binary(const std::string& path);

// The same, from bytes in memory; errors start with source_name.
Result<Mdp> parse_mdp_binary(std::string_view bytes, const std::string& source_name);

// The file's bytes as save_mdp_binary writes them.
std::string mdp_to_binary(const Mdp& mdp);

// Writes the MDP to a temporary file beside path and renames it into place, so a failed write
// (a full disk) leaves any existing file at path untouched and no partial file behind.
Status save_mdp_binary(const Mdp& mdp, const std::string& path);

// Reads an MDP in either format, chosen by the file's first bytes (not its name).
Result<Mdp> load_mdp(const std::string& path);

}  // namespace styleirl
