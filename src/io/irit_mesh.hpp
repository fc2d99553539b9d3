// IRIT's POLYGONs (each listing its own vertices) as one triangle mesh.
// Plumbing for io/irit_reader (paper §2.1 polygonal input).
#pragma once

#include <string>
#include <vector>

#include "io/raw_polygons.hpp"
#include "mesh/trimesh.hpp"

namespace silimp {

// Welds exactly coincident positions, then cuts each polygon into
// triangles from its first vertex in the file's order (exact for convex
// polygons; a line in `warnings` counts the others). Empty when welding
// left no polygon. Throws InputError on what validateMesh refuses.
TriMesh polygonsToMesh(RawPolygons polygons, std::vector<std::string>& warnings);

}  // namespace silimp
