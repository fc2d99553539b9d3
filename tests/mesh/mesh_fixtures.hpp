// Meshes with known geometry for the mesh tests: tessellated sphere,
// cylinder and torus, random soups, and small polyhedra as control meshes.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>

#include "mesh/polygon_mesh.hpp"
#include "mesh/trimesh.hpp"

namespace silimp::test {

// Icosahedron split `level` times 1:4 with midpoints pushed to the sphere.
inline TriMesh icosphere(int level, double radius = 1.0) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh m;
  m.positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Vec3& p : m.positions) p.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      return mid[key] = m.vertexCount() - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const Eigen::Vector3i& f : m.triangles) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.insert(next.end(), {{f[0], a, c}, {f[1], b, a}, {f[2], c, b}, {a, b, c}});
    }
    m.triangles = std::move(next);
  }
  for (Vec3& p : m.positions) p *= radius;
  return m;
}

// Grid on a surface of revolution about z, periodic in u (nu columns);
// rows v = 0..nv-1 (closed in v too when closedV). point(u, v) with u, v in
// [0, 1) gives the position. Triangles counter-clockwise seen from outside
// when point(u, v) has outward S_u x S_v.
template <class F>
TriMesh revolvedGrid(int nu, int nv, bool closedV, F point) {
  TriMesh m;
  const int rows = closedV ? nv : nv + 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < nu; ++i) m.positions.push_back(point(double(i) / nu, double(j) / nv));
  auto id = [&](int i, int j) { return (j % rows) * nu + (i % nu); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Torus about z: S(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v).
inline TriMesh torus(double R, double r, int nu, int nv) {
  return revolvedGrid(nu, nv, true, [&](double u, double v) {
    const double a = 2 * M_PI * u, b = 2 * M_PI * v;
    return Vec3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
  });
}

// Open cylinder of radius r about z, z in [0, h].
inline TriMesh cylinder(double r, double h, int nu, int nv) {
  return revolvedGrid(nu, nv, false, [&](double u, double v) {
    const double a = 2 * M_PI * u;
    return Vec3(r * std::cos(a), r * std::sin(a), h * v);
  });
}

// Random triangles over `vertices` points (three distinct indices each):
// plenty of boundary and non-manifold edges, and repeated triangles.
inline TriMesh randomSoup(std::uint32_t seed, int vertices, int triangles) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, vertices - 1);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  TriMesh m;
  for (int i = 0; i < vertices; ++i) m.positions.emplace_back(coord(rng), coord(rng), coord(rng));
  while (m.triangleCount() < triangles) {
    const int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a != b && b != c && c != a) m.triangles.emplace_back(a, b, c);
  }
  return m;
}

inline PolygonMesh polygons(std::vector<Vec3> positions, const std::vector<std::vector<int>>& faces) {
  PolygonMesh m;
  m.positions = std::move(positions);
  for (const auto& f : faces) {
    m.faceSizes.push_back(static_cast<int>(f.size()));
    m.faceIndices.insert(m.faceIndices.end(), f.begin(), f.end());
  }
  return m;
}

// The cube [-1, 1]^3 as 6 outward quads.
inline PolygonMesh cube() {
  return polygons({{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                  {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}});
}

// Regular tetrahedron (vertices of alternate cube corners) and octahedron.
inline PolygonMesh tetrahedron() {
  return polygons({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
}

inline PolygonMesh octahedron() {
  return polygons({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                  {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

inline TriMesh fanTriangulated(const PolygonMesh& p) {
  TriMesh m;
  m.positions = p.positions;
  std::size_t at = 0;
  for (int size : p.faceSizes) {
    for (int k = 1; k + 1 < size; ++k)
      m.triangles.emplace_back(p.faceIndices[at], p.faceIndices[at + k], p.faceIndices[at + k + 1]);
    at += size;
  }
  return m;
}

}  // namespace silimp::test
