// OpenSubdiv limit patches through mesh/subdivision: limit points against
// Catmull-Clark and Loop limit stencils computed here (after one
// subdivision step written here), derivatives against finite differences of
// the limit position, ptex adjacency against positions, bounds, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "core/error.hpp"
#include "io/mesh_reader.hpp"
#include "mesh/subdivision.hpp"
#include "mesh_fixtures.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

using Faces = std::vector<std::vector<int>>;

Faces facesOf(const PolygonMesh& m) {
  Faces f;
  std::size_t at = 0;
  for (int s : m.faceSizes) {
    f.emplace_back(m.faceIndices.begin() + at, m.faceIndices.begin() + at + s);
    at += s;
  }
  return f;
}

// ---------------------------------------------------------------------------
// Catmull-Clark, written out for closed manifold meshes: one step (any
// polygons), then the limit stencil of a quad mesh (Halstead et al. 1993)
//   P_limit = (n^2 P + 4 sum E_i + sum F_i) / (n (n + 5)),
// E_i the edge neighbours, F_i the opposite corners of the n quads at P.

struct Refined {
  std::vector<Vec3> points;
  Faces quads;
  std::vector<int> vertexPoint;                // control vertex -> its point
  std::vector<int> facePoint;                  // control face -> its point
  std::map<std::pair<int, int>, int> edgePoint;  // control edge (a < b) -> its point
};

Refined catmullClarkStep(const PolygonMesh& m) {
  const Faces faces = facesOf(m);
  Refined r;
  const int nv = m.vertexCount();
  std::vector<Vec3> fp(faces.size());
  std::vector<std::vector<int>> vertexFaces(nv);
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    Vec3 c = Vec3::Zero();
    for (int v : faces[f]) c += m.positions[v];
    fp[f] = c / double(faces[f].size());
    for (std::size_t k = 0; k < faces[f].size(); ++k) {
      vertexFaces[faces[f][k]].push_back(static_cast<int>(f));
      edgeFaces[std::minmax(faces[f][k], faces[f][(k + 1) % faces[f].size()])].push_back(static_cast<int>(f));
    }
  }
  for (int v = 0; v < nv; ++v) {
    Vec3 q = Vec3::Zero(), rsum = Vec3::Zero();
    int edges = 0;
    for (int f : vertexFaces[v]) q += fp[f];
    for (const auto& [e, fs] : edgeFaces)
      if (e.first == v || e.second == v) {
        rsum += 0.5 * (m.positions[e.first] + m.positions[e.second]);
        ++edges;
      }
    const double n = double(vertexFaces[v].size());
    q /= n;
    rsum /= double(edges);
    r.vertexPoint.push_back(static_cast<int>(r.points.size()));
    r.points.push_back((q + 2.0 * rsum + (n - 3.0) * m.positions[v]) / n);
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    r.facePoint.push_back(static_cast<int>(r.points.size()));
    r.points.push_back(fp[f]);
  }
  for (const auto& [e, fs] : edgeFaces) {
    r.edgePoint[e] = static_cast<int>(r.points.size());
    r.points.push_back(0.25 * (m.positions[e.first] + m.positions[e.second] + fp[fs[0]] + fp[fs[1]]));
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int n = static_cast<int>(faces[f].size());
    for (int q = 0; q < n; ++q) {
      const int v = faces[f][q], next = faces[f][(q + 1) % n], prev = faces[f][(q + n - 1) % n];
      r.quads.push_back({r.vertexPoint[v], r.edgePoint[std::minmax(v, next)], r.facePoint[f],
                         r.edgePoint[std::minmax(prev, v)]});
    }
  }
  return r;
}

Vec3 catmullClarkLimit(const std::vector<Vec3>& p, const Faces& quads, int x) {
  Vec3 e = Vec3::Zero(), f = Vec3::Zero();
  int n = 0;
  for (const auto& q : quads)
    for (int i = 0; i < 4; ++i)
      if (q[i] == x) {
        e += p[q[(i + 1) % 4]];  // each edge is "next" in exactly one quad
        f += p[q[(i + 2) % 4]];
        ++n;
      }
  return (double(n * n) * p[x] + 4.0 * e + f) / double(n * (n + 5));
}

