// The files `silimp importance --maps` writes: a face's importance map as an
// image (paper §3: "an importance texture map usable by any renderer") and
// a mesh's Theorem 1 values per vertex and triangle (PLY or CSV).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "mesh/trimesh.hpp"

// Channels come in as spans so that io needs nothing from importance/
// (docs/architecture.md: io and importance are siblings).
namespace silimp {

enum class MapFileFormat { Exr, Tiff, Png };

// A face's map: width x height texels, row r at v = v0 + (r + 0.5) dv; each
// channel holds width * height values, row by row.
struct FaceMapTexels {
  int width = 0, height = 0;
  std::span<const float> paper, exact, intrinsic;  // raw values of the three methods
  std::span<const float> normalized, coverage;     // in [0, 1]
};

// ".exr", ".tif", ".png".
const char* mapFileExtension(MapFileFormat format);
// What the image rows and channels hold (for the index file).
const char* mapFileLayout(MapFileFormat format);

// Writes the map with its top row at v = v1: EXR and TIFF as float channels
// paper, exact, intrinsic, mask (coverage); PNG as 16-bit Y (normalized) and
// A (coverage). Atomically; InputError naming the file when it fails.
void writeFaceMap(const std::string& path, const FaceMapTexels& map, MapFileFormat format);

// A mesh's values: per vertex and per triangle of `mesh`.
struct MeshValues {
  std::span<const float> vertex, vertexNormalized;
  std::span<const float> triangle, triangleNormalized, seedWeight;
};

enum class MeshValueFormat { Ply, Csv };

// Writes STEM.ply (positions, faces and the values as properties) or
// STEM_vertices.csv and STEM_triangles.csv into `dir`, atomically, and
// returns the names of the files written.
std::vector<std::string> writeMeshValues(const std::string& dir, const std::string& stem, const TriMesh& mesh,
                                         const MeshValues& values, MeshValueFormat format);

}  // namespace silimp
