#include "stroke_test_support.hpp"

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"
#include "importance/importance_map.hpp"
#include "mesh/mesh_normals.hpp"
#include "mesh/mesh_topology.hpp"
#include "nurbs/construct.hpp"

namespace silimp::test {

NurbsSurface randomRationalSurface(std::uint64_t seed) {
  Rng rng(seed, 77);
  const int n = 7, p = 3;
  std::vector<double> knots{0, 0, 0, 0};
  for (int i = 1; i < n - p; ++i) knots.push_back(double(i) / (n - p) + rng.uniform(-0.05, 0.05));
  for (int i = 0; i < 4; ++i) knots.push_back(1.0);
  std::vector<Vec3> poles;
  std::vector<double> weights;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = double(i) / (n - 1), y = double(j) / (n - 1);
      poles.emplace_back(x + rng.uniform(-0.04, 0.04), y + rng.uniform(-0.04, 0.04),
                         0.35 * std::sin(3.0 * x + seed) * std::cos(2.5 * y) + rng.uniform(-0.15, 0.15));
      weights.push_back(rng.uniform(0.5, 2.0));
    }
  return NurbsSurface(p, p, knots, knots, n, n, poles, weights);
}

Face makeFace(NurbsSurface s, bool reversed) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(std::move(s));
  f.reversed = reversed;
  return f;
}

std::shared_ptr<Trim> makeTrim(const Face& face, const std::vector<std::vector<NurbsCurve2>>& loops) {
  std::vector<TrimLoop> out;
  for (const auto& curves : loops) {
    TrimLoop l;
    for (const NurbsCurve2& c : curves) l.curves.push_back(TrimCurve{c});
    l.polyline = loopPolyline(l.curves, *face.surface, 1e-7);
    out.push_back(std::move(l));
  }
  return std::make_shared<Trim>(std::move(out), 1e-7);
}

Face squareWithHole(double radius) {
  Face f = makeFace(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)));
  f.trim = makeTrim(f, {{lineSegment2(Vec2(0, 0), Vec2(1, 0)), lineSegment2(Vec2(1, 0), Vec2(1, 1)),
                         lineSegment2(Vec2(1, 1), Vec2(0, 1)), lineSegment2(Vec2(0, 1), Vec2(0, 0))},
                        {circularArc2(Vec2(0.5, 0.5), radius, 0.0, 2 * M_PI).reversed()}});
  return f;
}

std::vector<SurfaceCase> surfaceCases() {
  return {
      {"sphere", [] { return makeFace(sphere(Vec3(0.3, -0.2, 0.1), 2.0)); }},
      {"torus", [] { return makeFace(torus(Vec3(0, 0, 0), 3.0, 1.0)); }},
      {"cylinder", [] { return makeFace(cylinder(Vec3(0, 0, -1), 1.5, -1.0, 2.0)); }},
      {"random1", [] { return makeFace(randomRationalSurface(1)); }},
      {"random2", [] { return makeFace(randomRationalSurface(2), true); }},
      {"random3", [] { return makeFace(randomRationalSurface(3)); }},
  };
}

FaceImportance handMadeMap(const Face& face, int width, int height, const std::function<double(double, double)>& value) {
  FaceImportance m = standaloneFaceMap(width, height, face.surface->domain());
  m.periodicU = face.surface->periodicU();
  m.periodicV = face.surface->periodicV();
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const std::size_t k = std::size_t(r) * width + c;
      const double u = m.domain.u0 + (c + 0.5) * m.du(), v = m.domain.v0 + (r + 0.5) * m.dv();
      const SurfaceDerivs d = face.surface->derivs(u, v, 1);
      m.area[k] = static_cast<float>(d.su.cross(d.sv).norm() * m.du() * m.dv());
      m.coverage[k] = face.inside(u, v) ? 1.0f : 0.0f;
      m.value[k] = m.normalized[k] = static_cast<float>(std::clamp(value(u, v), 0.0, 1.0)) * m.coverage[k];
      m.seedWeight[k] = m.normalized[k] * m.area[k];
    }
  return m;
}