// ---------------------------------------------------------------------------
// Loop (1987): limit stencil (1 - n chi) P + chi sum Q_i with
// chi = 1 / (n + 3 / (8 beta)), beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n.

Vec3 loopLimit(const std::vector<Vec3>& p, const Faces& tris, int x) {
  std::set<int> ring;
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i)
      if (t[i] == x) {
        ring.insert(t[(i + 1) % 3]);
        ring.insert(t[(i + 2) % 3]);
      }
  const double n = double(ring.size());
  const double c = 0.375 + 0.25 * std::cos(2.0 * M_PI / n);
  const double beta = (0.625 - c * c) / n;
  const double chi = 1.0 / (n + 3.0 / (8.0 * beta));
  Vec3 sum = Vec3::Zero();
  for (int q : ring) sum += p[q];
  return (1.0 - n * chi) * p[x] + chi * sum;
}

// One Loop step for closed triangle meshes: new points and the map from
// control edges to their edge points.
struct LoopRefined {
  std::vector<Vec3> points;
  Faces tris;
  std::map<std::pair<int, int>, int> edgePoint;
};

LoopRefined loopStep(const PolygonMesh& m) {
  const Faces faces = facesOf(m);
  LoopRefined r;
  std::map<std::pair<int, int>, std::vector<int>> opposite;  // edge -> opposite vertices
  for (const auto& t : faces)
    for (int i = 0; i < 3; ++i) opposite[std::minmax(t[i], t[(i + 1) % 3])].push_back(t[(i + 2) % 3]);
  for (int v = 0; v < m.vertexCount(); ++v) {
    std::set<int> ring;
    for (const auto& [e, o] : opposite) {
      if (e.first == v) ring.insert(e.second);
      if (e.second == v) ring.insert(e.first);
    }
    const double n = double(ring.size());
    const double c = 0.375 + 0.25 * std::cos(2.0 * M_PI / n);
    const double beta = (0.625 - c * c) / n;
    Vec3 sum = Vec3::Zero();
    for (int q : ring) sum += m.positions[q];
    r.points.push_back((1.0 - n * beta) * m.positions[v] + beta * sum);
  }
  for (const auto& [e, o] : opposite) {
    r.edgePoint[e] = static_cast<int>(r.points.size());
    r.points.push_back(0.375 * (m.positions[e.first] + m.positions[e.second]) +
                       0.125 * (m.positions[o[0]] + m.positions[o[1]]));
  }
  for (const auto& t : faces) {
    const int a = r.edgePoint[std::minmax(t[0], t[1])], b = r.edgePoint[std::minmax(t[1], t[2])],
              c = r.edgePoint[std::minmax(t[2], t[0])];
    r.tris.push_back({t[0], a, c});
    r.tris.push_back({t[1], b, a});
    r.tris.push_back({t[2], c, b});
    r.tris.push_back({a, b, c});
  }
  return r;
}

// ---------------------------------------------------------------------------

struct ControlCase {
  const char* name;
  PolygonMesh (*mesh)();
};

PolygonMesh spotControl() { return readPolygonMesh(test::sharedData("mesh/spot/spot_control_mesh.obj")); }

class CatmullClarkLimit : public ::testing::TestWithParam<ControlCase> {};

