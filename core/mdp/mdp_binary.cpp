#include "core/mdp/mdp_binary.h"

#include <sys/stat.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "core/mdp/mdp_json.h"

namespace styleirl {

static_assert(std::endian::native == std::endian::little,
              "the binary MDP format is read and written in the host's byte order");

namespace {

constexpr std::array<unsigned char, 8> kMagic = {0x89, 'S', 'I', 'R', 'L', 'M', 'D', 'P'};
constexpr uint32_t kVersion = 1;
constexpr uint32_t kByteOrderMark = 0x01020304;
constexpr uint64_t kHeaderBytes = 128;
constexpr uint64_t kAlign = 64;
constexpr int kMaxFeatures = 4096;

struct Header {
  unsigned char magic[8];
  uint32_t version;
  uint32_t byte_order;
  uint64_t states;
  uint64_t edges;
  uint32_t features;
  uint32_t starts;
  double gamma;
  uint64_t name_bytes;
  uint64_t file_bytes;
  unsigned char zero[64];
};
static_assert(sizeof(Header) == kHeaderBytes);

std::string short_header_message() {
  return "the file is shorter than the binary MDP header (" + std::to_string(kHeaderBytes) +
         " bytes)";
}

uint64_t padded(uint64_t bytes) { return (bytes + kAlign - 1) / kAlign * kAlign; }

// Section sizes in bytes, in file order. Only called once every count is known to be small
// enough (check_counts) for the products not to overflow.
struct Layout {
  uint64_t offsets, next, phi, starts, names;
  uint64_t total() const {
    return kHeaderBytes + padded(offsets) + padded(next) + padded(phi) + padded(starts) +
           padded(names);
  }
};

Layout layout_of(const Header& h) {
  return {(h.states + 1) * 8, h.edges * 4, h.edges * h.features * 4, uint64_t{h.starts} * 4,
          h.name_bytes};
}

std::string errno_message() { return std::strerror(errno); }

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Every count against the file's real size, before anything is allocated.
Status check_counts(const Header& h, uint64_t file_bytes) {
  if (std::memcmp(h.magic, kMagic.data(), kMagic.size()) != 0) {
    return Error{"not a binary MDP file (its first bytes are not the format's magic)"};
  }
  if (h.byte_order != kByteOrderMark) {
    return Error{"the file was written in the other byte order; convert it on this machine"};
  }
  if (h.version != kVersion) {
    return Error{"binary MDP version " + std::to_string(h.version) + "; this build reads version " +
                 std::to_string(kVersion)};
  }
  if (h.file_bytes != file_bytes) {
    return Error{"the header says the file has " + std::to_string(h.file_bytes) +
                 " bytes, but it has " + std::to_string(file_bytes) + " (cut off or appended to)"};
  }
  if (h.states < 1) return Error{"the MDP has no states"};
  if (h.states > std::numeric_limits<StateId>::max()) {
    return Error{"the header claims " + std::to_string(h.states) +
                 " states; at most 2^32-1 are supported"};
  }
  if (h.features < 1 || h.features > kMaxFeatures) {
    return Error{"the header claims " + std::to_string(h.features) +
                 " features; between 1 and 4096 are supported"};
  }
  if (h.starts < 1) return Error{"the MDP has no start states"};
  const uint64_t quarter = file_bytes / 4;
  if (h.states + 1 > file_bytes / 8 || h.edges > quarter / h.features || h.starts > quarter ||
      h.name_bytes > file_bytes) {
    return Error{"the header's counts (" + std::to_string(h.states) + " states, " +
                 std::to_string(h.edges) + " actions) need more bytes than the file has"};
  }
  if (layout_of(h).total() != file_bytes) {
    return Error{"the header's counts do not add up to the file's size of " +
                 std::to_string(file_bytes) + " bytes"};
  }
  return {};
}

// Where the body's bytes come from: a file, or memory (parse_mdp_binary, the fuzz target).
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual bool read(void* out, uint64_t bytes) = 0;  // false when fewer bytes are left
};

class FileSource final : public ByteSource {
 public:
  explicit FileSource(std::FILE* f) : f_(f) {}
  bool read(void* out, uint64_t bytes) override {
    return bytes == 0 || std::fread(out, 1, bytes, f_) == bytes;
  }

