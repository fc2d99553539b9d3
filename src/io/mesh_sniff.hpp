// Recognising mesh files (PLY, OFF, STL, OBJ) by their first bytes, so that
// file names do not decide how a file is read. Plumbing.
#pragma once

#include <cstdint>
#include <string>

namespace silimp {

// "ply" alone on the first line.
bool isPlyHead(const std::string& head);

// The triangle count in a binary STL's header (`head` holds at least 84 bytes).
std::uint32_t binaryStlTriangleCount(const std::string& head);
// A binary STL is an 80-byte header, a triangle count and 50 bytes a triangle.
bool binaryStlSizeMatches(const std::string& head, std::uint64_t size);

// True when the file looks like a mesh readMesh takes: by content first
// ("ply" magic, an OFF keyword, "solid", a binary STL whose size matches its
// triangle count, OBJ "v " lines), else by extension (.obj .ply .stl .off),
// so that a damaged file with a mesh extension still reaches readMesh for a
// precise error. `head` holds the file's first bytes (at least 84 for the
// binary STL test).
bool looksLikeMesh(const std::string& path, const std::string& head);

}  // namespace silimp
