#include "render_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <optional>

#include "nurbs/construct.hpp"

namespace silimp::test {
namespace {

bool firstSphereHit(const Vec3& o, const Vec3& d, const Vec3& c, double R, double tmin, double tmax) {
  const Vec3 q = o - c;
  const double b = q.dot(d), cc = q.squaredNorm() - R * R;
  const double disc = b * b - cc;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  for (double t : {-b - s, -b + s})
    if (t > tmin && t < tmax) return true;
  return false;
}

// Torus about the z axis through c: (|q|^2 + R^2 - r^2)^2 = 4 R^2 (qx^2 + qy^2).
// Roots bracketed by dense sampling of the quartic inside the bounding sphere.
bool torusHit(const Vec3& o, const Vec3& d, const Vec3& c, double R, double r, double tmin, double tmax) {
  const Vec3 q0 = o - c;
  const double B = R + r;
  const double b = q0.dot(d), cc = q0.squaredNorm() - B * B, disc = b * b - cc;
  if (disc < 0.0) return false;
  const double lo = std::max(tmin, -b - std::sqrt(disc)), hi = std::min(tmax, -b + std::sqrt(disc));
  if (!(lo < hi)) return false;
  auto f = [&](double t) {
    const Vec3 q = q0 + t * d;
    const double s = q.squaredNorm() + R * R - r * r;
    return s * s - 4.0 * R * R * (q.x() * q.x() + q.y() * q.y());
  };
  const int n = 4000;
  double fa = f(lo);
  for (int k = 1; k <= n; ++k) {
    const double t = lo + (hi - lo) * k / n;
    const double fb = f(t);
    if ((fa <= 0.0) != (fb <= 0.0)) return true;
    fa = fb;
  }
  return false;
}

// Moller-Trumbore.
bool triangleHit(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double tmin, double tmax) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const double inv = 1.0 / det;
  const Vec3 s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = e2.dot(q) * inv;
  return t > tmin && t < tmax;
}

Face faceOf(NurbsSurface s) {
  Face f;
  f.surface = std::make_shared<NurbsSurface>(std::move(s));
  return f;
}

StrokeVertex vertexOn(const Face& face, double u, double v) {
  const SurfacePoint sp = face.surface->evaluate(u, v);
  StrokeVertex sv;
  sv.p = sp.d.p;
  sv.n = face.outward(sp.f.n);
  sv.uv = Vec2(u, v);
  sv.importance = 0.5f;
  sv.tone = 0.5f;
  return sv;
}

// A stroke through vertex(a) for a = 0, 1/samples, ..., 1.
void addCurve(TestScene& t, StrokeKind kind, int object, int face, int samples,
              const std::function<StrokeVertex(double)>& vertex) {
  Stroke s;
  s.kind = kind;
  s.part = partOfObject(object);
  static_cast<void>(face);  // every test object has one face or one mesh
  for (int q = 0; q <= samples; ++q) s.points.push_back(vertex(double(q) / samples));
  t.strokes.push_back(std::move(s));
  t.ownTriangles.emplace_back();
}

}  // namespace

PreparedScene prepareTestScene(const TestScene& t) {
  PreparedScene p(t.scene, SceneImportance{});
  if (p.partCount() != static_cast<int>(t.scene.objects.size()))
    throw std::logic_error("test scenes have one part per object");
  return p;
}

ViewRequest viewOf(const TestScene& t) { return ViewRequest{t.scene.camera, t.scene.width, t.scene.height}; }

bool Occluder::hit(const Vec3& o, const Vec3& d, double tmin, double tmax,
                   const std::function<bool(int)>& skipTriangle) const {
  switch (kind) {
    case Sphere: return firstSphereHit(o, d, c, R, tmin, tmax);
    case Torus: return torusHit(o, d, c, R, r, tmin, tmax);
    case Rectangle: {
      const Vec3 n = e1.cross(e2);
      const double den = n.dot(d);
      if (std::abs(den) < 1e-300) return false;
      const double t = n.dot(c - o) / den;
      if (!(t > tmin && t < tmax)) return false;
      const Vec3 q = o + t * d - c;
      const double a = q.dot(e1) / e1.squaredNorm(), b = q.dot(e2) / e2.squaredNorm();
      return a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= 1.0;
    }
    case Mesh: {
      for (int k = 0; k < mesh->triangleCount(); ++k) {
        if (skipTriangle && skipTriangle(k)) continue;
        const auto& T = mesh->triangles[k];
        if (triangleHit(o, d, mesh->positions[T[0]], mesh->positions[T[1]], mesh->positions[T[2]], tmin, tmax))
          return true;
      }
      return false;
    }
  }
  return false;
}

