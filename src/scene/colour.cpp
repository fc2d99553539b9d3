#include "scene/colour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace silimp {

std::optional<Vec3> parseColour(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  const auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  Vec3 rgb;
  for (int i = 0; i < 3; ++i) {
    const int hi = digit(text[1 + 2 * i]), lo = digit(text[2 + 2 * i]);
    if (hi < 0 || lo < 0) return std::nullopt;
    rgb[i] = (16 * hi + lo) / 255.0;
  }
  return rgb;
}

std::string colourText(const Vec3& rgb) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(rgb.x()), byte(rgb.y()), byte(rgb.z()));
  return buf;
}

}  // namespace silimp
