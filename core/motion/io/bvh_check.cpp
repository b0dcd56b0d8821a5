#include "core/motion/io/bvh_check.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/motion/io/motion_import.h"

namespace styleirl {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Parses a whole token as a double (an optional leading '+' allowed, as most writers and
// Assimp accept it). Returns false if it is not a number.
bool parse_double(std::string_view s, double& x) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && end == s.data() + s.size();
}

// Reads the hierarchy token by token, tracking line numbers.
class Reader {
 public:
  Reader(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // The next whitespace-separated token, or empty at the end of the text.
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    token_line_ = line_;
    return text_.substr(start, pos_ - start);
  }

  Error error(const std::string& what) const {
    return Error{name_ + ": line " + std::to_string(token_line_) + ": " + what};
  }
  static std::string quoted(std::string_view t) {
    if (t.empty()) return "the end of the file";
    std::string s(t.substr(0, 40));
    for (char& c : s) {
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    }
    return "'" + s + (t.size() > 40 ? "...'" : "'");
  }

  Status expect(std::string_view word, const std::string& context) {
    const std::string_view t = next();
    if (t != word) {
      return error("expected '" + std::string(word) + "' " + context + ", got " + quoted(t));
    }
    return {};
  }

  Result<double> number(const std::string& what) {
    const std::string_view t = next();
    double x = 0;
    if (!parse_double(t, x)) return error(what + " is not a number: " + quoted(t));
    if (!std::isfinite(x)) return error(what + " is not finite: " + quoted(t));
    return x;
  }

  size_t pos() const { return pos_; }
  int line() const { return line_; }
  // Moves to the start of the next line.
  void skip_rest_of_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

 private:
  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

class HierarchyParser {
 public:
  HierarchyParser(Reader& r, BvhSummary& s) : r_(r), s_(s) {}

  // Reads "NAME { OFFSET x y z CHANNELS n ... children }" after ROOT or JOINT.
  Status joint(bool is_root, int depth) {
    if (depth > kBvhMaxDepth) {
      return r_.error("the hierarchy nests deeper than " + std::to_string(kBvhMaxDepth) +
                      " joints");
    }
    const std::string_view name = r_.next();
    if (name.empty() || name == "{" || name == "}") {
      return r_.error(std::string(is_root ? "ROOT" : "JOINT") + " has no name");
    }
    if (name.find_first_of("{}") != std::string_view::npos) {
      // Assimp splits braces off a word, so such a name derails its reader.
      return r_.error("the joint name " + Reader::quoted(name) + " contains a brace");
    }
    const std::string joint_name(name);
    if (!names_.insert(joint_name).second) {
      return r_.error("the joint name " + Reader::quoted(name) + " is used twice");
    }
    if (static_cast<int>(s_.joint_names.size()) >= kBvhMaxJoints) {
      return r_.error("more than " + std::to_string(kBvhMaxJoints) + " joints");
    }
    s_.joint_names.push_back(joint_name);
    const std::string where = "in joint " + Reader::quoted(name);
    if (Status st = r_.expect("{", "after the joint name " + Reader::quoted(name)); !st) return st;
    if (Status st = r_.expect("OFFSET", where); !st) return st;
    Eigen::Vector3d offset;
    for (int k = 0; k < 3; ++k) {
      Result<double> x = r_.number("OFFSET value " + std::to_string(k + 1) + " " + where);
      if (!x) return Error{x.error()};
      offset[k] = *x;
    }
    if (is_root) s_.root_offset = offset;
    if (Status st = channels(is_root, where); !st) return st;
    while (true) {
      const std::string_view t = r_.next();
      if (t == "}") return {};
      if (t == "JOINT") {
        if (Status st = joint(false, depth + 1); !st) return st;
      } else if (t == "End") {
        if (Status st = end_site(where); !st) return st;
      } else {
        return r_.error("expected JOINT, End Site or '}' " + where + ", got " + Reader::quoted(t));
      }
    }
  }

 private:
  Status channels(bool is_root, const std::string& where) {
    if (Status st = r_.expect("CHANNELS", where); !st) return st;
    const std::string_view t = r_.next();
    int n = -1;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (ec != std::errc() || end != t.data() + t.size() || n < 0 || n > 6) {
      return r_.error("the channel count " + where + " must be 0 to 6, got " + Reader::quoted(t));
    }
    static const std::set<std::string_view> kValid = {"Xposition", "Yposition", "Zposition",
                                                      "Xrotation", "Yrotation", "Zrotation"};
    std::set<std::string_view> seen;
    for (int k = 0; k < n; ++k) {
      const std::string_view c = r_.next();
      if (!kValid.count(c)) {
        return r_.error("channel " + std::to_string(k + 1) + " of " + std::to_string(n) + " " +
                        where + " is " + Reader::quoted(c) +
                        " (expected X/Y/Z followed by position or rotation)");
      }
      if (!seen.insert(c).second)
        return r_.error("channel " + std::string(c) + " repeats " + where);
      if (is_root && c.substr(1) == "position") s_.root_has_position_channels = true;
    }
    s_.num_channels += n;
    return {};
  }

  Status end_site(const std::string& where) {
    if (Status st = r_.expect("Site", "after 'End' " + where); !st) return st;
    if (Status st = r_.expect("{", "after End Site " + where); !st) return st;
    if (Status st = r_.expect("OFFSET", "in the End Site " + where); !st) return st;
    for (int k = 0; k < 3; ++k) {
      Result<double> x = r_.number("End Site OFFSET value " + std::to_string(k + 1) + " " + where);
      if (!x) return Error{x.error()};
    }
    if (Status st = r_.expect("}", "closing the End Site " + where); !st) return st;
    ++s_.num_end_sites;
    return {};
  }