Vec3 Occluder::snap(const Vec3& p) const {
  switch (kind) {
    case Sphere: return c + R * (p - c).normalized();
    case Torus: {
      const Vec3 q = p - c;
      const Vec3 ring = R * Vec3(q.x(), q.y(), 0.0).normalized();  // nearest point of the core circle
      return c + ring + r * (q - ring).normalized();
    }
    case Rectangle: {
      const Vec3 n = e1.cross(e2).normalized();
      return p - n * n.dot(p - c);
    }
    case Mesh: return p;
  }
  return p;
}

namespace {

// Adds an object made of one face (or a mesh) and its ground-truth twin.
void addObject(TestScene& t, const std::string& kind, std::optional<NurbsSurface> surface,
               std::shared_ptr<TriMesh> mesh, bool transparent, Occluder oc) {
  SceneObject obj;
  obj.name = kind + std::to_string(t.scene.objects.size());
  obj.transparent = transparent;
  if (surface) obj.faces.push_back(faceOf(std::move(*surface)));
  obj.mesh = std::move(mesh);
  oc.object = static_cast<int>(t.scene.objects.size());
  t.occluders.push_back(oc);
  t.scene.objects.push_back(std::move(obj));
}

}  // namespace

void addSphere(TestScene& t, const Vec3& c, double r, bool transparent) {
  Occluder oc;
  oc.kind = Occluder::Sphere;
  oc.c = c;
  oc.R = r;
  addObject(t, "sphere", sphere(c, r), nullptr, transparent, oc);
}

void addTorus(TestScene& t, const Vec3& c, double R, double r, bool transparent) {
  Occluder oc;
  oc.kind = Occluder::Torus;
  oc.c = c;
  oc.R = R;
  oc.r = r;
  addObject(t, "torus", torus(c, R, r), nullptr, transparent, oc);
}

void addRectangle(TestScene& t, const Vec3& corner, const Vec3& e1, const Vec3& e2) {
  Occluder oc;
  oc.kind = Occluder::Rectangle;
  oc.c = corner;
  oc.e1 = e1;
  oc.e2 = e2;
  addObject(t, "rectangle", bilinear(corner, corner + e1, corner + e2, corner + e1 + e2), nullptr, false, oc);
}

std::shared_ptr<TriMesh> icosphereMesh(const Vec3& c, double r, int levels) {
  auto m = std::make_shared<TriMesh>();
  std::vector<Vec3> P{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Eigen::Vector3i> T{{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      P.push_back((P[a] + P[b]).normalized());
      return mid[key] = static_cast<int>(P.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& t : T) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), cc = midpoint(t[2], t[0]);
      next.emplace_back(t[0], a, cc);
      next.emplace_back(t[1], b, a);
      next.emplace_back(t[2], cc, b);
      next.emplace_back(a, b, cc);
    }
    T = std::move(next);
  }
  for (Vec3& p : P) p = c + r * p.normalized();
  m->positions = std::move(P);
  m->triangles = std::move(T);
  return m;
}

std::shared_ptr<TriMesh> boxMesh(const Vec3& lo, const Vec3& hi) {
  auto m = std::make_shared<TriMesh>();
  for (int k = 0; k < 8; ++k) m->positions.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  // Quads (counter-clockwise from outside), split into two triangles each.
  const int Q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : Q) {
    m->triangles.emplace_back(q[0], q[1], q[2]);
    m->triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

void addMesh(TestScene& t, std::shared_ptr<TriMesh> mesh) {
  Occluder oc;
  oc.kind = Occluder::Mesh;
  oc.mesh = mesh;
  addObject(t, "mesh", std::nullopt, mesh, false, oc);
}

void addIsoLines(TestScene& t, int nu, int nv, int samples) {
  for (int o = 0; o < static_cast<int>(t.scene.objects.size()); ++o) {
    const auto& faces = t.scene.objects[o].faces;
    for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
      const Domain d = faces[f].surface->domain();
      for (int dir = 0; dir < 2; ++dir)
        for (int k = 0; k < (dir ? nv : nu); ++k) {
          const double c = (k + 0.5) / (dir ? nv : nu);
          addCurve(t, StrokeKind::Isoparametric, o, f, samples, [&](double a) {
            const double u = dir ? d.u0 + a * d.width() : d.u0 + c * d.width();
            const double v = dir ? d.v0 + c * d.height() : d.v0 + a * d.height();
            return vertexOn(faces[f], u, v);
          });
        }
    }
  }
}

