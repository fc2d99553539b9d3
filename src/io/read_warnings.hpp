// How readers word the warnings that commands count: faces of a file not
// drawn, and files read only in part. Warnings reach scenes as text
// (SceneObject::warnings); these are the forms that carry meaning.
#pragma once

#include <string_view>

namespace silimp {

// A warning about a face of the file that is not drawn at all ("face N
// ('name'): skipped (why)"), as opposed to a repair or a repeated face
// (drawn once): how commands count the faces missing from a drawing.
inline bool isSkippedFaceWarning(std::string_view w) {
  return w.substr(0, 5) == "face " && w.find(": skipped (") != std::string_view::npos;
}

// The warning that says a file was read only in part: what the file holds
// that gives no geometry, counted by the reader ("read only in part: 26 of 45
// faces in the file could not be read", "read only in part: dropped 2 of 90
// faces (2 repeat a vertex)").
inline constexpr std::string_view kPartialReadPrefix = "read only in part: ";
inline bool isPartialReadWarning(std::string_view w) { return w.substr(0, kPartialReadPrefix.size()) == kPartialReadPrefix; }

}  // namespace silimp
