#include "io/teapot_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/error.hpp"
#include "nurbs/surface.hpp"

namespace silimp {

namespace {

// The file's non-blank lines with their 1-based line numbers.
struct Line {
  int number;
  std::string text;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

class Parser {
 public:
  Parser(std::string path, std::vector<Line> lines) : path_(std::move(path)), lines_(std::move(lines)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(path_ + ": line " + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void failAtEnd(const std::string& what) const {
    throw InputError(path_ + ": " + what + " (file ends at line " +
                     std::to_string(lines_.empty() ? 0 : lines_.back().number) + ")");
  }

  bool done() const { return next_ >= lines_.size(); }
  const Line& take(const std::string& expected) {
    if (done()) failAtEnd("missing " + expected);
    return lines_[next_++];
  }

  // Comma-separated fields of a line, each trimmed.
  std::vector<std::string> fields(const Line& l) const {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream in(l.text);
    while (std::getline(in, cur, ',')) out.push_back(trim(cur));
    if (!l.text.empty() && l.text.back() == ',') out.emplace_back();
    return out;
  }

  long long integer(const Line& l, const std::string& field, const std::string& what) const {
    long long v = 0;
    const char* end = field.data() + field.size();
    const auto r = std::from_chars(field.data(), end, v);
    if (field.empty() || r.ec != std::errc() || r.ptr != end) fail(l.number, what + ": '" + field + "' is not an integer");
    return v;
  }

  double real(const Line& l, const std::string& field, const std::string& what) const {
    double v = 0;
    const char* end = field.data() + field.size();
    const auto r = std::from_chars(field.data(), end, v);
    if (field.empty() || r.ec != std::errc() || r.ptr != end) fail(l.number, what + ": '" + field + "' is not a number");
    if (!std::isfinite(v)) fail(l.number, what + ": '" + field + "' is not finite");
    return v;
  }

  long long count(const std::string& what) {
    const Line& l = take(what);
    const std::vector<std::string> f = fields(l);
    if (f.size() != 1) fail(l.number, "expected the " + what + " alone on the line");
    const long long n = integer(l, f[0], what);
    if (n <= 0) fail(l.number, what + " must be positive, got " + std::to_string(n));
    return n;
  }

 private:
  std::string path_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;
};

std::vector<Line> readLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::vector<Line> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    text = trim(text);
    if (!text.empty()) lines.push_back({number, text});
  }
  if (lines.empty()) throw InputError(path + ": empty file");
  return lines;
}

// ---------------------------------------------------------------------------
// Orientation. A patch's boundary, counter-clockwise in (u, v): v = 0 with u
// rising, u = 1, v = 1 with u falling, u = 0. Each side is a Bézier curve
// fixed by 4 control points, so two patches share a side exactly when they
// share those points.

using Net = std::array<Vec3, 16>;  // net[4 i + j] = pole(i, j)

std::array<std::array<int, 4>, 4> sides() {
  return {{{0, 4, 8, 12}, {12, 13, 14, 15}, {15, 11, 7, 3}, {3, 2, 1, 0}}};
}

using SideKey = std::array<double, 12>;

SideKey keyOf(const Net& net, const std::array<int, 4>& side, bool reversedOrder) {
  SideKey k;
  for (int a = 0; a < 4; ++a) {
    const Vec3& p = net[side[reversedOrder ? 3 - a : a]];
    for (int c = 0; c < 3; ++c) k[3 * a + c] = p[c];
  }
  return k;
}

// Integral over [0,1]^2 of (S - c) . (S_u x S_v) / 3: the signed volume the
// patch encloses with c. The integrand has degree 8 in u and in v, so 5-point
// Gauss-Legendre is exact.
double signedVolume(const NurbsSurface& s, const Vec3& c) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  double sum = 0.0;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      const SurfaceDerivs d = s.derivs(0.5 * (x[a] + 1.0), 0.5 * (x[b] + 1.0), 1);
      sum += 0.25 * w[a] * w[b] * (d.p - c).dot(d.su.cross(d.sv));
    }
  return sum / 3.0;
}

// Consistent orientation across shared sides (breadth first), then per
// connected group the sign that makes its signed volume about its centre
// positive. For a closed group that is the enclosed volume; for an open tube
// (spout, handle) it is r times the area whatever the centre, since the
// normals around each cross-section cancel.
std::vector<bool> orientPatches(const std::vector<Net>& nets, const std::vector<NurbsSurface>& surfaces) {
  const int n = static_cast<int>(nets.size());
  // Side (as its points in canonical order) -> (patch, runs in canonical order).
  std::map<SideKey, std::vector<std::pair<int, bool>>> shared;
  for (int p = 0; p < n; ++p)
    for (const auto& side : sides()) {
      const SideKey fwd = keyOf(nets[p], side, false), bwd = keyOf(nets[p], side, true);
      const Net& net = nets[p];
      if (net[side[0]] == net[side[1]] && net[side[1]] == net[side[2]] && net[side[2]] == net[side[3]]) continue;  // a pole
      const bool forward = fwd < bwd;
      shared[forward ? fwd : bwd].emplace_back(p, forward);
    }
  // Neighbours with "must flip relative to me" flags.
  std::vector<std::vector<std::pair<int, bool>>> adj(n);
  for (const auto& [key, users] : shared) {
    if (users.size() != 2 || users[0].first == users[1].first) continue;
    const bool sameDirection = users[0].second == users[1].second;
    adj[users[0].first].emplace_back(users[1].first, sameDirection);
    adj[users[1].first].emplace_back(users[0].first, sameDirection);
  }
  std::vector<int> group(n, -1);
  std::vector<bool> flip(n, false);
  int groups = 0;
  for (int start = 0; start < n; ++start) {
    if (group[start] >= 0) continue;
    std::vector<int> members{start};
    group[start] = groups;
    for (std::size_t q = 0; q < members.size(); ++q) {
      const int p = members[q];
      for (const auto& [other, sameDirection] : adj[p]) {
        if (group[other] >= 0) continue;  // a conflict (non-orientable data) keeps the first choice
        group[other] = groups;
        flip[other] = flip[p] != sameDirection;
        members.push_back(other);
      }
    }
    Vec3 centre = Vec3::Zero();
    for (int p : members)
      for (const Vec3& q : nets[p]) centre += q;
    centre /= 16.0 * static_cast<double>(members.size());
    double volume = 0.0;
    for (int p : members) volume += (flip[p] ? -1.0 : 1.0) * signedVolume(surfaces[p], centre);
    if (volume < 0.0)
      for (int p : members) flip[p] = !flip[p];
    ++groups;
  }
  return flip;
}

}  // namespace

