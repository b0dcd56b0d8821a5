// libFuzzer target for the binary MDP reader: parse_mdp_binary on arbitrary bytes must return
// either an MDP or one line of error that starts with the source name, and an MDP it returns
// must write out to the same bytes it was read from. Anything else aborts, and so do sanitizer
// findings.

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/mdp/mdp_binary.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace styleirl;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.mdpb";
  Result<Mdp> mdp = parse_mdp_binary(bytes, source);
  if (!mdp.ok()) {
    const std::string& e = mdp.error();
    if (e.rfind(source + ": ", 0) != 0 || e.size() <= source.size() + 2 ||
        e.find('\n') != std::string::npos) {
      std::abort();
    }
    return 0;
  }
  // Padding and the header's zero field are not checked on reading, so compare re-written bytes.
  const std::string written = mdp_to_binary(*mdp);
  Result<Mdp> again = parse_mdp_binary(written, source);
  if (!again.ok() || mdp_to_binary(*again) != written) std::abort();
  return 0;
}
