#include "mesh/mesh_curvature.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace silimp {

namespace {

constexpr std::size_t kGrain = 4096;

// A triangle's shape tensor: the derivative of the normal, dN = II in the
// orthonormal frame (u, v) of its plane, and its corners' Voronoi areas.
struct FaceTensor {
  Vec3 u = Vec3::Zero(), v = Vec3::Zero();
  double e = 0, f = 0, g = 0;
  Vec3 weight = Vec3::Zero();  // zero: degenerate triangle, skipped
};

// Mixed Voronoi areas of the corners (Meyer et al. 2003): the Voronoi part
// for non-obtuse triangles, else half the area to the obtuse corner and a
// quarter to the others.
Vec3 voronoiAreas(const Vec3 p[3], double area) {
  const Vec3 e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};  // e[i] opposite corner i
  const double l2[3] = {e[0].squaredNorm(), e[1].squaredNorm(), e[2].squaredNorm()};
  // Corner i is obtuse when its opposite edge is longer than Pythagoras allows.
  for (int i = 0; i < 3; ++i) {
    if (l2[i] > l2[(i + 1) % 3] + l2[(i + 2) % 3]) {
      Vec3 w = Vec3::Constant(0.25 * area);
      w[i] = 0.5 * area;
      return w;
    }
  }
  // cot of corner i = (adjacent edges' dot) / (2 area).
  Vec3 cot;
  for (int i = 0; i < 3; ++i) cot[i] = -e[(i + 1) % 3].dot(e[(i + 2) % 3]) / (2.0 * area);
  Vec3 w;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    // The edges at corner i are e[k] and e[j]; each counts with the
    // cotangent of the angle facing it.
    w[i] = (l2[k] * cot[k] + l2[j] * cot[j]) / 8.0;
  }
  return w;
}

FaceTensor faceTensor(const TriMesh& mesh, int t, const Vec3& nf, double area, const std::vector<Vec3>& vn) {
  FaceTensor ft;
  if (!(area > 0.0)) return ft;
  const Eigen::Vector3i& tri = mesh.triangles[t];
  const Vec3 p[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]};
  const Vec3 n[3] = {vn[tri[0]], vn[tri[1]], vn[tri[2]]};
  ft.u = (p[1] - p[0]).normalized();
  ft.v = nf.cross(ft.u);
  // Least squares over the edges i -> j: rows [a b 0] (e, f, g) = c and
  // [0 a b] (e, f, g) = d, solved through the normal equations.
  Mat3 ata = Mat3::Zero();
  Vec3 atr = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Vec3 edge = p[j] - p[i], dn = n[j] - n[i];
    const double a = edge.dot(ft.u), b = edge.dot(ft.v), c = dn.dot(ft.u), d = dn.dot(ft.v);
    const Vec3 r1(a, b, 0.0), r2(0.0, a, b);
    ata += r1 * r1.transpose() + r2 * r2.transpose();
    atr += c * r1 + d * r2;
  }
  const Eigen::LDLT<Mat3> ldlt(ata);
  const Vec3 x = ldlt.solve(atr);
  if (ldlt.info() != Eigen::Success || !x.allFinite()) return ft;
  ft.e = x[0];
  ft.f = x[1];
  ft.g = x[2];
  ft.weight = voronoiAreas(p, area);
  return ft;
}

// Rotates the frame (u, v) about nOld x nNew so that nOld goes to nNew
// (Rodrigues' formula with k = nOld x nNew, |k| = sin, c = cos:
// R x = c x + k x x + k (k.x) / (1 + c)).
void rotateFrame(Vec3& u, Vec3& v, const Vec3& nOld, const Vec3& nNew) {
  const double c = nOld.dot(nNew);
  if (c <= -1.0 + 1e-12) {  // opposite normals: a half turn about any tangent
    u = -u;
    v = -v;
    return;
  }
  const Vec3 k = nOld.cross(nNew);
  auto rot = [&](const Vec3& x) -> Vec3 { return c * x + k.cross(x) + k * (k.dot(x) / (1.0 + c)); };
  u = rot(u);
  v = rot(v);
}

// Any unit vector orthogonal to n.
Vec3 anyTangent(const Vec3& n) {
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(a).normalized();
}

}  // namespace

MeshCurvature meshCurvature(const TriMesh& mesh, const MeshTopology& topo, const FaceGeometry& faces,
                            const std::vector<Vec3>& vertexNormals) {
  const std::size_t nt = mesh.triangles.size(), nv = mesh.positions.size();
  std::vector<FaceTensor> tensors(nt);
  parallelFor(nt, kGrain, [&](std::size_t t0, std::size_t t1) {
    for (std::size_t t = t0; t < t1; ++t)
      tensors[t] = faceTensor(mesh, static_cast<int>(t), faces.normals[t], faces.areas[t], vertexNormals);
  });

  MeshCurvature out;
  out.k1.resize(nv);
  out.k2.resize(nv);
  out.dir1.resize(nv);
  out.dir2.resize(nv);
  parallelFor(nv, kGrain, [&](std::size_t v0, std::size_t v1) {
    for (std::size_t vi = v0; vi < v1; ++vi) {
      const int v = static_cast<int>(vi);
      const Vec3& np = vertexNormals[vi];
      const Vec3 up = anyTangent(np), vp = np.cross(up);
      double E = 0, F = 0, G = 0, wsum = 0;
      for (int t : topo.trianglesAround(v)) {
        const FaceTensor& ft = tensors[t];
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
        const double w = ft.weight[k];
        if (!(w > 0.0)) continue;
        // The vertex frame moved into the face's plane, in face coordinates.
        Vec3 ur = up, vr = vp;
        rotateFrame(ur, vr, np, faces.normals[t]);
        const Vec2 a(ur.dot(ft.u), ur.dot(ft.v)), b(vr.dot(ft.u), vr.dot(ft.v));
        const Mat2 II{{ft.e, ft.f}, {ft.f, ft.g}};
        E += w * a.dot(II * a);
        F += w * a.dot(II * b);
        G += w * b.dot(II * b);
        wsum += w;
      }
      if (!(wsum > 0.0)) {
        out.k1[vi] = out.k2[vi] = 0.0;
        out.dir1[vi] = up;
        out.dir2[vi] = vp;
        continue;
      }
      // dN = II; the curvature convention here is -dN (see the header).
      const Mat2 S{{-E / wsum, -F / wsum}, {-F / wsum, -G / wsum}};
      Eigen::SelfAdjointEigenSolver<Mat2> eig;
      eig.computeDirect(S);  // closed form; ascending eigenvalues
      out.k1[vi] = eig.eigenvalues()[1];
      out.k2[vi] = eig.eigenvalues()[0];
      const Vec2 c1 = eig.eigenvectors().col(1);
      out.dir1[vi] = (c1.x() * up + c1.y() * vp).normalized();
      out.dir2[vi] = np.cross(out.dir1[vi]);
    }
  });
  return out;
}

}  // namespace silimp
