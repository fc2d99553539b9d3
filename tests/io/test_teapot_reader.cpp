// Newell's teaset through io/teapot_reader: patch counts, positions and
// derivatives against a direct Bernstein evaluation of the file's control
// points (parsed here independently), outward orientation checked by ray
// parity against a tessellation, and strict errors for damaged files.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "core/error.hpp"
#include "io/teapot_reader.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

struct RawTeapot {
  std::vector<std::array<int, 16>> patches;  // 0-based
  std::vector<Vec3> vertices;
};

RawTeapot parseIndependently(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l))
    if (l.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(l);
  RawTeapot t;
  std::size_t at = 0;
  const int n = std::stoi(lines[at++]);
  for (int k = 0; k < n; ++k) {
    std::array<int, 16> p;
    std::stringstream s(lines[at++]);
    std::string f;
    for (int a = 0; a < 16 && std::getline(s, f, ','); ++a) p[a] = std::stoi(f) - 1;
    t.patches.push_back(p);
  }
  const int m = std::stoi(lines[at++]);
  for (int k = 0; k < m; ++k) {
    std::stringstream s(lines[at++]);
    std::string x, y, z;
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    std::getline(s, z, ',');
    t.vertices.emplace_back(std::stod(x), std::stod(y), std::stod(z));
  }
  return t;
}

double bernstein(int i, double t) {
  static const double c[4] = {1, 3, 3, 1};
  return c[i] * std::pow(t, i) * std::pow(1 - t, 3 - i);
}
double bernstein2(int i, double t) {
  static const double c[3] = {1, 2, 1};
  return c[i] * std::pow(t, i) * std::pow(1 - t, 2 - i);
}
double bernsteinD(int i, double t) {  // d/dt
  return 3.0 * ((i > 0 ? bernstein2(i - 1, t) : 0.0) - (i < 3 ? bernstein2(i, t) : 0.0));
}

struct Teaset {
  const char* file;
  int patches;
};

class TeapotFiles : public ::testing::TestWithParam<Teaset> {};

TEST_P(TeapotFiles, MatchBernsteinEvaluation) {
  SILIMP_NEED_SHARED_DATA();
  const std::string path = test::sharedData(std::string("bezier/newell_teaset/") + GetParam().file);
  const std::vector<Face> faces = readTeapot(path);
  ASSERT_EQ(static_cast<int>(faces.size()), GetParam().patches);
  const RawTeapot raw = parseIndependently(path);
  ASSERT_EQ(raw.patches.size(), faces.size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    EXPECT_EQ(faces[k].name, "patch " + std::to_string(k + 1));
    EXPECT_EQ(faces[k].sourceIndex, static_cast<int>(k));
    const Domain d = faces[k].surface->domain();
    EXPECT_EQ(d.u0, 0.0);
    EXPECT_EQ(d.u1, 1.0);
    for (int s = 0; s < 20; ++s) {
      const double u = uni(rng), v = uni(rng);
      Vec3 p = Vec3::Zero(), su = Vec3::Zero(), sv = Vec3::Zero();
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const Vec3& c = raw.vertices[raw.patches[k][4 * i + j]];
          p += bernstein(i, u) * bernstein(j, v) * c;
          su += bernsteinD(i, u) * bernstein(j, v) * c;
          sv += bernstein(i, u) * bernsteinD(j, v) * c;
        }
      const SurfaceDerivs got = faces[k].surface->derivs(u, v, 1);
      EXPECT_LT((got.p - p).norm(), 1e-12) << "patch " << k + 1;
      EXPECT_LT((got.su - su).norm(), 1e-11) << "patch " << k + 1;
      EXPECT_LT((got.sv - sv).norm(), 1e-11) << "patch " << k + 1;
    }
  }
}

// (u, v) of side k of the unit square at t, counter-clockwise.
Vec2 sidePoint(int k, double t) {
  switch (k) {
    case 0: return {t, 0};
    case 1: return {1, t};
    case 2: return {1 - t, 1};
    default: return {0, 1 - t};
  }
}

