#include "render/obj_mesh.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_obj_loader.h>

#include "io/text_file.h"
#include "util/error.h"
#include "util/angle.h"
#include "util/number_text.h"

namespace nefbm {

namespace {

// Rotation by degrees about x, then y, then z (Transform's order).
Vec3 rotate(const Vec3& p, const Vec3& deg) {
  Vec3 q = p;
  const SinCos x = sincos_deg(deg.x), y = sincos_deg(deg.y), z = sincos_deg(deg.z);
  q = {q.x, x.cos * q.y - x.sin * q.z, x.sin * q.y + x.cos * q.z};
  q = {y.cos * q.x + y.sin * q.z, q.y, -y.sin * q.x + y.cos * q.z};
  q = {z.cos * q.x - z.sin * q.y, z.sin * q.x + z.cos * q.y, q.z};
  return q;
}

// The numbers and indices of an OBJ's v, vt, vn and f lines, checked as
// written: tinyobjloader reads a malformed number ("nan", "abc", a missing
// coordinate) as 0 and wraps an index past 2^31, and names no line. Throws
// an InputError at the line and column, with the keyword as the field.
class ObjTextCheck {
 public:
  ObjTextCheck(const std::string& file, const std::string& text) : file_(file), text_(text) {}

  void run() {
    // Positive indices may refer forward (tinyobjloader resolves them after
    // reading), so faces are checked against the totals: the first pass
    // checks the numbers and counts them, the second the faces.
    for (int pass = 0; pass < 2; ++pass) {
      counted_ = {0, 0, 0};
      for_each_line([&](std::string_view key, const std::vector<Token>& args) { check(key, args, pass == 1); });
      if (pass == 0) totals_ = counted_;
    }
  }

 private:
  struct Token {
    std::string_view text;
    int column;
  };
  enum Kind { kV, kVt, kVn };

  template <class F>
  void for_each_line(F f) {
    line_ = 0;
    for (size_t start = 0; start < text_.size();) {
      const size_t end = std::min(text_.find('\n', start), text_.size());
      std::string_view l(text_.data() + start, end - start);
      start = end + 1;
      ++line_;
      // A comment is a line of its own (tinyobjloader refuses a '#' after a face).
      const size_t first = l.find_first_not_of(" \t\r");
      if (first == std::string_view::npos || l[first] == '#') continue;
      tokens_.clear();
      std::vector<Token>& tokens = tokens_;
      for (size_t i = 0; i < l.size();) {
        const size_t b = l.find_first_not_of(" \t\r", i);
        if (b == std::string_view::npos) break;
        const size_t e = std::min(l.find_first_of(" \t\r", b), l.size());
        tokens.push_back({l.substr(b, e - b), static_cast<int>(b) + 1});
        i = e;
      }
      if (tokens.empty()) continue;
      const std::string_view key = tokens.front().text;
      column_ = tokens.front().column;
      tokens.erase(tokens.begin());
      f(key, tokens);
    }
  }

  [[noreturn]] void fail(std::string_view key, int column, const std::string& why) const {
    throw InputError({file_, line_, column}, std::string(key), why);
  }

  void numbers(std::string_view key, const std::vector<Token>& args, size_t lo, size_t hi) const {
    if (args.size() < lo || args.size() > hi)
      fail(key, column_, "expected " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
                             " numbers, got " + std::to_string(args.size()));
    for (const Token& t : args) {
      const std::optional<double> v = parse_number(t.text);
      if (!v) fail(key, t.column, "expected a number, got '" + excerpt(std::string(t.text)) + "'");
      if (!std::isfinite(*v))
        fail(key, t.column, "must be a finite number within double range, got '" + excerpt(std::string(t.text)) + "'");
    }
  }

  // One index of a face corner: 1..total, or -1..-count as counted so far
  // (relative to the end).
  void index(std::string_view key, std::string_view text, int column, Kind kind) const {
    static const char* const kNames[] = {"vertex", "texture coordinate", "normal"};
    static const char* const kPlural[] = {"vertices", "texture coordinates", "normals"};
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc::invalid_argument || ptr != text.data() + text.size() || text.empty())
      fail(key, column, std::string("expected a ") + kNames[kind] + " index, got '" + excerpt(std::string(text)) + "'");
    const long long total = totals_[kind], so_far = counted_[kind];
    if (ec == std::errc::result_out_of_range || v == 0 || v > total || v < -so_far)
      fail(key, column,
           std::string(kNames[kind]) + " " + std::string(text) + " does not exist: the file has " + std::to_string(total) + " " +
               kPlural[kind] +
               (v < 0 ? " (" + std::to_string(so_far) + " above this line)" : std::string()));
  }

