// Reading mesh files (OBJ, PLY ASCII/binary with faces or triangle strips,
// STL ASCII/binary, OFF) through Assimp into one TriMesh, or into the polygon
// mesh a subdivision surface starts from. Plumbing for paper §2.1 and §2.2.
#pragma once

#include <string>
#include <vector>

#include "mesh/polygon_mesh.hpp"
#include "mesh/trimesh.hpp"

namespace silimp {

// Reads every mesh in the file and merges them into one triangle mesh:
// polygons triangulated by Assimp (TriMesh::polygonSizes then records the
// source polygons when any was not a triangle), vertices welded by position
// (STL shares none; pieces of an OBJ with several materials are joined too),
// normals, texture coordinates and colours ignored, points and lines
// dropped, unreferenced vertices dropped (vertex numbering is therefore the
// reader's, not the file's). Faces that repeat a vertex after welding are
// dropped with a line in *warnings.
// Throws InputError "<file>: <problem>" for a file that cannot be opened or
// read, is empty, damaged or truncated (where the format allows telling:
// PLY, OFF and STL carry counts, OBJ does not), holds a non-finite coordinate
// or an index out of range, or has no triangles.
TriMesh readMesh(const std::string& path, std::vector<std::string>* warnings = nullptr);

// The same file's polygons, untriangulated (a subdivision control mesh), with
// the same welding, dropping and errors as readMesh.
PolygonMesh readPolygonMesh(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace silimp
