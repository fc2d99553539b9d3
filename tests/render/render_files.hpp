// File checks for the render tests: a scratch folder, PNG size from the IHDR
// chunk, and whether external tools (rsvg-convert, pdftoppm, xmllint)
// accept an SVG or PDF.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

namespace silimp::test {

// An empty folder under the build tree for one test.
std::filesystem::path scratchDir(const std::string& name);
// Width and height from a PNG's IHDR chunk ({-1, -1} if it is not a PNG).
std::pair<int, int> pngSize(const std::string& path);
// Runs a shell command, returns its exit status.
int run(const std::string& command);
// Whether a program is on PATH.
bool haveTool(const std::string& name);
// rsvg-convert turns the SVG into a PNG / pdftoppm rasterises the PDF.
bool svgRenders(const std::string& path);
bool pdfRenders(const std::string& path);
// xmllint finds the SVG well-formed.
bool xmlWellFormed(const std::string& path);
std::string readFile(const std::string& path);

}  // namespace silimp::test

// Skips the test visibly when an external checking tool is missing.
#define SILIMP_NEED_TOOL(name) \
  do {                         \
    if (!::silimp::test::haveTool(name)) GTEST_SKIP() << "needs " << (name) << " on PATH"; \
  } while (0)
