// Uniform N x N grid tessellation of a parametric surface (two triangles a
// cell), welded where the surface closes or collapses, so that Theorem 1
// (paper §2.1) can be compared with the analytic importance of §2.2.
#pragma once

#include <array>
#include <vector>

#include "mesh/trimesh.hpp"
#include "nurbs/parametric.hpp"

namespace silimp {

// Cell (i, j) spans [u_i, u_i+1] x [v_j, v_j+1]; its triangles are
// A = (i,j) (i+1,j) (i+1,j+1) and B = (i,j) (i+1,j+1) (i,j+1), counter-clockwise
// in (u,v), so their normals follow S_u x S_v. Grid vertices are merged where
// the surface closes on itself (periodic seams: opposite boundary lines that
// coincide in 3-D) or where a boundary line collapses to a point (poles,
// apexes); triangles that lose a corner to the merge are dropped. The mesh is
// then what a user would build: closed across seams, a fan at each pole.
struct GridTessellation {
  TriMesh mesh;
  int n = 0;
  Domain domain;
  bool wrapU = false, wrapV = false;                    // seams joined
  std::vector<Eigen::Vector2i> cell;                    // per triangle: its cell (i, j)
  std::vector<std::array<Eigen::Vector2i, 3>> corners;  // per triangle: grid indices of its corners
  double du() const { return domain.width() / n; }
  double dv() const { return domain.height() / n; }
  Vec2 param(const Eigen::Vector2i& ij) const;  // (u, v) of a grid index
};

GridTessellation tessellateGrid(const ParametricSurface& s, int n);

}  // namespace silimp
