// Joining the pieces of a mesh file: exactly coincident positions become one
// vertex (STL shares none; an OBJ with several materials comes in pieces).
// Plumbing for the mesh reader.
#pragma once

#include <string>
#include <vector>

#include "io/raw_polygons.hpp"

namespace silimp {

// Welds exactly coincident positions when `weld`, then drops faces that
// repeat a vertex (the record of source polygons is then invalid) and
// vertices no face uses, keeping the others in order. Faces dropped, and the
// points and lines left out before, are one partial-read line in *warnings.
void weldAndCompact(RawPolygons& raw, bool weld, std::vector<std::string>* warnings);

}  // namespace silimp