  void check(std::string_view key, const std::vector<Token>& args, bool faces) {
    if (key == "v") {
      if (!faces) numbers(key, args, 3, 7);  // x y z [w], or x y z r g b [a] as some writers add colours
      ++counted_[kV];
    } else if (key == "vt") {
      if (!faces) numbers(key, args, 1, 3);
      ++counted_[kVt];
    } else if (key == "vn") {
      if (!faces) numbers(key, args, 3, 3);
      ++counted_[kVn];
    } else if (key == "f" && faces) {
      if (args.size() < 3) fail(key, column_, "a face needs at least 3 corners, got " + std::to_string(args.size()));
      for (const Token& t : args) {
        // v, v/vt, v//vn or v/vt/vn
        const size_t s1 = t.text.find('/');
        const size_t s2 = s1 == std::string_view::npos ? s1 : t.text.find('/', s1 + 1);
        index(key, t.text.substr(0, s1), t.column, kV);
        if (s1 == std::string_view::npos) continue;
        const std::string_view vt = t.text.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
        if (!vt.empty() || s2 == std::string_view::npos) index(key, vt, t.column + static_cast<int>(s1) + 1, kVt);
        if (s2 != std::string_view::npos) index(key, t.text.substr(s2 + 1), t.column + static_cast<int>(s2) + 1, kVn);
      }
    }
  }

  const std::string& file_;
  const std::string& text_;
  int line_ = 0, column_ = 0;
  std::array<long long, 3> counted_{}, totals_{};
  std::vector<Token> tokens_;  // the current line's, reused from line to line
};

}  // namespace

ObjMesh load_obj_mesh(const MeshObject& m) {
  const auto fail = [&](const std::string& why) { throw InputError({m.file, 0, 0}, "file", why); };
  const std::string text = read_text_file(m.file, kMaxDataFileBytes);
  ObjTextCheck(m.file, text).run();
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  if (!reader.ParseFromString(text, "", config)) {
    std::string why = reader.Error();
    why.erase(why.find_last_not_of(" \n") + 1);
    fail("cannot read the OBJ mesh: " + why);
  }
  const auto& attrib = reader.GetAttrib();
  const Vec3& scale = m.transform.scale;
  ObjMesh out;
  for (size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
    Vec3 p{attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]};
    p = {p.x * scale.x, p.y * scale.y, p.z * scale.z};
    out.vertices.push_back(rotate(p, m.transform.rotate_deg) + m.transform.translate);
    const Vec3& q = out.vertices.back();
    if (!(std::fabs(q.x) <= kMaxSceneCoordinate && std::fabs(q.y) <= kMaxSceneCoordinate &&
          std::fabs(q.z) <= kMaxSceneCoordinate))
      fail("vertex " + std::to_string(i / 3 + 1) + " lies beyond +-" + shortest_text(kMaxSceneCoordinate) +
           " scene units once transformed (rays are traced in single precision)");
  }
  const size_t normals = attrib.normals.size() / 3;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& shape : reader.GetShapes())
    for (const auto& ix : shape.mesh.indices) {
      // ObjTextCheck has checked every index against what the file holds.
      if (ix.vertex_index < 0 || static_cast<size_t>(ix.vertex_index) >= out.vertices.size() ||
          (ix.normal_index >= 0 && static_cast<size_t>(ix.normal_index) >= normals))
        throw std::logic_error(m.file + ": tinyobjloader gave an index outside the file's vertices or normals");
      out.indices.push_back(static_cast<uint32_t>(ix.vertex_index));
      Vec3 n{nan, nan, nan};
      if (ix.normal_index >= 0) {
        const float* a = &attrib.normals[3 * static_cast<size_t>(ix.normal_index)];
        const Vec3 moved = rotate({a[0] / scale.x, a[1] / scale.y, a[2] / scale.z}, m.transform.rotate_deg);
        const double l = length(moved);
        if (l > 0.0 && std::isfinite(l)) n = (1.0 / l) * moved;  // a zero vn counts as none
      }
      out.normals.push_back(n);
    }
  if (out.indices.empty()) fail("OBJ mesh has no faces");
  return out;
}

}  // namespace nefbm
