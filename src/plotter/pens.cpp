#include "plotter/pens.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "scene/colour.hpp"

namespace silimp {
namespace {

constexpr int kMaxPen = 8;  // HPGL's usual carousel

int penNumber(const std::string& text, const char* option) {
  int n = 0, used = 0;
  if (std::sscanf(text.c_str(), "%d%n", &n, &used) != 1 || used != static_cast<int>(text.size()) || n < 1 ||
      n > kMaxPen)
    throw InputError(std::string(option) + ": pen \"" + text + "\" is not a number from 1 to 8");
  return n;
}

Pen* find(PenTable& t, int number) {
  for (Pen& p : t.pens)
    if (p.number == number) return &p;
  return nullptr;
}

void addPen(PenTable& t, const Pen& pen) {
  if (Pen* p = find(t, pen.number)) {
    *p = pen;
    return;
  }
  t.pens.push_back(pen);
  std::sort(t.pens.begin(), t.pens.end(), [](const Pen& a, const Pen& b) { return a.number < b.number; });
}

}  // namespace

const Pen& PenTable::pen(int number) const {
  for (const Pen& p : pens)
    if (p.number == number) return p;
  throw InputError("pen " + std::to_string(number) + " is not defined");
}

PenTable defaultPens() {
  PenTable t;
  t.pens = {{1, 0.5, {0, 0, 0}}, {2, 0.3, {0, 0, 0}}, {3, 0.3, {0.3, 0.3, 0.3}}, {4, 0.3, {0.55, 0.55, 0.55}}};
  auto set = [&](StrokeKind k, int pen) { t.kindPen[static_cast<int>(k)] = pen; };
  set(StrokeKind::Silhouette, 1);
  set(StrokeKind::Boundary, 1);
  set(StrokeKind::Crease, 1);
  set(StrokeKind::Suggestive, 2);
  set(StrokeKind::Ridge, 2);
  set(StrokeKind::Valley, 2);
  set(StrokeKind::Isocline, 2);
  set(StrokeKind::Curvature, 2);
  set(StrokeKind::Isoparametric, 2);
  set(StrokeKind::Orthocline, 3);
  t.hiddenPen = 4;
  return t;
}

void setPen(PenTable& table, const std::string& spec) {
  const std::string bad = "--pen: \"" + spec + "\": expected N:WIDTH or N:WIDTH:#RRGGBB (pen 1 to 8, width in mm)";
  const std::size_t a = spec.find(':');
  if (a == std::string::npos) throw InputError(bad);
  const std::size_t b = spec.find(':', a + 1);
  Pen pen;
  pen.number = penNumber(spec.substr(0, a), "--pen");
  const std::string width = spec.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
  double w = 0;
  int used = 0;
  if (std::sscanf(width.c_str(), "%lf%n", &w, &used) != 1 || used != static_cast<int>(width.size()))
    throw InputError(bad);
  if (!(w >= 0.05 && w <= 20.0)) throw InputError("--pen: \"" + spec + "\": width must be between 0.05 and 20 mm");
  pen.widthMm = w;
  if (b != std::string::npos) {
    const std::optional<Vec3> c = parseColour(spec.substr(b + 1));
    if (!c) throw InputError(bad);
    pen.color = rgbOf(*c);
  }
  addPen(table, pen);
}

void mapPens(PenTable& table, const std::string& spec) {
  std::istringstream in(spec);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--pen-map: \"" + item + "\": expected KIND=PEN");
    const std::string kind = item.substr(0, eq);
    const int n = penNumber(item.substr(eq + 1), "--pen-map");
    if (!find(table, n)) addPen(table, Pen{n, 0.3, {0, 0, 0}});
    if (kind == "hidden") {
      table.hiddenPen = n;
      continue;
    }
    const std::optional<StrokeKind> k = strokeKindNamed(kind);
    if (!k) throw InputError("--pen-map: unknown stroke kind \"" + kind + "\" (expected " + strokeKindNames() + ", hidden)");
    table.kindPen[static_cast<int>(*k)] = n;
  }
}

}  // namespace silimp