// Ptex corners are the control vertices', edges' and faces' points after one
// step (see subdivision.hpp for the sub-faces of non-quads), whose limits the
// stencil gives exactly.
TEST_P(CatmullClarkLimit, PtexCornersMatchTheLimitStencil) {
  if (std::string(GetParam().name) == "spot") SILIMP_NEED_SHARED_DATA();
  const PolygonMesh control = GetParam().mesh();
  const SubdivisionSurface s(control);
  const Refined r = catmullClarkStep(control);
  const Faces faces = facesOf(control);
  double worst = 0.0;
  int ptex = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const int n = static_cast<int>(faces[f].size());
    auto edge = [&](int i) { return r.edgePoint.at(std::minmax(faces[f][i % n], faces[f][(i + 1) % n])); };
    auto check = [&](int face, double u, double v, int refinedVertex) {
      const Vec3 want = catmullClarkLimit(r.points, r.quads, refinedVertex);
      worst = std::max(worst, (s.derivs(face, u, v).p - want).norm());
    };
    if (n == 4) {
      for (int i = 0; i < 4; ++i) {
        const Vec2 corner = s.edgePoint(i, 0.0), middle = s.edgePoint(i, 0.5);
        check(ptex, corner.x(), corner.y(), r.vertexPoint[faces[f][i]]);
        check(ptex, middle.x(), middle.y(), edge(i));
      }
      check(ptex, 0.5, 0.5, r.facePoint[f]);
      EXPECT_EQ(s.controlFace(ptex), static_cast<int>(f));
      ++ptex;
    } else {
      for (int q = 0; q < n; ++q, ++ptex) {
        check(ptex, 0, 0, r.vertexPoint[faces[f][q]]);
        check(ptex, 1, 0, edge(q));
        check(ptex, 1, 1, r.facePoint[f]);
        check(ptex, 0, 1, edge(q + n - 1));
        EXPECT_EQ(s.controlFace(ptex), static_cast<int>(f));
      }
    }
  }
  EXPECT_EQ(ptex, s.ptexFaceCount());
  EXPECT_LT(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Meshes, CatmullClarkLimit,
                         ::testing::Values(ControlCase{"cube", test::cube}, ControlCase{"spot", spotControl}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CatmullClark, CubeCornersAreHalfWay) {
  // By hand: (9 P + 4 sum E + sum F) / 24 with P = (1,1,1), sum E = (1,1,1),
  // sum F = (-1,-1,-1) gives P / 2.
  const SubdivisionSurface s(test::cube());
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) {
      const Vec2 c = s.edgePoint(k, 0.0);
      const Vec3 p = s.derivs(f, c.x(), c.y()).p;
      EXPECT_TRUE(p.cwiseAbs().isApprox(Vec3::Constant(0.5), 1e-12)) << p.transpose();
    }
}

struct LoopCase {
  const char* name;
  PolygonMesh (*mesh)();
};

class LoopLimit : public ::testing::TestWithParam<LoopCase> {};

TEST_P(LoopLimit, CornersAndEdgeMidpointsMatchTheLimitStencil) {
  const PolygonMesh control = GetParam().mesh();
  SubdivisionOptions o;
  o.scheme = SubdivisionScheme::Loop;
  const SubdivisionSurface s(control, o);
  ASSERT_TRUE(s.triangular());
  const Faces tris = facesOf(control);
  ASSERT_EQ(s.ptexFaceCount(), static_cast<int>(tris.size()));
  const LoopRefined r = loopStep(control);
  double worst = 0.0;
  for (int f = 0; f < s.ptexFaceCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec2 corner = s.edgePoint(k, 0.0), middle = s.edgePoint(k, 0.5);
      const Vec3 wantCorner = loopLimit(control.positions, tris, tris[f][k]);
      const Vec3 wantMiddle = loopLimit(r.points, r.tris, r.edgePoint.at(std::minmax(tris[f][k], tris[f][(k + 1) % 3])));
      worst = std::max(worst, (s.derivs(f, corner.x(), corner.y()).p - wantCorner).norm());
      worst = std::max(worst, (s.derivs(f, middle.x(), middle.y()).p - wantMiddle).norm());
    }
  EXPECT_LT(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Meshes, LoopLimit,
                         ::testing::Values(LoopCase{"tetrahedron", test::tetrahedron},
                                           LoopCase{"octahedron", test::octahedron}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Loop, TetrahedronCornersByHand) {
  // Valence 3: beta = 3/16, chi = 1/5, so P_limit = 0.4 P + 0.2 sum Q = 0.2 P
  // for a tetrahedron centred at the origin (sum Q = -P).
  SubdivisionOptions o;
  o.scheme = SubdivisionScheme::Loop;
  const PolygonMesh t = test::tetrahedron();
  const SubdivisionSurface s(t, o);
  EXPECT_TRUE(s.derivs(0, 0, 0).p.isApprox(0.2 * t.positions[t.faceIndices[0]], 1e-12));
}

// ---------------------------------------------------------------------------
// Derivatives, adjacency, bounds, on closed and open control meshes.

// A 4 x 3 grid of quads, bent, with a boundary (and corners).
PolygonMesh openGrid() {
  PolygonMesh m;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 4; ++i) m.positions.emplace_back(i, j, 0.3 * std::sin(i + 0.7 * j));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      m.faceSizes.push_back(4);
      m.faceIndices.insert(m.faceIndices.end(), {j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i});
    }
  return m;
}

