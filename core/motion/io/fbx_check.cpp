// Binary and ASCII FBX checks of format_check.h. The binary layout (a record: end offset,
// property count, property bytes, name; its properties; its child records closed by a null
// record) is walked with an explicit stack, never by recursion.

#include <cstring>
#include <vector>

#include "core/motion/io/format_check.h"

namespace styleirl {

namespace {

constexpr size_t kFbxBinaryHeader = 27;  // "Kaydara FBX Binary  \0\x1a\0" and the version

uint64_t read_le(std::string_view bytes, uint64_t at, int width) {
  uint64_t v = 0;
  std::memcpy(&v, bytes.data() + at, static_cast<size_t>(width));  // little-endian hosts only
  return v;
}

class FbxBinaryWalk {
 public:
  FbxBinaryWalk(std::string_view bytes, const std::string& name, bool wide)
      : b_(bytes),
        name_(name),
        word_(wide ? 8 : 4),
        header_(wide ? 25 : 13),
        budget_(kFbxArrayBudget + 16 * bytes.size()) {}

  Status run() {
    uint64_t pos = kFbxBinaryHeader;
    while (true) {
      const bool top = open_.empty();
      // Children are read while a null record's room is left before the parent's end (as
      // Assimp reads them; its own writer leaves the null record out after the last child).
      const uint64_t limit = top ? b_.size() : open_.back();
      if (!top && pos + header_ > limit) {
        if (pos > limit) return at(pos, "a child record runs past its parent's end");
        pos = open_.back();
        open_.pop_back();
        continue;
      }
      if (pos + header_ > limit) return at(pos, "the record header runs past the end of the file");
      const uint64_t end = read_le(b_, pos, word_);
      const uint64_t num_props = read_le(b_, pos + word_, word_);
      const uint64_t prop_bytes = read_le(b_, pos + 2 * word_, word_);
      const uint64_t name_bytes = static_cast<unsigned char>(b_[pos + 3 * word_]);
      if (end == 0) {  // a null record: the end of the top-level list
        if (top) return {};
        pos += header_;
        continue;
      }
      if (end <= pos || end > limit) {
        return at(pos, "the record's end offset " + std::to_string(end) + " lies outside " +
                           (top ? "the file" : "its parent record"));
      }
      const uint64_t props = pos + header_ + name_bytes;
      if (props > end || prop_bytes > end - props) {
        return at(pos, "the record's name and properties run past its end");
      }
      if (Status s = properties(props, prop_bytes, num_props); !s) return s;
      const uint64_t after = props + prop_bytes;
      if (after < end) {
        if (end - after < header_) return at(pos, "the record has no room for its null record");
        if (static_cast<int>(open_.size()) >= kMaxFbxDepth) {
          return at(pos, "records nest deeper than " + std::to_string(kMaxFbxDepth) + " levels");
        }
        open_.push_back(end);
        pos = after;
      } else {
        pos = end;
      }
    }
  }

 private:
  Error at(uint64_t pos, const std::string& what) const {
    return Error{name_ + ": binary FBX record at byte " + std::to_string(pos) + ": " + what};
  }

  Status properties(uint64_t begin, uint64_t length, uint64_t count) {
    const uint64_t end = begin + length;
    uint64_t q = begin;
    for (uint64_t k = 0; k < count; ++k) {
      if (q >= end)
        return at(q, "fewer property bytes than its " + std::to_string(count) + " properties need");
      const char type = b_[q++];
      uint64_t need = 0;
      switch (type) {
        case 'C':
          need = 1;
          break;
        case 'Y':
          need = 2;
          break;
        case 'I':
        case 'F':
          need = 4;
          break;
        case 'D':
        case 'L':
          need = 8;
          break;
        case 'S':
        case 'R':
          if (end - q < 4) return at(q, "a string property's length runs past the properties");
          need = 4 + read_le(b_, q, 4);
          break;
        case 'b':
        case 'f':
        case 'i':
        case 'd':
        case 'l': {
          Result<uint64_t> n = array(q, end, type == 'b' ? 1 : type == 'f' || type == 'i' ? 4 : 8);
          if (!n) return Error{n.error()};
          need = *n;
          break;
        }
        default:
          return at(q - 1, "unknown property type byte " +
                               std::to_string(static_cast<unsigned char>(type)));
      }
      if (need > end - q) return at(q, "a property runs past the record's properties");
      q += need;
    }
    if (q != end) return at(q, "the properties do not fill their declared length");
    return {};
  }

  // The bytes an array property takes after its type byte; bounds what it expands to.
  Result<uint64_t> array(uint64_t q, uint64_t end, uint64_t element) {
    if (end - q < 12) return at(q, "an array property's header runs past the properties");
    const uint64_t count = read_le(b_, q, 4);
    const uint64_t encoding = read_le(b_, q + 4, 4);
    const uint64_t stored = read_le(b_, q + 8, 4);
    if (encoding == 0 && stored != count * element) {
      return at(q, "a raw array of " + std::to_string(count) + " values stores " +
                       std::to_string(stored) + " bytes, not " + std::to_string(count * element));
    }
    if (encoding > 1)
      return at(q, "an array property's encoding " + std::to_string(encoding) + " is unknown");
    expanded_ += count * element;
    if (expanded_ > budget_) {
      return at(q, "the arrays expand to more than " + std::to_string(budget_ >> 20) +
                       " MiB (64 MiB plus 16 times the file's size)");
    }
    return 12 + stored;
  }

  std::string_view b_;
  const std::string& name_;
  int word_;
  uint64_t header_;
  uint64_t budget_;
  uint64_t expanded_ = 0;
  std::vector<uint64_t> open_;  // end offsets of the records whose children are being read
};

}  // namespace

Status check_fbx_binary(std::string_view bytes, const std::string& name) {
  if (bytes.size() < kFbxBinaryHeader) {
    return Error{name + ": the binary FBX header is cut short (" + std::to_string(bytes.size()) +
                 " bytes)"};
  }
  const uint64_t version = read_le(bytes, 23, 4);
  if (version < 6100 || version > 7999) {
    return Error{name + ": binary FBX version " + std::to_string(version) +
                 " is not one this importer reads (6100 to 7999)"};
  }
  return FbxBinaryWalk(bytes, name, version >= 7500).run();
}

Status check_fbx_ascii(std::string_view text, const std::string& name) {
  int depth = 0;
  int line = 1;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '"' || c == '\n') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == ';') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '{') {
      if (++depth > kMaxFbxDepth) {
        return Error{name + ": line " + std::to_string(line) + ": the FBX nests deeper than " +
                     std::to_string(kMaxFbxDepth) + " levels"};
      }
    } else if (c == '}') {
      --depth;
    } else if (c == '*' && i + 1 < text.size() &&
               std::isdigit(static_cast<unsigned char>(text[i + 1]))) {
      uint64_t n = 0;
      size_t j = i + 1;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) &&
             n < (uint64_t{1} << 40)) {
        n = n * 10 + static_cast<uint64_t>(text[j++] - '0');
      }
      if (n > text.size() - j) {
        return Error{name + ": line " + std::to_string(line) + ": an array declares " +
                     std::string(text.substr(i + 1, std::min<size_t>(j - i - 1, 20))) +
                     " values, more than the bytes left in the file"};
      }
      i = j - 1;
    }
  }
  return {};
}

}  // namespace styleirl