void addSphereSilhouettes(TestScene& t, const Camera& cam, int samples) {
  for (const Occluder& oc : t.occluders) {
    if (oc.kind != Occluder::Sphere) continue;
    // Orthographic: the great circle normal to the view; perspective: the
    // small circle of tangency seen from the eye.
    Vec3 axis = -cam.forward(), centre = oc.c;
    double radius = oc.R;
    if (cam.projection() == Projection::Perspective) {
      const Vec3 D = cam.eye() - oc.c;
      const double dist = D.norm();
      axis = D / dist;
      centre = oc.c + axis * (oc.R * oc.R / dist);
      radius = oc.R * std::sqrt(1.0 - oc.R * oc.R / (dist * dist));
    }
    const Vec3 a = axis.unitOrthogonal(), b = axis.cross(a);
    addCurve(t, StrokeKind::Silhouette, oc.object, 0, samples, [&](double f) {
      const double th = 2.0 * M_PI * f;
      StrokeVertex v;
      v.p = centre + radius * (std::cos(th) * a + std::sin(th) * b);
      v.n = (v.p - oc.c).normalized();
      v.importance = 1.0f;
      return v;
    });
  }
}

void addRectangleBoundaries(TestScene& t, int samples) {
  for (const Occluder& oc : t.occluders) {
    if (oc.kind != Occluder::Rectangle) continue;
    const Vec3 corners[5] = {oc.c, oc.c + oc.e1, oc.c + oc.e1 + oc.e2, oc.c + oc.e2, oc.c};
    const Vec3 n = oc.e1.cross(oc.e2).normalized();
    for (int side = 0; side < 4; ++side)
      addCurve(t, StrokeKind::Boundary, oc.object, 0, samples, [&](double f) {
        StrokeVertex v;
        v.p = corners[side] + (corners[side + 1] - corners[side]) * f;
        v.n = n;
        return v;
      });
  }
}

void addMeshEdges(TestScene& t, StrokeKind kind) {
  for (const Occluder& oc : t.occluders) {
    if (oc.kind != Occluder::Mesh) continue;
    const TriMesh& m = *oc.mesh;
    std::map<std::pair<int, int>, std::vector<int>> edges;
    for (int k = 0; k < m.triangleCount(); ++k)
      for (int e = 0; e < 3; ++e) edges[std::minmax(m.triangles[k][e], m.triangles[k][(e + 1) % 3])].push_back(k);
    // Vertex normals: area-weighted face normals.
    std::vector<Vec3> vn(m.vertexCount(), Vec3::Zero());
    for (const auto& T : m.triangles) {
      const Vec3 n = (m.positions[T[1]] - m.positions[T[0]]).cross(m.positions[T[2]] - m.positions[T[0]]);
      for (int k = 0; k < 3; ++k) vn[T[k]] += n;
    }
    for (auto& [e, tris] : edges) {
      Stroke s;
      s.kind = kind;
      s.part = partOfObject(oc.object);
      for (int q = 0; q <= 8; ++q) {
        StrokeVertex v;
        const double a = q / 8.0;
        v.p = (1 - a) * m.positions[e.first] + a * m.positions[e.second];
        v.n = ((1 - a) * vn[e.first] + a * vn[e.second]).normalized();
        v.mesh.triangle = tris[0];
        s.points.push_back(v);
      }
      t.strokes.push_back(std::move(s));
      t.ownTriangles.push_back(tris);
    }
  }
}

static bool truthVisibleFrom(const TestScene& t, const Camera& cam, int stroke, const Vec3& p, double selfEps);

bool truthVisible(const TestScene& t, const Camera& cam, int stroke, const Vec3& p, double selfEps) {
  if (cam.projection() == Projection::Perspective && cam.depthOf(p) < cam.nearDepth()) return false;
  const Stroke& s = t.strokes[stroke];
  for (const Occluder& oc : t.occluders)
    if (oc.object == s.part.index) return truthVisibleFrom(t, cam, stroke, oc.snap(p), selfEps);
  return truthVisibleFrom(t, cam, stroke, p, selfEps);
}