// Outward normals, checked geometrically (the reader decides combinatorially):
// (1) at the points of the model farthest along many directions d (on its
// convex hull) the outward normal points along d; (2) where two patches meet
// along a whole side, their outward normals just inside that side agree, so
// inner walls (the cup's inside) follow the outer ones.
TEST_P(TeapotFiles, OutwardNormalsPointOut) {
  SILIMP_NEED_SHARED_DATA();
  const std::vector<Face> faces =
      readTeapot(test::sharedData(std::string("bezier/newell_teaset/") + GetParam().file));
  struct Sample {
    int face;
    Vec3 p, out;
  };
  std::vector<Sample> samples;
  constexpr int n = 24;
  for (int k = 0; k < static_cast<int>(faces.size()); ++k)
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i) {
        const SurfacePoint sp = faces[k].surface->evaluate(double(i) / n, double(j) / n);
        if (!sp.f.degenerate) samples.push_back({k, sp.d.p, faces[k].outward(sp.f.n)});
      }
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  int hullChecks = 0;
  for (int r = 0; r < 300; ++r) {
    const Vec3 d = Vec3(g(rng), g(rng), g(rng)).normalized();
    const auto best = std::max_element(samples.begin(), samples.end(),
                                       [&](const Sample& a, const Sample& b) { return a.p.dot(d) < b.p.dot(d); });
    EXPECT_GT(best->out.dot(d), 0.3) << faces[best->face].name << " seen from " << d.transpose();
    ++hullChecks;
  }
  int shared = 0;
  for (std::size_t a = 0; a < faces.size(); ++a)
    for (std::size_t b = a + 1; b < faces.size(); ++b)
      for (int ka = 0; ka < 4; ++ka)
        for (int kb = 0; kb < 4; ++kb) {
          const ParametricSurface &sa = *faces[a].surface, &sb = *faces[b].surface;
          const Vec2 ma = sidePoint(ka, 0.5), mb = sidePoint(kb, 0.5);
          if ((sa.point(ma.x(), ma.y()) - sb.point(mb.x(), mb.y())).norm() > 1e-9) continue;
          const Vec3 a0 = sa.point(sidePoint(ka, 0).x(), sidePoint(ka, 0).y());
          const Vec3 a1 = sa.point(sidePoint(ka, 1).x(), sidePoint(ka, 1).y());
          const Vec3 b0 = sb.point(sidePoint(kb, 0).x(), sidePoint(kb, 0).y());
          const Vec3 b1 = sb.point(sidePoint(kb, 1).x(), sidePoint(kb, 1).y());
          if ((a0 - a1).norm() < 1e-9) continue;  // a collapsed side (a pole)
          if (!(((a0 - b1).norm() < 1e-9 && (a1 - b0).norm() < 1e-9) ||
                ((a0 - b0).norm() < 1e-9 && (a1 - b1).norm() < 1e-9)))
            continue;
          // Just inside each patch, next to the side's midpoint.
          const Vec2 ia = ma + 1e-3 * (Vec2(0.5, 0.5) - ma), ib = mb + 1e-3 * (Vec2(0.5, 0.5) - mb);
          const SurfacePoint pa = sa.evaluate(ia.x(), ia.y()), pb = sb.evaluate(ib.x(), ib.y());
          if (pa.f.degenerate || pb.f.degenerate) continue;
          const Vec2 t0 = sidePoint(ka, 0.49), t1 = sidePoint(ka, 0.51);
          const Vec3 tangent = sa.point(t1.x(), t1.y()) - sa.point(t0.x(), t0.y());
          const Vec3 mid = sa.point(ma.x(), ma.y());
          const double sideA = faces[a].outward(pa.f.n).dot(tangent.cross(pa.d.p - mid));
          const double sideB = faces[b].outward(pb.f.n).dot(tangent.cross(pb.d.p - mid));
          EXPECT_LT(sideA * sideB, 0.0) << faces[a].name << " side " << ka << " and " << faces[b].name << " side "
                                        << kb;
          ++shared;
        }
  EXPECT_GT(shared, static_cast<int>(faces.size()));  // most patches have several neighbours
  EXPECT_EQ(hullChecks, 300);
}