struct SurfaceCase {
  const char* name;
  PolygonMesh (*mesh)();
  SubdivisionScheme scheme;
  SubdivisionBoundary boundary;
  bool shared;  // needs ../shared/data
};

PolygonMesh spotTriangles() {
  TriMesh t = test::fanTriangulated(spotControl());
  PolygonMesh p;
  p.positions = t.positions;
  for (const auto& tri : t.triangles) {
    p.faceSizes.push_back(3);
    p.faceIndices.insert(p.faceIndices.end(), {tri[0], tri[1], tri[2]});
  }
  return p;
}

PolygonMesh mixedPolygons() {
  // Two pentagons among quads, closed: a cube with a vertex added on one edge.
  return test::polygons({{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
                         {-1, 1, 1}, {0, -1, 1}},
                        {{0, 3, 2, 1}, {4, 8, 5, 6, 7}, {0, 1, 5, 8, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}});
}

class LimitSurface : public ::testing::TestWithParam<SurfaceCase> {
 protected:
  SubdivisionSurface make() const {
    SubdivisionOptions o;
    o.scheme = GetParam().scheme;
    o.boundary = GetParam().boundary;
    return SubdivisionSurface(GetParam().mesh(), o);
  }
  void SetUp() override {
    if (GetParam().shared && !test::haveSharedData()) {
      if (test::sharedDataRequired()) FAIL() << "../shared/data is required but absent";
      GTEST_SKIP() << "needs ../shared/data";
    }
  }
};

// Random (u, v) in [lo, hi]^2 (and under the diagonal for triangles).
std::vector<Vec2> samples(bool triangle, double lo, double hi, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(lo, hi);
  std::vector<Vec2> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec2 p(uni(rng), uni(rng));
    if (!triangle || p.x() + p.y() < hi) out.push_back(p);
  }
  return out;
}

// Worst relative errors of the first and second derivatives against central
// differences of the limit position, at the given points of every ptex face
// (a subset on big meshes).
std::pair<double, double> derivativeErrors(const SubdivisionSurface& s, double lo, double hi) {
  const double h = 1e-5, h2 = 1e-3;
  double worst1 = 0.0, worst2 = 0.0;
  for (int f = 0; f < s.ptexFaceCount(); f += std::max(1, s.ptexFaceCount() / 60))
    for (const Vec2& x : samples(s.triangular(), lo, hi, 4, 17 + f)) {
      const double u = x.x(), v = x.y();
      const SurfaceDerivs d = s.derivs(f, u, v);
      auto P = [&](double a, double b) { return s.derivs(f, a, b, 1).p; };
      const double scale = std::max({d.su.norm(), d.sv.norm(), 1e-12});
      const Vec3 su = (P(u + h, v) - P(u - h, v)) / (2 * h), sv = (P(u, v + h) - P(u, v - h)) / (2 * h);
      worst1 = std::max({worst1, (su - d.su).norm() / scale, (sv - d.sv).norm() / scale});
      const Vec3 suu = (P(u + h2, v) - 2.0 * d.p + P(u - h2, v)) / (h2 * h2);
      const Vec3 svv = (P(u, v + h2) - 2.0 * d.p + P(u, v - h2)) / (h2 * h2);
      const Vec3 suv = (P(u + h2, v + h2) - P(u + h2, v - h2) - P(u - h2, v + h2) + P(u - h2, v - h2)) / (4 * h2 * h2);
      const double scale2 = std::max({d.suu.norm(), d.suv.norm(), d.svv.norm(), scale});
      worst2 = std::max({worst2, (suu - d.suu).norm() / scale2, (svv - d.svv).norm() / scale2,
                         (suv - d.suv).norm() / scale2});
    }
  return {worst1, worst2};
}

