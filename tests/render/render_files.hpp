// File checks for the render tests: a scratch folder, whether external tools
// (rsvg-convert, pdftoppm, xmllint) accept an SVG or PDF, their rasterised
// pictures, and PNG pixels read back (PNG size: support/test_support.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "support/test_support.hpp"

namespace silimp::test {

// An empty folder under the build tree for one test.
std::filesystem::path scratchDir(const std::string& name);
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

// A picture's grey levels (0 black .. 255 white, composited on white), row by row.
struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> v;
  int at(int x, int y) const { return v[static_cast<std::size_t>(y) * width + x]; }
};
// Reads a PNG through Cairo's decoder (width 0 if it cannot).
GrayImage readPng(const std::string& path);
// rsvg-convert's / pdftoppm's (at 72 dpi: one pixel per point) rendering of
// the file as a PNG at `png`; false if the tool fails.
bool rasteriseSvg(const std::string& svg, const std::string& png);
bool rasterisePdf(const std::string& pdf, const std::string& png);

}  // namespace silimp::test

// Fails the test when an external checking tool is missing: a check that
// cannot run must not pass (scripts/setup.sh installs librsvg2-bin and
// poppler-utils).
#define SILIMP_NEED_TOOL(name)                                                                    \
  do {                                                                                            \
    if (!::silimp::test::haveTool(name))                                                          \
      FAIL() << "needs " << (name) << " on PATH (scripts/setup.sh installs librsvg2-bin and poppler-utils)"; \
  } while (0)
