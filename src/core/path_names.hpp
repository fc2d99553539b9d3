// File-name parts shared by every layer that picks a format by extension.
// Plumbing; header-only.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace silimp {

// The path's extension with its dot, in lower case ("" when there is none).
inline std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace silimp
