// Face tessellation (nurbs/tessellate.hpp): the chord error bound holds on
// every surface family, trimmed faces are covered exactly where the trim
// says, normals point outwards.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "nurbs/construct.hpp"
#include "nurbs/tessellate.hpp"

namespace silimp::test {
namespace {

struct TessCase {
  std::string name;
  std::function<NurbsSurface()> make;
};

void PrintTo(const TessCase& c, std::ostream* os) { *os << c.name; }

// A random rational bicubic patch with 6 x 5 poles (weights in [0.5, 2]).
NurbsSurface randomRational(std::uint64_t seed) {
  Rng rng(seed);
  const int nu = 6, nv = 5;
  std::vector<Vec3> poles;
  std::vector<double> w;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      poles.emplace_back(i + rng.uniform(-0.3, 0.3), j + rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0));
      w.push_back(rng.uniform(0.5, 2.0));
    }
  return NurbsSurface(3, 3, {0, 0, 0, 0, 0.4, 0.7, 1, 1, 1, 1}, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, nu, nv, poles, w);
}

std::vector<TessCase> cases() {
  return {{"sphere", [] { return sphere(Vec3(1, 2, 3), 2.0); }},
          {"torus", [] { return torus(Vec3(0, 0, 0), 3.0, 1.0); }},
          {"cylinder", [] { return cylinder(Vec3(0, 0, 0), 1.5, -1.0, 2.0); }},
          {"cone", [] { return cone(Vec3(0, 0, 0), 2.0, 0.0, 0.0, 3.0); }},
          {"saddle", [] { return saddle(0.8); }},
          {"twisted", [] { return bilinear(Vec3(0, 0, 0), Vec3(2, 0, 1), Vec3(0, 2, 1), Vec3(2, 2, -1)); }},
          {"random1", [] { return randomRational(1); }},
          {"random2", [] { return randomRational(2); }}};
}

// Largest |S(uv) - P| over points of every triangle (corners' linear
// interpolation, at a barycentric lattice including edge midpoints).
double chordError(const Face& face, const FaceTessellation& t) {
  double worst = 0.0;
  const int n = 4;
  for (const auto& tri : t.triangles)
    for (int a = 0; a <= n; ++a)
      for (int b = 0; a + b <= n; ++b) {
        const double w1 = double(a) / n, w2 = double(b) / n, w0 = 1.0 - w1 - w2;
        const Vec2 uv = w0 * t.uv[tri[0]] + w1 * t.uv[tri[1]] + w2 * t.uv[tri[2]];
        const Vec3 p = w0 * t.positions[tri[0]] + w1 * t.positions[tri[1]] + w2 * t.positions[tri[2]];
        worst = std::max(worst, (face.surface->point(uv.x(), uv.y()) - p).norm());
      }
  return worst;
}

class TessellationBound : public testing::TestWithParam<TessCase> {};

TEST_P(TessellationBound, ChordErrorWithinTolerance) {
  Face face;
  face.surface = std::make_shared<NurbsSurface>(GetParam().make());
  const double diag = face.surface->bounds().diagonal();
  for (double rel : {1e-2, 1e-3, 2e-4}) {
    TessellationOptions o;
    o.tolerance = rel * diag;
    const FaceTessellation t = tessellateFace(face, o);
    ASSERT_GT(t.triangleCount(), 0);
    const double err = chordError(face, t);
    std::cout << GetParam().name << " rel " << rel << " err/tol " << err / o.tolerance << " cells " << t.cellsU << "x" << t.cellsV << "\n";
    EXPECT_LE(err, o.tolerance) << "tolerance " << o.tolerance << " cells " << t.cellsU << "x" << t.cellsV;
    // Not absurdly fine either: the error uses a fair share of the budget.
    EXPECT_GT(err, 0.05 * o.tolerance) << "cells " << t.cellsU << "x" << t.cellsV;
    for (std::size_t k = 0; k < t.normals.size(); ++k) EXPECT_NEAR(t.normals[k].norm(), 1.0, 1e-9);
  }
}