// Away from the ptex corners (farther than 2^-isolation, here 1/16, or 1/8
// on sub-faces of non-quads) every patch is a regular B-spline or box-spline
// patch, whose derivatives are exact.
TEST_P(LimitSurface, DerivativesMatchFiniteDifferences) {
  const auto [first, second] = derivativeErrors(make(), 0.15, 0.85);
  EXPECT_LT(first, 1e-6);
  EXPECT_LT(second, 1e-3);
}

// Next to extraordinary vertices OpenSubdiv's Gregory end caps use its
// approximate Gregory derivatives (Debian builds it without
// OPENSUBDIV_GREGORY_EVAL_TRUE_DERIVATIVES): close, not exact. What matters
// downstream is the normal: S_u x S_v against the finite-difference one.
TEST_P(LimitSurface, NormalsNearCornersAreClose) {
  const SubdivisionSurface s = make();
  const double h = 1e-6;
  double worstAngle = 0.0, worstFirst = 0.0;
  for (int f = 0; f < s.ptexFaceCount(); f += std::max(1, s.ptexFaceCount() / 60))
    for (const Vec2& x : samples(s.triangular(), 0.01, 0.06, 6, 29 + f)) {
      const double u = x.x(), v = x.y();
      const SurfaceDerivs d = s.derivs(f, u, v);
      ASSERT_TRUE(d.suu.allFinite() && d.suv.allFinite() && d.svv.allFinite());
      auto P = [&](double a, double b) { return s.derivs(f, a, b, 1).p; };
      const Vec3 su = (P(u + h, v) - P(u - h, v)) / (2 * h), sv = (P(u, v + h) - P(u, v - h)) / (2 * h);
      worstFirst = std::max({worstFirst, (su - d.su).norm() / d.su.norm(), (sv - d.sv).norm() / d.sv.norm()});
      const double c = su.cross(sv).normalized().dot(d.su.cross(d.sv).normalized());
      worstAngle = std::max(worstAngle, std::acos(std::min(1.0, c)));
    }
  EXPECT_LT(worstAngle, 1.0 * M_PI / 180.0);  // measured: 0.03 degrees, 0.56 next to a valence-2 vertex
  EXPECT_LT(worstFirst, 0.25);
}

TEST_P(LimitSurface, EveryPtexFaceIsFiniteAndInsideItsBounds) {
  const SubdivisionSurface s = make();
  const std::vector<Face> faces = s.faces();
  ASSERT_EQ(static_cast<int>(faces.size()), s.ptexFaceCount());
  for (int f = 0; f < s.ptexFaceCount(); ++f) {
    const Box3 box = faces[f].surface->bounds();
    const Vec3 slack = Vec3::Constant(1e-9 * (1.0 + box.diagonal()));
    for (int j = 0; j <= 6; ++j)
      for (int i = 0; i <= 6; ++i) {
        const double u = i / 6.0, v = j / 6.0;
        if (s.triangular() && u + v > 1.0) continue;
        const SurfaceDerivs d = faces[f].surface->derivs(u, v);
        ASSERT_TRUE(d.p.allFinite() && d.su.allFinite() && d.sv.allFinite() && d.suu.allFinite() &&
                    d.suv.allFinite() && d.svv.allFinite())
            << "ptex " << f << " at " << u << ", " << v;
        EXPECT_TRUE((d.p.array() >= (box.lo - slack).array()).all() && (d.p.array() <= (box.hi + slack).array()).all())
            << "ptex " << f << " at " << u << ", " << v;
        const SurfacePoint sp = faces[f].surface->evaluate(u, v);
        EXPECT_TRUE(sp.f.n.allFinite() && sp.f.nu.allFinite() && sp.f.nv.allFinite());
      }
    // Outside the domain: continued, still finite.
    const SurfaceDerivs out = s.derivs(f, 1.3, -0.2);
    EXPECT_TRUE(out.p.allFinite() && out.suu.allFinite());
  }
}

