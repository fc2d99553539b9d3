#include "plotter/page.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace silimp {
namespace {

struct NamedPage {
  const char* name;
  double w, h;
};
constexpr NamedPage kPages[] = {{"a3", 297, 420},      {"a4", 210, 297},     {"a5", 148, 210}, {"a6", 105, 148},
                                {"letter", 215.9, 279.4}, {"legal", 215.9, 355.6}, {"tabloid", 279.4, 431.8}};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

PageSpec parsePage(const std::string& name) {
  const std::string n = lower(name);
  PageSpec p;
  for (const NamedPage& k : kPages)
    if (n == k.name) {
      p.widthMm = k.w;
      p.heightMm = k.h;
      return p;
    }
  double w = 0, h = 0;
  char unit[4] = {0};
  int used = 0;
  if (std::sscanf(n.c_str(), "%lfx%lf%3[a-z]%n", &w, &h, unit, &used) == 3 && used == static_cast<int>(n.size()) &&
      (std::string(unit) == "mm" || std::string(unit) == "in")) {
    const double k = std::string(unit) == "in" ? 25.4 : 1.0;
    w *= k;
    h *= k;
    if (std::isfinite(w) && std::isfinite(h) && w >= 10.0 && h >= 10.0 && w <= 10000.0 && h <= 10000.0) {
      p.widthMm = w;
      p.heightMm = h;
      return p;
    }
    throw InputError("--page: \"" + name + "\": each side must be between 10 mm and 10 m");
  }
  throw InputError("--page: unknown page \"" + name +
                   "\" (expected a3, a4, a5, a6, letter, legal, tabloid, or WxHmm / WxHin such as 300x200mm)");
}

PageFit fitPage(const PageSpec& page, int pictureWidth, int pictureHeight) {
  PageFit f;
  double w = page.widthMm, h = page.heightMm;
  const bool wide = pictureWidth > pictureHeight;
  const bool turn = page.orientation == Orientation::Auto ? (wide != (w > h)) && pictureWidth != pictureHeight
                                                          : (page.orientation == Orientation::Landscape) != (w > h);
  if (turn && w != h) std::swap(w, h);
  f.widthMm = w;
  f.heightMm = h;
  f.marginMm = page.marginMm;
  const double aw = w - 2 * page.marginMm, ah = h - 2 * page.marginMm;
  if (!(page.marginMm >= 0.0) || !(aw > 1.0) || !(ah > 1.0))
    throw InputError("--page-margin: margins of " + std::to_string(page.marginMm) + " mm leave no room on a " +
                     std::to_string(static_cast<int>(std::lround(w))) + " x " +
                     std::to_string(static_cast<int>(std::lround(h))) + " mm page");
  f.scale = std::min(aw / std::max(1, pictureWidth), ah / std::max(1, pictureHeight));
  f.pictureMm = Vec2(f.scale * pictureWidth, f.scale * pictureHeight);
  f.offset = Vec2(0.5 * (w - f.pictureMm.x()), 0.5 * (h - f.pictureMm.y()));
  return f;
}

}  // namespace silimp
