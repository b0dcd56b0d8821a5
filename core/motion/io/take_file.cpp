#include "core/motion/io/take_file.h"

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/motion/io/motion_import.h"

namespace styleirl {

namespace {

static_assert(std::endian::native == std::endian::little, "the take file is little-endian");

constexpr char kMagic[8] = {'\x89', 'S', 'I', 'R', 'L', 'T', 'K', '1'};
constexpr uint32_t kVersion = 1;

class Writer {
 public:
  template <typename T>
  void put(T x) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&x), sizeof x);
  }
  void put_string(const std::string& s) {
    put(static_cast<uint32_t>(s.size()));
    out_ += s;
  }
  void put_quaternion(const Eigen::Quaterniond& q) {
    for (const double x : {q.w(), q.x(), q.y(), q.z()}) put(x);
  }
  void put_vector(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) put(v[k]);
  }
  std::string take() { return std::move(out_); }
  void raw(const char* p, size_t n) { out_.append(p, n); }

 private:
  std::string out_;
};

// Reads values in order; the first shortfall sets an error naming what was being read.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& where) : bytes_(bytes), where_(where) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  size_t left() const { return bytes_.size() - at_; }
  size_t at() const { return at_; }

  void fail(const std::string& message) {
    if (error_.empty()) error_ = where_ + ": " + message;
  }
  bool need(size_t n, const char* what) {
    if (failed()) return false;
    if (n > left()) {
      fail(std::string("the take file ends early, at byte ") + std::to_string(bytes_.size()) +
           ", reading " + what);
      return false;
    }
    return true;
  }
  template <typename T>
  T get(const char* what) {
    T x{};
    if (need(sizeof x, what)) {
      std::memcpy(&x, bytes_.data() + at_, sizeof x);
      at_ += sizeof x;
    }
    return x;
  }
  std::string get_string(const char* what) {
    const uint32_t n = get<uint32_t>(what);
    if (!need(n, what)) return {};
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  Eigen::Quaterniond get_quaternion(const char* what) {
    const double w = get<double>(what), x = get<double>(what), y = get<double>(what),
                 z = get<double>(what);
    return Eigen::Quaterniond(w, x, y, z);
  }
  Eigen::Vector3d get_vector(const char* what) {
    const double x = get<double>(what), y = get<double>(what), z = get<double>(what);
    return {x, y, z};
  }

 private:
  std::string_view bytes_;
  const std::string& where_;
  size_t at_ = 0;
  std::string error_;
};

void write_report(Writer& w, const NormalizeReport& r) {
  w.put(static_cast<uint8_t>(r.units));
  w.put(static_cast<uint8_t>(r.units_detected));
  w.put(r.metres_per_unit);
  w.put(r.size_m);
  w.put_string(r.up);
  w.put(static_cast<uint8_t>(r.root_offset_added));
  w.put(static_cast<int32_t>(r.dropped_leading_frames));
  w.put(r.facing_turn_rad);
  w.put(r.floor_shift_m);
}

void read_report(Reader& r, NormalizeReport& out) {
  const uint8_t units = r.get<uint8_t>("the report");
  if (units > static_cast<uint8_t>(LengthUnit::kInches)) r.fail("the report's unit is unknown");
  out.units = static_cast<LengthUnit>(units);
  out.units_detected = r.get<uint8_t>("the report") != 0;
  out.metres_per_unit = r.get<double>("the report");
  out.size_m = r.get<double>("the report");
  out.up = r.get_string("the report");
  out.root_offset_added = r.get<uint8_t>("the report") != 0;
  out.dropped_leading_frames = r.get<int32_t>("the report");
  out.facing_turn_rad = r.get<double>("the report");
  out.floor_shift_m = r.get<double>("the report");
}

// Joint records: at least 4 + 4 + 56 + 1 bytes each, so J is checked against the bytes left.
void read_skeleton(Reader& r, Skeleton& s) {
  const uint32_t joints = r.get<uint32_t>("the joint count");
  if (joints == 0 || joints > r.left() / 65) {
    r.fail("the take file's joint count " + std::to_string(joints) + " does not fit its size");
    return;
  }
  for (uint32_t j = 0; j < joints && !r.failed(); ++j) {
    std::string name = r.get_string("a joint name");
    const int32_t parent = r.get<int32_t>("a joint's parent");
    const Eigen::Vector3d offset = r.get_vector("a joint's offset");
    const Eigen::Quaterniond rest = r.get_quaternion("a joint's rest rotation");
    const bool end = r.get<uint8_t>("a joint's end-site flag") != 0;
    if (r.failed()) return;
    s.names.push_back(std::move(name));
    s.parents.push_back(parent);
    s.offsets.push_back(offset);
    s.rest_rotations.push_back(rest);
    s.end_site.push_back(end ? 1 : 0);
  }
}