 private:
  std::FILE* f_;
};

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::string_view bytes) : bytes_(bytes) {}
  bool read(void* out, uint64_t bytes) override {
    if (bytes > bytes_.size() - pos_) return false;
    if (bytes > 0) std::memcpy(out, bytes_.data() + pos_, bytes);
    pos_ += bytes;
    return true;
  }

 private:
  std::string_view bytes_;
  uint64_t pos_ = 0;
};

template <typename T, typename Alloc>
Status read_section(ByteSource& in, std::vector<T, Alloc>& out, uint64_t count, const char* what) {
  out.resize(count);
  const uint64_t bytes = count * sizeof(T);
  unsigned char pad[kAlign];
  if (!in.read(out.data(), bytes) || !in.read(pad, padded(bytes) - bytes)) {
    return Error{std::string("cannot read the ") + what + ": " + errno_message()};
  }
  return {};
}

Result<std::vector<std::string>> parse_names(const std::vector<char>& block, uint32_t count) {
  std::vector<std::string> names;
  size_t pos = 0;
  for (uint32_t k = 0; k < count; ++k) {
    uint32_t length = 0;
    if (block.size() - pos < sizeof(length)) {
      return Error{"the feature-name block ends before name " + std::to_string(k)};
    }
    std::memcpy(&length, block.data() + pos, sizeof(length));
    pos += sizeof(length);
    if (block.size() - pos < length) {
      return Error{"feature name " + std::to_string(k) + " runs past the end of its block"};
    }
    names.emplace_back(block.data() + pos, length);
    pos += length;
  }
  if (pos != block.size()) {
    return Error{"the feature-name block has bytes after its " + std::to_string(count) + " names"};
  }
  return names;
}

Result<Mdp> read_body(ByteSource& f, const Header& h) {
  LargeVector<uint64_t> offsets;
  LargeVector<StateId> next;
  LargeVector<float> phi;
  std::vector<StateId> starts;
  std::vector<char> name_block;
  if (Status s = read_section(f, offsets, h.states + 1, "row offsets"); !s) return Error{s.error()};
  if (Status s = read_section(f, next, h.edges, "next states"); !s) return Error{s.error()};
  if (Status s = read_section(f, phi, h.edges * h.features, "features"); !s) {
    return Error{s.error()};
  }
  if (Status s = read_section(f, starts, h.starts, "start states"); !s) return Error{s.error()};
  if (Status s = read_section(f, name_block, h.name_bytes, "feature names"); !s) {
    return Error{s.error()};
  }
  Result<std::vector<std::string>> names = parse_names(name_block, h.features);
  if (!names) return Error{names.error()};

  MdpBuilder builder(std::move(names).value());
  builder.set_gamma(h.gamma);
  for (StateId s : starts) builder.add_start_state(s);
  builder.adopt_arrays(std::move(offsets), std::move(next), std::move(phi));
  return builder.build();
}

Result<Mdp> read_file(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) return Error{"cannot open for reading: " + errno_message()};
  struct stat info {};
  if (fstat(fileno(f.get()), &info) != 0) return Error{"cannot read its size: " + errno_message()};
  if (!S_ISREG(info.st_mode)) return Error{"is not a regular file"};
  const auto file_bytes = static_cast<uint64_t>(info.st_size);
  Header h{};
  FileSource in(f.get());
  if (file_bytes < kHeaderBytes || !in.read(&h, sizeof(h))) return Error{short_header_message()};
  if (Status counts = check_counts(h, file_bytes); !counts) return Error{counts.error()};
  return read_body(in, h);
}

Result<Mdp> read_memory(std::string_view bytes) {
  Header h{};
  MemorySource in(bytes);
  if (!in.read(&h, sizeof(h))) return Error{short_header_message()};
  if (Status counts = check_counts(h, bytes.size()); !counts) return Error{counts.error()};
  return read_body(in, h);
}

