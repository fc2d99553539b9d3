// What every fuzz harness shares: inputs that need a file name get one, and
// what a reader returns is checked (finite geometry, indices in range). A
// failed check aborts, so libFuzzer keeps the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/trimesh.hpp"
#include "nurbs/face.hpp"

namespace silimp::fuzz {

std::string_view text(const std::uint8_t* data, std::size_t size);

// Writes the input to this process's own temporary file NAME (the same
// path each time: a harness runs one input at a time) and returns its path.
std::string inputFile(const std::string& name, std::string_view bytes);

// A folder of this process's own that holds nothing.
const std::string& emptyFolder();

// Aborts with `what` on stderr.
[[noreturn]] void fail(const std::string& what);

// Each face evaluates to finite points and normals at its domain's corners
// and centre.
void checkFaces(const std::vector<Face>& faces);
// Finite positions, triangle corners that exist.
void checkMesh(const TriMesh& mesh);

}  // namespace silimp::fuzz
