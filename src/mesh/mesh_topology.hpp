// Adjacency of a triangle mesh: unique edges, edge -> faces, triangle -> edges
// and neighbours, vertex -> triangles. Theorem 1 (paper §2.1) needs each edge's two faces.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/trimesh.hpp"

namespace silimp {

// How many triangles use an edge: 1 boundary, 2 manifold, more non-manifold.
enum class EdgeKind : std::uint8_t { Boundary = 1, Manifold = 2, NonManifold = 3 };

// Built once by buildTopology, then read-only (safe to share across threads).
// Every list is in a canonical order, so the result does not depend on the
// number of threads.
struct MeshTopology {
  // Unique undirected edges (a, b) with a < b, sorted by (a, b).
  std::vector<Eigen::Vector2i> edges;
  // Triangles of edge e: edgeFaces[edgeFaceStart[e] .. edgeFaceStart[e + 1]),
  // in increasing order (so a non-manifold edge lists its extra faces after
  // the first two).
  std::vector<int> edgeFaceStart;
  std::vector<int> edgeFaces;
  std::vector<EdgeKind> edgeKind;
  // Edge k of triangle t joins its corners k and (k + 1) % 3.
  std::vector<Eigen::Vector3i> triangleEdges;
  // The triangle across edge k of t; -1 on boundary and non-manifold edges.
  std::vector<Eigen::Vector3i> neighbors;
  // Triangles using vertex v: vertexTriangles[vertexTriangleStart[v] ..
  // vertexTriangleStart[v + 1]), in increasing order.
  std::vector<int> vertexTriangleStart;
  std::vector<int> vertexTriangles;
  int boundaryEdgeCount = 0;
  int nonManifoldEdgeCount = 0;

  int edgeCount() const { return static_cast<int>(edges.size()); }
  std::span<const int> facesOf(int e) const {
    return {edgeFaces.data() + edgeFaceStart[e], static_cast<std::size_t>(edgeFaceStart[e + 1] - edgeFaceStart[e])};
  }
  std::span<const int> trianglesAround(int v) const {
    return {vertexTriangles.data() + vertexTriangleStart[v],
            static_cast<std::size_t>(vertexTriangleStart[v + 1] - vertexTriangleStart[v])};
  }
  bool isBoundary(int e) const { return edgeKind[e] == EdgeKind::Boundary; }
  bool isNonManifold(int e) const { return edgeKind[e] == EdgeKind::NonManifold; }
  bool closedManifold() const { return boundaryEdgeCount == 0 && nonManifoldEdgeCount == 0; }
};

struct TopologyOptions {
  // Build vertexTriangleStart / vertexTriangles (the corner sort is done
  // either way; this only saves writing them out).
  // Without them they stay empty and trianglesAround() must not be called;
  // Theorem 1 on edges needs only the edge tables.
  bool vertexTriangles = true;
};

// Builds the adjacency with one stable counting sort of the corners by
// vertex, from which each vertex gathers the edges to its larger neighbours;
// parallel over fixed index chunks, big arrays on huge pages (core/memory).
// Linear in the mesh size; no hashing. Throws InputError when the mesh fails
// validateMesh's index checks (out of range or repeated within a triangle).
MeshTopology buildTopology(const TriMesh& mesh, const TopologyOptions& options = {});

}  // namespace silimp