TriMesh sphereMesh(const Vec3& c, double r, int n) {
  TriMesh m;
  m.positions.push_back(c + Vec3(0, 0, -r));
  for (int i = 1; i < n; ++i) {
    const double lat = -M_PI / 2 + M_PI * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double lon = M_PI * j / n;
      m.positions.push_back(c + r * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)));
    }
  }
  m.positions.push_back(c + Vec3(0, 0, r));
  const int top = static_cast<int>(m.positions.size()) - 1;
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * 2 * n + ((j % (2 * n)) + 2 * n) % (2 * n); };
  for (int j = 0; j < 2 * n; ++j) m.triangles.emplace_back(0, at(1, j + 1), at(1, j));
  for (int i = 1; i + 1 < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  for (int j = 0; j < 2 * n; ++j) m.triangles.emplace_back(at(n - 1, j), at(n - 1, j + 1), top);
  return m;
}

TriMesh openCylinderMesh(double r, double h, int segments, int rings) {
  TriMesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * M_PI * j / segments;
      m.positions.emplace_back(r * std::cos(a), r * std::sin(a), h * i / rings);
    }
  auto at = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  return m;
}

TriMesh cubeMesh(double s) {
  TriMesh m;
  for (int k = 0; k < 8; ++k) m.positions.emplace_back(k & 1 ? s : 0.0, k & 2 ? s : 0.0, k & 4 ? s : 0.0);
  // Quads counter-clockwise seen from outside, split along a diagonal.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

Scene sceneOf(std::vector<SceneObject> objects) {
  Scene s;
  s.objects = std::move(objects);
  s.lights = {Light{Vec3(0.3, 0.5, 1.0).normalized(), 1.0}};
  return s;
}

SceneImportance handMadeImportance(const Scene& scene) {
  SceneImportance imp;
  imp.objects.resize(scene.objects.size());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    if (!obj.importance) continue;
    for (const Face& f : obj.faces)
      imp.objects[o].faces.push_back(
          handMadeMap(f, 32, 32, [](double u, double v) { return 0.5 + 0.5 * std::sin(3 * u) * std::cos(2 * v); }));
    if (obj.mesh) {
      const TriMesh& m = *obj.mesh;
      MeshImportance mi;
      mi.topology = std::make_shared<const MeshTopology>(buildTopology(m));
      const FaceGeometry g = faceGeometry(m);
      for (int t = 0; t < m.triangleCount(); ++t) {
        const Vec3 c = (m.positions[m.triangles[t][0]] + m.positions[m.triangles[t][1]] + m.positions[m.triangles[t][2]]) / 3;
        const float v = static_cast<float>(0.5 + 0.5 * std::sin(c.x()));
        mi.triangle.push_back(v);
        mi.triangleNormalized.push_back(v);
        mi.seedWeight.push_back(static_cast<float>(v * g.areas[t]));
      }
      for (int v = 0; v < m.vertexCount(); ++v) {
        const float x = static_cast<float>(0.5 + 0.5 * std::sin(m.positions[v].x()));
        mi.vertex.push_back(x);
        mi.vertexNormalized.push_back(x);
      }
      imp.objects[o].mesh = std::move(mi);
    }
  }
  return imp;
}

double totalLength(const std::vector<std::vector<StrokeVertex>>& lines) {
  double len = 0.0;
  for (const auto& l : lines)
    for (std::size_t i = 1; i < l.size(); ++i) len += (l[i].p - l[i - 1].p).norm();
  return len;
}

double distanceToLines(const Vec3& p, const std::vector<std::vector<StrokeVertex>>& lines) {
  double best = INFINITY;
  for (const auto& l : lines)
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      const Vec3 a = l[i].p, b = l[i + 1].p;
      const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
  return best;
}

}  // namespace silimp::test
