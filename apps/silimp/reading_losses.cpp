// What reading lost, said the same way by every command that reads a scene.
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/cad_model.hpp"

namespace silimp::cli {

namespace {

std::vector<std::string> readingLosses(const Scene& scene) {
  std::vector<std::string> lines;
  for (const SceneObject& obj : scene.objects) {
    std::string partial;
    int skipped = 0;
    for (const std::string& w : obj.warnings) {
      if (isPartialReadWarning(w)) partial = w;
      skipped += isSkippedFaceWarning(w);
    }
    if (partial.empty() && skipped == 0) continue;
    std::string line = obj.source + ": " + (partial.empty() ? std::string(kPartialReadPrefix) : partial);
    if (skipped > 0)
      line += std::string(partial.empty() ? "" : "; ") + std::to_string(skipped) + (skipped == 1 ? " face" : " faces") +
              " skipped (silimp info lists why)";
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

std::vector<std::string> reportReadingLosses(const Scene& scene, bool strict) {
  std::vector<std::string> lines = readingLosses(scene);
  if (strict && !lines.empty()) throw InputError(lines.front() + " (--strict)");
  for (const std::string& l : lines) std::cerr << "silimp: warning: " << l << "\n";
  return lines;
}

void addStrictOption(CLI::App& sub, bool& strict) {
  sub.add_flag("--strict", strict,
               "A file read only in part (entities that could not be parsed, faces skipped, mesh faces "
               "dropped) is an error "
               "(exit status 2) instead of a warning");
}

}  // namespace silimp::cli