template <typename Read>
Result<Mdp> read_guarded(const std::string& source, Read read) {
  try {
    Result<Mdp> mdp = read();
    if (!mdp) return Error{source + ": " + mdp.error()};
    return mdp;
  } catch (const std::bad_alloc&) {
    return Error{source + ": not enough memory to hold the MDP"};
  }
}

// Writes the format to `put(data, bytes) -> bool` (false on a write error).
template <typename Put>
bool write_all(const Mdp& mdp, Put put) {
  static const unsigned char kZeros[kAlign] = {};
  auto section = [&](const void* data, uint64_t bytes) {
    return put(data, bytes) && put(kZeros, padded(bytes) - bytes);
  };
  std::vector<char> names;
  for (const std::string& name : mdp.feature_names()) {
    const auto length = static_cast<uint32_t>(name.size());
    const char* bytes = reinterpret_cast<const char*>(&length);
    names.insert(names.end(), bytes, bytes + sizeof(length));
    names.insert(names.end(), name.begin(), name.end());
  }
  Header h{};
  std::memcpy(h.magic, kMagic.data(), kMagic.size());
  h.version = kVersion;
  h.byte_order = kByteOrderMark;
  h.states = static_cast<uint64_t>(mdp.num_states());
  h.edges = static_cast<uint64_t>(mdp.num_edges());
  h.features = static_cast<uint32_t>(mdp.num_features());
  h.starts = static_cast<uint32_t>(mdp.start_states().size());
  h.gamma = mdp.gamma();
  h.name_bytes = names.size();
  h.file_bytes = layout_of(h).total();
  const Layout l = layout_of(h);
  return put(&h, sizeof(h)) && section(mdp.row_offsets().data(), l.offsets) &&
         section(mdp.next_states().data(), l.next) && section(mdp.features().data(), l.phi) &&
         section(mdp.start_states().data(), l.starts) && section(names.data(), l.names);
}

}  // namespace

bool is_mdp_binary_file(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  unsigned char head[kMagic.size()] = {};
  return f && std::fread(head, 1, sizeof(head), f.get()) == sizeof(head) &&
         std::memcmp(head, kMagic.data(), kMagic.size()) == 0;
}

Result<Mdp> load_mdp_binary(const std::string& path) {
  return read_guarded(path, [&] { return read_file(path); });
}

Result<Mdp> parse_mdp_binary(std::string_view bytes, const std::string& source_name) {
  return read_guarded(source_name, [&] { return read_memory(bytes); });
}

std::string mdp_to_binary(const Mdp& mdp) {
  std::string bytes;
  write_all(mdp, [&](const void* data, uint64_t n) {
    bytes.append(static_cast<const char*>(data), n);
    return true;
  });
  return bytes;
}

Status save_mdp_binary(const Mdp& mdp, const std::string& path) {
  const std::string temp = path + ".partial";
  File f(std::fopen(temp.c_str(), "wb"));
  if (!f) return Error{path + ": cannot open for writing: " + errno_message()};
  std::string reason;  // the first failure, if any
  if (!write_all(mdp, [&](const void* data, uint64_t n) {
        return n == 0 || std::fwrite(data, 1, n, f.get()) == n;
      })) {
    reason = errno_message();
  }
  if (reason.empty() && std::fflush(f.get()) != 0) reason = errno_message();
  if (std::fclose(f.release()) != 0 && reason.empty()) reason = errno_message();
  if (reason.empty() && std::rename(temp.c_str(), path.c_str()) != 0) reason = errno_message();
  if (!reason.empty()) {
    std::remove(temp.c_str());
    return Error{path + ": cannot write: " + reason};
  }
  return {};
}

Result<Mdp> load_mdp(const std::string& path) {
  return is_mdp_binary_file(path) ? load_mdp_binary(path) : load_mdp_json(path);
}

}  // namespace styleirl
