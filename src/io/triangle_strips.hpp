// PLY triangle strips, read around Assimp 5.2's strip bug (assimp#6296:
// only one triangle survives): the strips element is renamed to faces so
// that Assimp reads each strip as one polygon, and the strips are decoded
// here. Plumbing for the mesh reader.
#pragma once

#include <string>

#include "io/ply_header.hpp"
#include "io/raw_polygons.hpp"

namespace silimp {

// True when the PLY holds triangle strips ("element tristrips"). Throws
// InputError "<file>: ..." when it holds faces too.
bool plyHasStrips(const std::string& path, const PlyHeader& header);

// The whole file `bytes` with "element tristrips" renamed to "element face".
std::string plyStripsAsFaces(const std::string& path, const PlyHeader& header, std::string bytes);

// Decodes one strip (`count` indices into `vertexCount` vertices numbered
// from `base` in `out`; -1 restarts) into triangles, alternating the winding
// so that all face the same way. Degenerate triangles, which strips use as
// joints, are skipped. Throws InputError "<file>: triangle strip N has ...".
void appendStripTriangles(const std::string& path, unsigned strip, const unsigned* indices, unsigned count,
                          unsigned vertexCount, int base, RawPolygons& out);

}  // namespace silimp