std::vector<Face> readTeapot(const std::string& path) {
  Parser in(path, readLines(path));
  const long long patchCount = in.count("patch count");
  std::vector<std::array<long long, 16>> patches;
  std::vector<int> patchLine;
  for (long long k = 0; k < patchCount; ++k) {
    const Line& l = in.take("patch " + std::to_string(k + 1) + " of " + std::to_string(patchCount));
    const std::vector<std::string> f = in.fields(l);
    if (f.size() != 16)
      in.fail(l.number, "patch " + std::to_string(k + 1) + " has " + std::to_string(f.size()) +
                            " indices, expected 16");
    std::array<long long, 16> idx;
    for (int a = 0; a < 16; ++a) idx[a] = in.integer(l, f[a], "patch " + std::to_string(k + 1) + " index");
    patches.push_back(idx);
    patchLine.push_back(l.number);
  }
  const long long vertexCount = in.count("vertex count");
  std::vector<Vec3> vertices;
  for (long long k = 0; k < vertexCount; ++k) {
    const Line& l = in.take("vertex " + std::to_string(k + 1) + " of " + std::to_string(vertexCount));
    const std::vector<std::string> f = in.fields(l);
    if (f.size() != 3)
      in.fail(l.number, "vertex " + std::to_string(k + 1) + " has " + std::to_string(f.size()) +
                            " coordinates, expected 3");
    const std::string what = "vertex " + std::to_string(k + 1);
    vertices.emplace_back(in.real(l, f[0], what), in.real(l, f[1], what), in.real(l, f[2], what));
  }
  if (!in.done()) {
    const Line& l = in.take("");
    in.fail(l.number, "unexpected data after the " + std::to_string(vertexCount) + " vertices");
  }

  const std::vector<double> knots{0, 0, 0, 0, 1, 1, 1, 1};
  std::vector<Net> nets;
  std::vector<NurbsSurface> surfaces;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    Net net;
    for (int a = 0; a < 16; ++a) {
      const long long i = patches[k][a];
      if (i < 1 || i > vertexCount)
        in.fail(patchLine[k], "patch " + std::to_string(k + 1) + " index " + std::to_string(i) +
                                  " out of range [1, " + std::to_string(vertexCount) + "]");
      net[a] = vertices[static_cast<std::size_t>(i - 1)];
    }
    nets.push_back(net);
    surfaces.emplace_back(3, 3, knots, knots, 4, 4, std::vector<Vec3>(net.begin(), net.end()));
  }

  const std::vector<bool> flip = orientPatches(nets, surfaces);
  std::vector<Face> faces;
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    Face f;
    f.surface = std::make_shared<const NurbsSurface>(std::move(surfaces[k]));
    f.reversed = flip[k];
    f.name = "patch " + std::to_string(k + 1);
    f.sourceIndex = static_cast<int>(k);
    faces.push_back(std::move(f));
  }
  return faces;
}

}  // namespace silimp