TEST_P(TessellationBound, ReversedFacesFlipNormals) {
  Face face;
  face.surface = std::make_shared<NurbsSurface>(GetParam().make());
  TessellationOptions o;
  o.tolerance = 1e-2 * face.surface->bounds().diagonal();
  const FaceTessellation a = tessellateFace(face, o);
  face.reversed = true;
  const FaceTessellation b = tessellateFace(face, o);
  ASSERT_EQ(a.normals.size(), b.normals.size());
  for (std::size_t k = 0; k < a.normals.size(); ++k) EXPECT_NEAR((a.normals[k] + b.normals[k]).norm(), 0.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Families, TessellationBound, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<TessCase>& i) { return i.param.name; });

TEST(Tessellation, SphereNormalsAreRadialAndOutward) {
  Face face;
  face.surface = std::make_shared<NurbsSurface>(sphere(Vec3(1, 0, 0), 2.0));
  TessellationOptions o;
  o.tolerance = 1e-3;
  const FaceTessellation t = tessellateFace(face, o);
  for (int k = 0; k < t.vertexCount(); ++k) {
    EXPECT_NEAR((t.positions[k] - Vec3(1, 0, 0)).norm(), 2.0, 1e-9);
    EXPECT_GT(t.normals[k].dot((t.positions[k] - Vec3(1, 0, 0)).normalized()), 1.0 - 1e-6);
  }
}

// A unit square trimmed to a disc with a square hole.
Face trimmedSquare() {
  Face face;
  face.surface = std::make_shared<NurbsSurface>(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
  TrimLoop outer, hole;
  for (int k = 0; k < 200; ++k) {
    const double a = 2.0 * M_PI * k / 200;
    outer.polyline.emplace_back(0.5 + 0.45 * std::cos(a), 0.5 + 0.45 * std::sin(a));
  }
  hole.polyline = {{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}};
  face.trim = std::make_shared<Trim>(std::vector<TrimLoop>{outer, hole}, 1e-6);
  return face;
}

bool inTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

TEST(Tessellation, TrimmedFaceCoveredWhereTheTrimSays) {
  const Face face = trimmedSquare();
  TessellationOptions o;
  o.tolerance = 1e-3;
  const FaceTessellation t = tessellateFace(face, o);
  ASSERT_EQ(t.crossesTrim.size(), t.triangles.size());
  Rng rng(7);
  int inside = 0;
  for (int q = 0; q < 4000; ++q) {
    const Vec2 p(rng.uniform(), rng.uniform());
    // The triangle holding p, if any.
    int hit = -1;
    for (int k = 0; k < t.triangleCount() && hit < 0; ++k)
      if (inTriangle(p, t.uv[t.triangles[k][0]], t.uv[t.triangles[k][1]], t.uv[t.triangles[k][2]])) hit = k;
    const bool in = face.inside(p.x(), p.y());
    inside += in;
    if (in) {
      ASSERT_GE(hit, 0) << "trimmed region not covered at " << p.transpose();
    } else if (hit >= 0) {
      // Kept cells outside the region must ask for the per-point test.
      EXPECT_EQ(t.crossesTrim[hit], 1) << "unflagged triangle outside the trim at " << p.transpose();
    }
  }
  EXPECT_GT(inside, 1500);
  // Most of the area needs no per-point test.
  int unflagged = 0;
  for (auto f : t.crossesTrim) unflagged += f == 0;
  EXPECT_GT(unflagged, t.triangleCount() / 2);
}

TEST(Tessellation, BadInput) {
  Face face;
  TessellationOptions o;
  EXPECT_THROW(tessellateFace(face, o), InputError);
  face.surface = std::make_shared<NurbsSurface>(saddle(1.0));
  o.tolerance = 0.0;
  EXPECT_THROW(tessellateFace(face, o), InputError);
  o.tolerance = NAN;
  EXPECT_THROW(tessellateFace(face, o), InputError);
  // An empty trim keeps nothing.
  o.tolerance = 1e-2;
  face.trim = std::make_shared<Trim>();
  EXPECT_EQ(tessellateFace(face, o).triangleCount(), 0);
}

}  // namespace
}  // namespace silimp::test