// Catmull-Clark ptex faces come in patches that tile the domain on the grid
// of the breaks; every limit point lies in its patch's box and every normal
// (finite differences of the position, not the evaluator's derivatives) in
// its cone. Regular patches' cones are informative, and boxes are tight
// (the Bézier hull of a bicubic is close to the patch). Loop: no patches.
TEST_P(LimitSurface, PatchesTileTheDomainAndBoundTheirPoints) {
  const SubdivisionSurface s = make();
  if (s.triangular()) {
    for (int f = 0; f < s.ptexFaceCount(); ++f) EXPECT_TRUE(s.patches(f).empty());
    return;
  }
  int informative = 0, total = 0;
  for (int f = 0; f < s.ptexFaceCount(); f += std::max(1, s.ptexFaceCount() / 80)) {
    const std::vector<PatchBounds>& patches = s.patches(f);
    ASSERT_FALSE(patches.empty());
    const std::vector<double>& bu = s.breaksU(f);
    const std::vector<double>& bv = s.breaksV(f);
    ASSERT_TRUE(std::is_sorted(bu.begin(), bu.end()) && std::is_sorted(bv.begin(), bv.end()));
    auto onGrid = [](const std::vector<double>& b, double x) {
      return x == 0.0 || x == 1.0 || std::find(b.begin(), b.end(), x) != b.end();
    };
    double area = 0.0;
    for (const PatchBounds& p : patches) {
      ++total;
      area += p.domain.width() * p.domain.height();
      EXPECT_TRUE(onGrid(bu, p.domain.u0) && onGrid(bu, p.domain.u1) && onGrid(bv, p.domain.v0) &&
                  onGrid(bv, p.domain.v1))
          << "ptex " << f;
      const bool cone = p.cone.halfAngle < 0.5 * M_PI;
      informative += cone;
      const double size = p.box.diagonal();
      const Vec3 slack = Vec3::Constant(1e-9 * (1.0 + size));
      Box3 seen;
      const double h = 1e-6 * p.domain.width();
      for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 4; ++i) {
          const double u = p.domain.u0 + (0.02 + 0.96 * i / 4.0) * p.domain.width();
          const double v = p.domain.v0 + (0.02 + 0.96 * j / 4.0) * p.domain.height();
          auto P = [&](double a, double b) { return s.derivs(f, a, b, 1).p; };
          const Vec3 x = P(u, v);
          seen.add(x);
          EXPECT_TRUE((x.array() >= (p.box.lo - slack).array()).all() && (x.array() <= (p.box.hi + slack).array()).all())
              << "ptex " << f << " at " << u << ", " << v;
          if (!cone) continue;
          const Vec3 n = ((P(u + h, v) - P(u - h, v)).cross(P(u, v + h) - P(u, v - h))).normalized();
          EXPECT_LE(std::acos(std::clamp(n.dot(p.cone.axis), -1.0, 1.0)), p.cone.halfAngle + 1e-4)
              << "ptex " << f << " at " << u << ", " << v;
        }
      if (cone) {
        EXPECT_LT((p.box.hi - p.box.lo - (seen.hi - seen.lo)).maxCoeff(), 0.5 * size) << "ptex " << f;
      }
    }
    EXPECT_NEAR(area, 1.0, 1e-12) << "ptex " << f;
  }
  EXPECT_GT(informative, total / 2);
}