void read_frames(Reader& r, Motion& m) {
  m.fps = r.get<double>("the frame rate");
  const uint32_t frames = r.get<uint32_t>("the frame count");
  m.metres_per_unit = r.get<double>("the unit");
  m.root_offset_ambiguous = r.get<uint8_t>("the root-offset flag") != 0;
  if (r.failed()) return;
  const uint64_t joints = static_cast<uint64_t>(m.num_joints());
  if (static_cast<int64_t>(frames * joints) > kMaxJointFrames ||
      frames * (joints * 32 + 24) > r.left()) {
    r.fail("the take file's " + std::to_string(frames) + " frames of " + std::to_string(joints) +
           " joints do not fit its size");
    return;
  }
  m.num_frames = static_cast<int>(frames);
  m.rotations.reserve(frames * joints);
  for (uint64_t k = 0; k < frames * joints; ++k) m.rotations.push_back(r.get_quaternion("frames"));
  m.root_translations.reserve(frames);
  for (uint32_t f = 0; f < frames; ++f) m.root_translations.push_back(r.get_vector("frames"));
  const uint32_t warnings = r.get<uint32_t>("the warning count");
  if (warnings > r.left() / 4) {
    r.fail("the take file's warning count " + std::to_string(warnings) + " does not fit its size");
    return;
  }
  for (uint32_t w = 0; w < warnings && !r.failed(); ++w) {
    m.warnings.push_back(r.get_string("a warning"));
  }
}

}  // namespace

std::string write_take(const Motion& m, const NormalizeReport& report) {
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.put(kVersion);
  w.put_string(m.source);
  w.put(static_cast<uint32_t>(m.num_joints()));
  for (int j = 0; j < m.num_joints(); ++j) {
    w.put_string(m.skeleton.names[j]);
    w.put(static_cast<int32_t>(m.skeleton.parents[j]));
    w.put_vector(m.skeleton.offsets[j]);
    w.put_quaternion(m.skeleton.rest_rotations[j]);
    w.put(static_cast<uint8_t>(m.skeleton.end_site[j] ? 1 : 0));
  }
  w.put(m.fps);
  w.put(static_cast<uint32_t>(m.num_frames));
  w.put(m.metres_per_unit);
  w.put(static_cast<uint8_t>(m.root_offset_ambiguous));
  for (const Eigen::Quaterniond& q : m.rotations) w.put_quaternion(q);
  for (const Eigen::Vector3d& t : m.root_translations) w.put_vector(t);
  w.put(static_cast<uint32_t>(m.warnings.size()));
  for (const std::string& s : m.warnings) w.put_string(s);
  write_report(w, report);
  return w.take();
}

Result<TakeFile> read_take(std::string_view bytes, const std::string& where) {
  if (bytes.size() < sizeof kMagic + 4 ||
      bytes.substr(0, sizeof kMagic) != std::string_view(kMagic, sizeof kMagic)) {
    return Error{where + ": not a take file (styleirl-take/1)"};
  }
  Reader r(bytes.substr(sizeof kMagic), where);
  const uint32_t version = r.get<uint32_t>("the version");
  if (version != kVersion) {
    return Error{where + ": take file version " + std::to_string(version) +
                 " is not supported (this program reads version 1)"};
  }
  TakeFile t;
  t.motion.source = r.get_string("the source");
  read_skeleton(r, t.motion.skeleton);
  read_frames(r, t.motion);
  read_report(r, t.report);
  if (!r.failed() && r.left() != 0) {
    r.fail(std::to_string(r.left()) + " bytes follow the end of the take");
  }
  if (r.failed()) return Error{r.error()};
  if (Status s = t.motion.validate(); !s) return Error{where + ": " + s.error()};
  return t;
}

Status save_take(const Motion& motion, const NormalizeReport& report, const std::string& path) {
  const std::string bytes = write_take(motion, report);
  const std::string temp = path + ".partial";
  std::string reason;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) reason = std::strerror(errno);
    if (reason.empty()) out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (reason.empty()) out.flush();
    if (reason.empty() && !out) reason = std::strerror(errno ? errno : EIO);
  }
  if (reason.empty() && std::rename(temp.c_str(), path.c_str()) != 0) {
    reason = std::strerror(errno);
  }
  if (!reason.empty()) {
    std::remove(temp.c_str());
    return Error{path + ": cannot write the take: " + reason};
  }
  return {};
}

Result<TakeFile> load_take(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the file"};
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return Error{path + ": reading the file failed"};
  return read_take(bytes.str(), path);
}

}  // namespace styleirl