static bool truthVisibleFrom(const TestScene& t, const Camera& cam, int stroke, const Vec3& p, double selfEps) {
  const Vec3 d = cam.toViewer(p);
  const double tmax = cam.projection() == Projection::Perspective ? (cam.eye() - p).norm() : HUGE_VAL;
  const Stroke& s = t.strokes[stroke];
  const auto& own = t.ownTriangles[stroke];
  for (const Occluder& oc : t.occluders) {
    if (t.scene.objects[oc.object].transparent) continue;
    const bool self = oc.object == s.part.index;
    auto skip = [&](int k) { return self && std::find(own.begin(), own.end(), k) != own.end(); };
    if (oc.hit(p, d, self ? selfEps : 1e-9 * selfEps, tmax, skip)) return false;
  }
  return true;
}

Agreement compareWithTruth(const TestScene& t, const Camera& cam, const std::vector<StrokePiece>& pieces,
                           int samplesPerStroke, double selfEps) {
  std::vector<std::vector<std::pair<double, double>>> ranges(t.strokes.size());
  for (const StrokePiece& p : pieces)
    if (p.visible && !p.arc.empty()) ranges[p.stroke].emplace_back(p.arc.front(), p.arc.back());
  Agreement a;
  for (int i = 0; i < static_cast<int>(t.strokes.size()); ++i) {
    const auto& P = t.strokes[i].points;
    std::vector<double> cum(P.size(), 0.0);
    for (std::size_t k = 1; k < P.size(); ++k) cum[k] = cum[k - 1] + (P[k].p - P[k - 1].p).norm();
    const double total = cum.back();
    if (!(total > 0.0)) continue;
    const double step = total / samplesPerStroke;
    std::size_t seg = 0;
    for (int q = 0; q < samplesPerStroke; ++q) {
      const double s = (q + 0.5) * step;
      while (seg + 2 < P.size() && cum[seg + 1] < s) ++seg;
      const double len = cum[seg + 1] - cum[seg];
      const double f = len > 0 ? (s - cum[seg]) / len : 0.0;
      const Vec3 p = P[seg].p + f * (P[seg + 1].p - P[seg].p);
      const double arc = s / total;
      bool rendered = false;
      for (auto [lo, hi] : ranges[i]) rendered |= arc >= lo && arc <= hi;
      const bool truth = truthVisible(t, cam, i, p, selfEps);
      // Picture length of this sample's share of the polyline.
      const Vec3 dir = (P[seg + 1].p - P[seg].p) / std::max(len, 1e-300);
      const ScreenPoint s0 = cam.project(p - 0.5 * step * dir), s1 = cam.project(p + 0.5 * step * dir);
      const double w = std::hypot(s1.x - s0.x, s1.y - s0.y);
      if (truth) a.truthVisible += w;
      if (rendered) a.rendered += w;
      if (truth != rendered) a.disagree += w;
    }
  }
  return a;
}

TestScene sceneSpheres() {
  TestScene t;
  t.name = "spheres";
  addSphere(t, Vec3(0, 0, 0), 1.0);
  addSphere(t, Vec3(0.9, -1.2, 0.5), 0.6);
  addRectangle(t, Vec3(-2.5, 2.0, -1.5), Vec3(5.0, 0, 0), Vec3(0, 0, 3.5));
  return t;
}

TestScene sceneTorusAndSphere() {
  TestScene t;
  t.name = "torus";
  addTorus(t, Vec3(0, 0, 0), 1.0, 0.35);
  addSphere(t, Vec3(0, 0, 0.2), 0.45);
  addRectangle(t, Vec3(-2, -2, -0.6), Vec3(4, 0, 0), Vec3(0, 4, 0));
  return t;
}

TestScene sceneMeshes() {
  TestScene t;
  t.name = "meshes";
  addMesh(t, icosphereMesh(Vec3(0, 0, 0), 1.0, 3));
  addMesh(t, boxMesh(Vec3(-0.6, 0.8, -1.2), Vec3(1.5, 2.2, 0.9)));
  return t;
}

TestScene sceneTransparent() {
  TestScene t;
  t.name = "transparent";
  addSphere(t, Vec3(0, 0, 0), 1.0);
  addSphere(t, Vec3(0.3, -1.6, 0.2), 0.8, true);
  return t;
}

std::vector<std::pair<std::string, std::function<TestScene()>>> allScenes() {
  return {{"spheres", sceneSpheres},
          {"torus", sceneTorusAndSphere},
          {"meshes", sceneMeshes},
          {"transparent", sceneTransparent}};
}

}  // namespace silimp::test
