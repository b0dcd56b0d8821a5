#include "app/cli/stick_figure_png.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/motion/base/forward_kinematics.h"
#include "core/motion/base/joint_roles.h"
#include "core/motion/base/root_motion.h"

namespace styleirl::cli {

namespace {

constexpr int kCell = 160;              // pixels per pose, each view
constexpr double kPixelsPerMetre = 80;  // 2 m of body in a cell

using Colour = std::array<unsigned char, 3>;

void line(Image& im, double x0, double y0, double x1, double y1, Colour c) {
  const int n = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const int x = static_cast<int>(std::lround(x0 + s * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + s * (y1 - y0)));
    for (int dy = 0; dy < 2; ++dy) {
      const int yy = y + dy;
      if (x < 0 || x >= im.width || yy < 0 || yy >= im.height) continue;
      std::copy(c.begin(), c.end(), im.rgb.begin() + 3 * (static_cast<size_t>(yy) * im.width + x));
    }
  }
}

// Which side a joint is on: 1 left, -1 right, 0 centre (from its name's words).
int side_of(const std::string& name) {
  for (const std::string& w : name_words(name)) {
    if (w == "left" || w == "l") return 1;
    if (w == "right" || w == "r") return -1;
  }
  return 0;
}

uint32_t crc32(const unsigned char* p, size_t n, uint32_t crc = 0xffffffffu) {
  for (size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc;
}

void put32(std::string& s, uint32_t v) {
  for (int k = 3; k >= 0; --k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, crc32(reinterpret_cast<const unsigned char*>(body.data()), body.size()) ^ 0xffffffffu);
}

}  // namespace

Image sketch_motion(const Motion& m, int first, int step, int count) {
  const std::vector<Eigen::Vector3d> p = world_positions(m);
  const size_t J = static_cast<size_t>(m.num_joints());
  std::vector<int> frames;
  for (int f = std::max(0, first); f < m.num_frames && static_cast<int>(frames.size()) < count;
       f += std::max(1, step)) {
    frames.push_back(f);
  }
  Image im;
  im.width = kCell * std::max<int>(1, static_cast<int>(frames.size()));
  im.height = 2 * kCell;
  im.rgb.assign(static_cast<size_t>(im.width) * im.height * 3, 255);
  const RootMotion motion_root = extract_root_motion(m, find_joint_roles(m.skeleton));
  for (size_t i = 0; i < frames.size(); ++i) {
    const int f = frames[i];
    const double th = motion_root.raw_heading[f];
    const Eigen::Vector3d fwd(std::sin(th), 0, std::cos(th)), left(std::cos(th), 0, -std::sin(th));
    const Eigen::Vector3d root = p[f * J];
    for (int view = 0; view < 2; ++view) {
      const double left_edge = kCell * static_cast<double>(i);
      const double cx = left_edge + 0.5 * kCell, floor_y = kCell * (view + 1) - 8;
      line(im, left_edge + 4, floor_y, left_edge + kCell - 4, floor_y, {170, 170, 170});
      auto project = [&](const Eigen::Vector3d& q, double& x, double& y) {
        const Eigen::Vector3d d = q - root;
        // Side view: forward to the right. Front view: the character's left on the right.
        x = cx + kPixelsPerMetre * (view == 0 ? d.dot(fwd) : d.dot(left));
        y = floor_y - kPixelsPerMetre * q.y();
      };
      for (size_t j = 1; j < J; ++j) {
        double x0, y0, x1, y1;
        project(p[f * J + m.skeleton.parents[j]], x0, y0);
        project(p[f * J + j], x1, y1);
        const int s = side_of(m.skeleton.names[j]);
        line(im, x0, y0, x1, y1,
             s > 0   ? Colour{210, 30, 30}
             : s < 0 ? Colour{30, 60, 210}
                     : Colour{20, 20, 20});
      }
    }
  }
  return im;
}

Status write_png(const Image& im, const std::string& path) {
  std::string raw;  // filter byte 0 then the row
  for (int y = 0; y < im.height; ++y) {
    raw.push_back(0);
    raw.append(reinterpret_cast<const char*>(im.rgb.data()) + static_cast<size_t>(y) * im.width * 3,
               static_cast<size_t>(im.width) * 3);
  }
  std::string z = "\x78\x01";  // zlib header, stored blocks follow
  for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - at);
    z.push_back(at + n >= raw.size() ? 1 : 0);
    z.push_back(static_cast<char>(n & 0xff));
    z.push_back(static_cast<char>(n >> 8));
    z.push_back(static_cast<char>(~n & 0xff));
    z.push_back(static_cast<char>((~n >> 8) & 0xff));
    z.append(raw, at, n);
    if (raw.empty()) break;
  }
  uint32_t a = 1, b = 0;  // Adler-32
  for (const char c : raw) {
    a = (a + static_cast<unsigned char>(c)) % 65521;
    b = (b + a) % 65521;
  }
  put32(z, (b << 16) | a);
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  put32(header, static_cast<uint32_t>(im.width));
  put32(header, static_cast<uint32_t>(im.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB
  chunk(png, "IHDR", header);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", "");
  std::ofstream out(path, std::ios::binary);
  out.write(png.data(), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) return Error{path + ": cannot write the image"};
  return {};
}

}  // namespace styleirl::cli