INSTANTIATE_TEST_SUITE_P(Newell, TeapotFiles,
                         ::testing::Values(Teaset{"teapot", 32}, Teaset{"teacup", 26}, Teaset{"teaspoon", 16}),
                         [](const auto& info) { return std::string(info.param.file); });

TEST(Teapot, OrientationOfTheTeapotBody) {
  SILIMP_NEED_SHARED_DATA();
  // Patches 5-12 are the body, a solid of revolution about z: there the
  // outward normal points away from the axis. The file's S_u x S_v points
  // inward on all 32 patches, so all are reversed.
  const std::vector<Face> faces = readTeapot(test::sharedData("bezier/newell_teaset/teapot"));
  for (int k = 4; k < 12; ++k) {
    const SurfacePoint sp = faces[k].surface->evaluate(0.5, 0.5);
    const Vec3 out = faces[k].outward(sp.f.n);
    EXPECT_GT(out.x() * sp.d.p.x() + out.y() * sp.d.p.y(), 0.0) << "patch " << k + 1;
  }
  for (const Face& f : faces) EXPECT_TRUE(f.reversed) << f.name;
}

// ---------------------------------------------------------------------------
// Damaged files.

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("silimp_teapot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// One patch over the 16 vertices of a flat 4 x 4 grid.
std::string goodFile() {
  std::ostringstream o;
  o << "1\n";
  for (int a = 1; a <= 16; ++a) o << a << (a < 16 ? "," : "\n");
  o << "16\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) o << i << "," << j << ",0\n";
  return o.str();
}

std::string replaceFirst(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

struct BadTeapot {
  const char* name;
  std::string (*text)();
  const char* mentions;
};

class BadTeapotFiles : public ::testing::TestWithParam<BadTeapot> {};

TEST_P(BadTeapotFiles, RaiseInputError) {
  const std::string path = writeTemp(std::string(GetParam().name) + ".bez", GetParam().text());
  try {
    readTeapot(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(GetParam().mentions), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Damaged, BadTeapotFiles,
    ::testing::Values(
        BadTeapot{"empty", [] { return std::string("\n\n"); }, "empty"},
        BadTeapot{"count_word", [] { return replaceFirst(goodFile(), "1\n", "one\n"); }, "line 1"},
        BadTeapot{"count_zero", [] { return replaceFirst(goodFile(), "1\n", "0\n"); }, "positive"},
        BadTeapot{"more_patches", [] { return replaceFirst(goodFile(), "1\n", "2\n"); }, "patch 2 has 1 indices"},
        BadTeapot{"short_patch", [] { return replaceFirst(goodFile(), ",16\n", "\n"); }, "15 indices"},
        BadTeapot{"index_zero", [] { return replaceFirst(goodFile(), "1,2,", "0,2,"); }, "out of range"},
        BadTeapot{"index_high", [] { return replaceFirst(goodFile(), "1,2,", "17,2,"); }, "out of range"},
        BadTeapot{"index_text", [] { return replaceFirst(goodFile(), "1,2,", "1,x,"); }, "not an integer"},
        BadTeapot{"vertex_nan", [] { return replaceFirst(goodFile(), "0,1,0\n", "0,nan,0\n"); }, "not finite"},
        BadTeapot{"vertex_text", [] { return replaceFirst(goodFile(), "0,1,0\n", "0,1.5e,0\n"); }, "not a number"},
        BadTeapot{"vertex_two", [] { return replaceFirst(goodFile(), "0,1,0\n", "0,1\n"); }, "expected 3"},
        BadTeapot{"missing_vertex", [] { return goodFile().substr(0, goodFile().size() - 6); }, "missing vertex 16"},
        BadTeapot{"trailing", [] { return goodFile() + "1,2,3\n"; }, "unexpected data"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Teapot, GoodSmallFileReads) {
  const std::vector<Face> f = readTeapot(writeTemp("good.bez", goodFile()));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].surface->point(0.5, 0.5).isApprox(Vec3(1.5, 1.5, 0.0)));
}

}  // namespace
}  // namespace silimp