TEST_P(LimitSurface, AcrossMapsToTheSameLimitPoint) {
  const SubdivisionSurface s = make();
  int boundary = 0, inner = 0;
  for (int f = 0; f < s.ptexFaceCount(); ++f)
    for (int e = 0; e < s.edgeCount(f); ++e)
      for (double t : {0.0, 0.2, 0.5, 0.85, 1.0}) {
        const PtexEdgePoint o = s.across(f, e, t);
        if (o.face < 0) {
          ++boundary;
          continue;
        }
        ++inner;
        const Vec2 a = s.edgePoint(e, t), b = s.edgePoint(o.edge, o.t);
        const Vec3 pa = s.derivs(f, a.x(), a.y(), 1).p, pb = s.derivs(o.face, b.x(), b.y(), 1).p;
        EXPECT_LT((pa - pb).norm(), 1e-9) << "ptex " << f << " edge " << e << " t " << t;
        const PtexEdgePoint back = s.across(o.face, o.edge, o.t);
        if (t > 0.0 && t < 1.0 && t != 0.5) {  // the middle of an n-gon's side is also a sub-face corner
          EXPECT_EQ(back.face, f);
          EXPECT_EQ(back.edge, e);
          EXPECT_NEAR(back.t, t, 1e-12);
        }
        EXPECT_EQ(s.neighbor(f, e), s.across(f, e, 0.5).face);
      }
  EXPECT_GT(inner, 0);
  if (std::string(GetParam().name).find("open") == std::string::npos) {
    EXPECT_EQ(boundary, 0);
  } else {
    EXPECT_GT(boundary, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, LimitSurface,
    ::testing::Values(
        SurfaceCase{"cube", test::cube, SubdivisionScheme::CatmullClark, SubdivisionBoundary::EdgeAndCorner, false},
        SurfaceCase{"mixed", mixedPolygons, SubdivisionScheme::CatmullClark, SubdivisionBoundary::EdgeAndCorner,
                    false},
        SurfaceCase{"open_edge_only", openGrid, SubdivisionScheme::CatmullClark, SubdivisionBoundary::EdgeOnly, false},
        SurfaceCase{"open_edge_corner", openGrid, SubdivisionScheme::CatmullClark,
                    SubdivisionBoundary::EdgeAndCorner, false},
        SurfaceCase{"spot", spotControl, SubdivisionScheme::CatmullClark, SubdivisionBoundary::EdgeAndCorner, true},
        SurfaceCase{"loop_octahedron", test::octahedron, SubdivisionScheme::Loop, SubdivisionBoundary::EdgeAndCorner,
                    false},
        SurfaceCase{"loop_spot", spotTriangles, SubdivisionScheme::Loop, SubdivisionBoundary::EdgeAndCorner, true}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Subdivision, OpenCornersStayPutWithEdgeAndCorner) {
  SubdivisionOptions o;
  o.boundary = SubdivisionBoundary::EdgeAndCorner;
  const PolygonMesh g = openGrid();
  const SubdivisionSurface s(g, o);
  // ptex 0 is the quad at the grid's corner vertex 0.
  EXPECT_TRUE(s.derivs(0, 0, 0).p.isApprox(g.positions[0], 1e-12));
  o.boundary = SubdivisionBoundary::EdgeOnly;
  const SubdivisionSurface smooth(g, o);
  EXPECT_GT((smooth.derivs(0, 0, 0).p - g.positions[0]).norm(), 1e-3);
}

TEST(Subdivision, LoopFacesCarryATriangleTrimWithNeighbours) {
  SubdivisionOptions o;
  o.scheme = SubdivisionScheme::Loop;
  const SubdivisionSurface s(test::octahedron(), o);
  const std::vector<Face> faces = s.faces();
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    ASSERT_TRUE(faces[f].trim);
    EXPECT_TRUE(faces[f].inside(0.2, 0.3));
    EXPECT_FALSE(faces[f].inside(0.7, 0.6));
    const auto& curves = faces[f].trim->loops().at(0).curves;
    ASSERT_EQ(curves.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(curves[k].neighborFace, s.neighbor(f, k));
      EXPECT_GE(curves[k].neighborFace, 0);
    }
    EXPECT_EQ(faces[f].sourceIndex, f);
  }
  // Catmull-Clark faces keep the whole square.
  EXPECT_FALSE(SubdivisionSurface(test::cube()).faces()[0].trim);
}

TEST(Subdivision, RejectsBadInput) {
  SubdivisionOptions loop;
  loop.scheme = SubdivisionScheme::Loop;
  EXPECT_THROW(SubdivisionSurface(test::cube(), loop), InputError);
  PolygonMesh bad = test::cube();
  bad.faceIndices[3] = 42;
  EXPECT_THROW(SubdivisionSurface{bad}, InputError);
  SubdivisionOptions level;
  level.isolationLevel = 0;
  EXPECT_THROW(SubdivisionSurface(test::cube(), level), InputError);
  EXPECT_THROW(SubdivisionSurface(PolygonMesh{}), InputError);
}

}  // namespace
}  // namespace silimp
