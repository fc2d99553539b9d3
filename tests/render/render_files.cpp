#include "render_files.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sys/wait.h>

#include "support/test_support.hpp"

namespace silimp::test {

std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(binaryPath("tests/scratch")) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

std::pair<int, int> pngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24];
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return {-1, -1};
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (int k = 0; k < 8; ++k)
    if (h[k] != sig[k]) return {-1, -1};
  if (h[12] != 'I' || h[13] != 'H' || h[14] != 'D' || h[15] != 'R') return {-1, -1};
  auto be32 = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
  return {be32(16), be32(20)};
}

int run(const std::string& command) {
  const int st = std::system(command.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

bool haveTool(const std::string& name) { return run("command -v " + name + " >/dev/null 2>&1") == 0; }

bool svgRenders(const std::string& path) {
  const std::string out = path + ".check.png";
  const bool ok = run("rsvg-convert '" + path + "' -o '" + out + "' 2>/dev/null") == 0 && pngSize(out).first > 0;
  std::filesystem::remove(out);
  return ok;
}

bool pdfRenders(const std::string& path) {
  const std::string out = path + ".check";
  const bool ok = run("pdftoppm -r 18 -png -singlefile '" + path + "' '" + out + "' 2>/dev/null") == 0 &&
                  pngSize(out + ".png").first > 0;
  std::filesystem::remove(out + ".png");
  return ok;
}

bool xmlWellFormed(const std::string& path) { return run("xmllint --noout '" + path + "' 2>/dev/null") == 0; }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace silimp::test
