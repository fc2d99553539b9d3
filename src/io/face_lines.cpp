#include "io/face_lines.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "io/text_file.hpp"

namespace silimp {

std::vector<FaceLine> parseFaceLines(std::string_view text, const std::string& path, int count, const std::string& shape) {
  std::vector<FaceLine> out;
  std::istringstream in{std::string(text)};
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream words(line);
    FaceLine f;
    f.line = lineNo;
    f.values.resize(static_cast<std::size_t>(count));
    bool ok = static_cast<bool>(words >> f.face);
    for (double& v : f.values) ok = ok && (words >> v) && std::isfinite(v);
    std::string rest;
    if (!ok || (words >> rest)) throw InputError(path + ":" + std::to_string(lineNo) + ": expected \"" + shape + "\"");
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<FaceLine> readFaceLines(const std::string& path, int count, const std::string& shape) {
  return parseFaceLines(readTextFile(path), path, count, shape);
}

}  // namespace silimp
