#include "core/motion/io/bvh_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace styleirl {

namespace {

int axis_index(char c) { return c - 'X'; }

// Appends x with a fixed number of decimals, without "-0".
void append_number(std::string& out, double x, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, x);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  out += s;
}

class Writer {
 public:
  Writer(const Motion& m, const BvhWriteOptions& o) : m_(m), o_(o), children_(m.num_joints()) {
    for (int j = 1; j < m.num_joints(); ++j) children_[m.skeleton.parents[j]].push_back(j);
  }

  std::string run() {
    out_ += "HIERARCHY\n";
    joint(0, 0);
    out_ += "MOTION\nFrames: " + std::to_string(m_.num_frames) + "\nFrame Time: ";
    append_number(out_, 1.0 / m_.fps, 8);
    out_ += "\n";
    const int a0 = axis_index(o_.rotation_order[0]), a1 = axis_index(o_.rotation_order[1]),
              a2 = axis_index(o_.rotation_order[2]);
    for (int f = 0; f < m_.num_frames; ++f) {
      const std::span<const Eigen::Quaterniond> q = m_.frame_rotations(f);
      bool first = true;
      auto value = [&](double x) {
        if (!first) out_ += ' ';
        first = false;
        append_number(out_, x, o_.precision);
      };
      for (int k = 0; k < 3; ++k) value(m_.root_translations[f][k]);
      for (const int j : order_) {
        // R = R_a0(e0) R_a1(e1) R_a2(e2): Eigen's eulerAngles gives e0 in [0, pi]; fine for
        // BVH, where any angle triple that composes to R is correct.
        const Eigen::Vector3d e =
            q[j].toRotationMatrix().eulerAngles(a0, a1, a2) * (180.0 / std::numbers::pi);
        value(e[0]);
        value(e[1]);
        value(e[2]);
      }
      out_ += '\n';
    }
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<size_t>(2 * depth), ' '); }

  void offset_line(int j, int depth) {
    indent(depth + 1);
    out_ += "OFFSET";
    for (int k = 0; k < 3; ++k) {
      out_ += ' ';
      append_number(out_, m_.skeleton.offsets[j][k], o_.precision);
    }
    out_ += '\n';
  }

  void joint(int j, int depth) {
    const bool end = m_.skeleton.end_site[j] && children_[j].empty() && j > 0;
    indent(depth);
    if (end) {
      out_ += "End Site\n";
      indent(depth);
      out_ += "{\n";
      offset_line(j, depth);
      indent(depth);
      out_ += "}\n";
      return;
    }
    out_ += (j == 0 ? "ROOT " : "JOINT ") + m_.skeleton.names[j] + "\n";
    indent(depth);
    out_ += "{\n";
    offset_line(j, depth);
    indent(depth + 1);
    out_ += j == 0 ? "CHANNELS 6 Xposition Yposition Zposition" : "CHANNELS 3";
    for (const char c : o_.rotation_order) out_ += std::string(" ") + c + "rotation";
    out_ += '\n';
    order_.push_back(j);
    for (const int c : children_[j]) joint(c, depth + 1);
    indent(depth);
    out_ += "}\n";
  }

  const Motion& m_;
  const BvhWriteOptions& o_;
  std::vector<std::vector<int>> children_;
  std::vector<int> order_;  // joints with channels, in the order their values are written
  std::string out_;
};

}  // namespace

Status BvhWriteOptions::validate() const {
  std::string sorted = rotation_order;
  std::sort(sorted.begin(), sorted.end());
  if (sorted != "XYZ") return Error{"the rotation order must be X, Y and Z in some order"};
  if (precision < 1 || precision > 12) return Error{"the precision must be 1 to 12 digits"};
  return {};
}

std::string write_bvh(const Motion& motion, const BvhWriteOptions& options) {
  assert(options.validate().ok() && motion.validate().ok());
  return Writer(motion, options).run();
}

Status save_bvh(const Motion& motion, const std::string& path, const BvhWriteOptions& options) {
  if (Status s = options.validate(); !s) return s;
  if (Status s = motion.validate(); !s) return s;
  std::ofstream out(path, std::ios::binary);
  if (!out) return Error{path + ": cannot write the file"};
  out << write_bvh(motion, options);
  out.close();
  if (!out) return Error{path + ": writing failed"};
  return {};
}

}  // namespace styleirl