  Reader& r_;
  BvhSummary& s_;
  std::set<std::string> names_;
};

// Counts the values on one line of frame data, checking each; stops at the first bad one.
struct RowCheck {
  int values = 0;
  std::string_view bad;  // the first token that is not a finite number
  bool bad_is_nan = false;
};

RowCheck check_row(std::string_view line) {
  RowCheck row;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (start == i) break;
    const std::string_view t = line.substr(start, i - start);
    double x = 0;
    if (!parse_double(t, x) || !std::isfinite(x)) {
      row.bad = t;
      row.bad_is_nan = parse_double(t, x);
      return row;
    }
    ++row.values;
  }
  return row;
}

bool blank(std::string_view line) {
  for (const char c : line) {
    if (!is_space(c)) return false;
  }
  return true;
}

}  // namespace

Result<BvhSummary> check_bvh_text(std::string_view text, const std::string& name) {
  BvhSummary s;
  Reader r(text, name);
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    return Error{name + ": starts with a UTF-8 byte-order mark, which Assimp's BVH reader rejects"};
  }
  if (Status st = r.expect("HIERARCHY", "at the start of a BVH file"); !st)
    return Error{st.error()};
  if (Status st = r.expect("ROOT", "after HIERARCHY"); !st) return Error{st.error()};
  HierarchyParser hierarchy(r, s);
  if (Status st = hierarchy.joint(true, 0); !st) return Error{st.error()};
  {
    const std::string_view t = r.next();
    if (t == "ROOT") return r.error("a second ROOT: only one skeleton per file is supported");
    if (t != "MOTION") {
      return r.error("expected MOTION after the hierarchy, got " + Reader::quoted(t));
    }
  }
  if (s.num_channels == 0) return r.error("the hierarchy declares no channels");
  if (Status st = r.expect("Frames:", "after MOTION"); !st) return Error{st.error()};
  {
    const std::string_view t = r.next();
    long long frames = -1;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), frames);
    if (ec != std::errc() || end != t.data() + t.size() || frames < 0) {
      return r.error("the frame count must be a whole number, got " + Reader::quoted(t));
    }
    if (frames == 0) return r.error("declares 0 frames: there is no motion to import");
    if (frames > 10'000'000)
      return r.error("declares an implausible " + std::string(t) + " frames");
    s.declared_frames = static_cast<int>(frames);
    const int64_t joints = static_cast<int64_t>(s.joint_names.size()) + s.num_end_sites;
    if (frames * joints > kMaxJointFrames) {
      return r.error("declares " + std::string(t) + " frames of " + std::to_string(joints) +
                     " joints (end sites included), more than the " +
                     std::to_string(kMaxJointFrames) +
                     " joint-frames (joints x frames) an import may hold");
    }
  }
  if (Status st = r.expect("Frame", "after the frame count"); !st) return Error{st.error()};
  if (Status st = r.expect("Time:", "after 'Frame'"); !st) return Error{st.error()};
  {
    Result<double> t = r.number("the Frame Time");
    if (!t) return Error{t.error()};
    if (!(*t >= kBvhMinFrameTime) || *t > 10) {
      char shown[32];
      std::snprintf(shown, sizeof shown, "%g", *t);
      return r.error("the Frame Time must be from 0.0001 to 10 seconds, got " + std::string(shown));
    }
    s.frame_time = *t;
  }
  r.skip_rest_of_line();

  // Frame rows, one per line.
  const std::string msg_prefix = name + ": ";
  size_t pos = r.pos();
  int line_no = r.line();
  int extra_rows = 0;
  while (pos < text.size()) {
    ++pos;  // past '\n'
    ++line_no;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end;
    if (blank(line)) continue;
    if (s.data_rows >= s.declared_frames) {
      ++extra_rows;
      continue;
    }
    const std::string where =
        "line " + std::to_string(line_no) + " (frame " + std::to_string(s.data_rows) + ")";
    const RowCheck row = check_row(line);
    if (!row.bad.empty()) {
      return Error{msg_prefix + where + ": value " + std::to_string(row.values + 1) + " is " +
                   (row.bad_is_nan ? "not finite: " : "not a number: ") + Reader::quoted(row.bad)};
    }
    if (row.values != s.num_channels) {
      const bool last = end >= text.size() || blank(text.substr(end));
      if (last && row.values < s.num_channels) {
        return Error{msg_prefix + "truncated: " + where + " has only " +
                     std::to_string(row.values) + " of " + std::to_string(s.num_channels) +
                     " values and the file ends there"};
      }
      return Error{msg_prefix + where + " has " + std::to_string(row.values) +
                   " values, but the hierarchy declares " + std::to_string(s.num_channels) +
                   " channels"};
    }
    ++s.data_rows;
  }
  if (s.data_rows < s.declared_frames) {
    return Error{msg_prefix + "truncated: the header declares " +
                 std::to_string(s.declared_frames) + " frames but the file holds only " +
                 std::to_string(s.data_rows)};
  }
  if (extra_rows > 0) {
    s.warnings.push_back(msg_prefix + "the header declares " + std::to_string(s.declared_frames) +
                         " frames but " + std::to_string(s.declared_frames + extra_rows) +
                         " rows follow; the last " + std::to_string(extra_rows) +
                         (extra_rows == 1 ? " row is" : " rows are") + " ignored (as Assimp does)");
  }
  return s;
}

}  // namespace styleirl
