#include "io/surface_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/json_text.hpp"
#include "io/text_file.hpp"
#include "io/trim_orientation.hpp"
#include "io/units.hpp"
#include "nurbs/construct.hpp"

namespace silimp {
namespace {

using json = nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& why) { throw InputError(where + ": " + why); }

const json& need(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) fail(where, std::string("missing \"") + key + "\"");
  return j.at(key);
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) fail(where, "expected a number, got " + std::string(j.type_name()));
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(where, "number is not finite");
  return x;
}

double numberOr(const json& j, const char* key, double fallback, const std::string& where) {
  return j.contains(key) ? number(j.at(key), where + "." + key) : fallback;
}

int integer(const json& j, const std::string& where) {
  if (!j.is_number_integer()) fail(where, "expected an integer");
  return j.get<int>();
}

std::vector<double> numbers(const json& j, const std::string& where) {
  if (!j.is_array()) fail(where, "expected an array of numbers");
  std::vector<double> v;
  v.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number(j[i], where + "[" + std::to_string(i) + "]"));
  return v;
}

template <int D>
Eigen::Matrix<double, D, 1> point(const json& j, const std::string& where) {
  const auto v = numbers(j, where);
  if (v.size() != D) fail(where, "expected " + std::to_string(D) + " coordinates, got " + std::to_string(v.size()));
  Eigen::Matrix<double, D, 1> p;
  for (int k = 0; k < D; ++k) p[k] = v[k];
  return p;
}

Vec3 vec3Or(const json& j, const char* key, const Vec3& fallback, const std::string& where) {
  return j.contains(key) ? point<3>(j.at(key), where + "." + key) : fallback;
}

NurbsCurve2 parseCurve2(const json& j, const std::string& where) {
  const int degree = integer(need(j, "degree", where), where + ".degree");
  const auto knots = numbers(need(j, "knots", where), where + ".knots");
  const json& P = need(j, "poles", where);
  if (!P.is_array()) fail(where + ".poles", "expected an array");
  std::vector<Vec2> poles;
  for (std::size_t i = 0; i < P.size(); ++i) poles.push_back(point<2>(P[i], where + ".poles[" + std::to_string(i) + "]"));
  std::vector<double> w;
  if (j.contains("weights")) w = numbers(j.at("weights"), where + ".weights");
  try {
    return NurbsCurve2(degree, knots, poles, w);
  } catch (const InputError& e) {
    fail(where, e.what());
  }
}

// A loop is an array of curves, or {"polygon": [[u,v], ...]} (closed).
std::vector<TrimCurve> parseLoop(const json& j, const std::string& where) {
  std::vector<TrimCurve> curves;
  if (j.is_object() && j.contains("polygon")) {
    const json& P = j.at("polygon");
    if (!P.is_array() || P.size() < 3) fail(where + ".polygon", "needs at least 3 points");
    std::vector<Vec2> pts;
    for (std::size_t i = 0; i < P.size(); ++i) pts.push_back(point<2>(P[i], where + ".polygon[" + std::to_string(i) + "]"));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec2& a = pts[i];
      const Vec2& b = pts[(i + 1) % pts.size()];
      if ((a - b).norm() == 0.0) continue;
      curves.push_back(TrimCurve{lineSegment2(a, b)});
    }
    return curves;
  }
  if (!j.is_array() || j.empty()) fail(where, "a trim loop is a non-empty array of curves or {\"polygon\": [...]}");
  for (std::size_t i = 0; i < j.size(); ++i)
    curves.push_back(TrimCurve{parseCurve2(j[i], where + "[" + std::to_string(i) + "]")});
  // Consecutive curves must meet.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c0 = curves[i].curve;
    const auto& c1 = curves[(i + 1) % curves.size()].curve;
    const Vec2 end = c0.point(c0.domain().second), start = c1.point(c1.domain().first);
    if ((end - start).norm() > 1e-6 * (1.0 + end.norm()))
      fail(where, "curve " + std::to_string(i) + " does not end where the next begins");
  }
  return curves;
}

NurbsSurface parseNurbs(const json& j, const std::string& where) {
  const json& deg = need(j, "degree", where);
  if (!deg.is_array() || deg.size() != 2) fail(where + ".degree", "expected [p, q]");
  const int p = integer(deg[0], where + ".degree[0]"), q = integer(deg[1], where + ".degree[1]");
  const json& kn = need(j, "knots", where);
  if (!kn.is_array() || kn.size() != 2) fail(where + ".knots", "expected [u knots, v knots]");
  auto ku = numbers(kn[0], where + ".knots[0]");
  auto kv = numbers(kn[1], where + ".knots[1]");
  const json& P = need(j, "poles", where);
  if (!P.is_array() || P.empty() || !P[0].is_array()) fail(where + ".poles", "expected rows of [x,y,z] points");
  const int nU = static_cast<int>(P.size()), nV = static_cast<int>(P[0].size());
  std::vector<Vec3> poles;
  poles.reserve(static_cast<std::size_t>(nU) * nV);
  for (int i = 0; i < nU; ++i) {
    const std::string row = where + ".poles[" + std::to_string(i) + "]";
    if (!P[i].is_array() || static_cast<int>(P[i].size()) != nV) fail(row, "rows must all have " + std::to_string(nV) + " poles");
    for (int k = 0; k < nV; ++k) poles.push_back(point<3>(P[i][k], row + "[" + std::to_string(k) + "]"));
  }
  std::vector<double> w;
  if (j.contains("weights")) {
    const json& W = j.at("weights");
    if (!W.is_array() || static_cast<int>(W.size()) != nU) fail(where + ".weights", "expected " + std::to_string(nU) + " rows");
    for (int i = 0; i < nU; ++i) {
      auto row = numbers(W[i], where + ".weights[" + std::to_string(i) + "]");
      if (static_cast<int>(row.size()) != nV) fail(where + ".weights[" + std::to_string(i) + "]", "expected " + std::to_string(nV) + " weights");
      w.insert(w.end(), row.begin(), row.end());
    }
  }
  try {
    NurbsSurface s(p, q, std::move(ku), std::move(kv), nU, nV, poles, w);
    if (j.contains("periodic")) {
      const json& per = j.at("periodic");
      if (!per.is_array() || per.size() != 2 || !per[0].is_boolean() || !per[1].is_boolean())
        fail(where + ".periodic", "expected [bool, bool]");
      s.setPeriodic(per[0].get<bool>(), per[1].get<bool>());
    }
    return s;
  } catch (const InputError& e) {
    fail(where, e.what());
  }
}

NurbsSurface parseBuiltin(const json& j, const std::string& where) {
  const std::string type = j.at("type").get<std::string>();
  const Vec3 c = vec3Or(j, "center", Vec3::Zero(), where);
  auto positive = [&](const char* key, double fallback) {
    const double x = numberOr(j, key, fallback, where);
    if (!(x > 0.0)) fail(where + "." + key, "must be positive");
    return x;
  };
  if (type == "sphere") return sphere(c, positive("radius", 1.0));
  if (type == "torus") {
    const double R = positive("major", 2.0), r = positive("minor", 0.5);
    return torus(c, R, r);
  }
  if (type == "cylinder") {
    const double h = positive("height", 2.0);
    return cylinder(c, positive("radius", 1.0), 0.0, h);
  }
  if (type == "cone") {
    const double r0 = numberOr(j, "radius0", 1.0, where), r1 = numberOr(j, "radius1", 0.0, where);
    if (r0 < 0.0 || r1 < 0.0 || (r0 == 0.0 && r1 == 0.0)) fail(where, "cone radii must be >= 0, not both 0");
    return cone(c, r0, r1, 0.0, positive("height", 2.0));
  }
  if (type == "saddle") return saddle(numberOr(j, "a", 0.5, where)).transformed(Eigen::Affine3d(Eigen::Translation3d(c)));
  if (type == "plane") {
    const double sx = positive("width", 2.0) / 2, sy = positive("depth", 2.0) / 2;
    return bilinear(c + Vec3(-sx, -sy, 0), c + Vec3(sx, -sy, 0), c + Vec3(-sx, sy, 0), c + Vec3(sx, sy, 0));
  }
  fail(where + ".type", "unknown surface type \"" + type + "\" (sphere, torus, cylinder, cone, saddle, plane)");
}

}  // namespace

Face parseFace(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "a face is a JSON object");
  Face face;
  std::shared_ptr<NurbsSurface> surf;
  if (j.contains("type")) {
    if (!j.at("type").is_string()) fail(where + ".type", "expected a string");
    surf = std::make_shared<NurbsSurface>(parseBuiltin(j, where));
  } else {
    surf = std::make_shared<NurbsSurface>(parseNurbs(j, where));
  }
  face.surface = surf;
  if (j.contains("name")) {
    if (!j.at("name").is_string()) fail(where + ".name", "expected a string");
    face.name = j.at("name").get<std::string>();
  }
  if (j.contains("reversed")) {
    if (!j.at("reversed").is_boolean()) fail(where + ".reversed", "expected true or false");
    face.reversed = j.at("reversed").get<bool>();
  }
  if (j.contains("color")) {
    const Vec3 c = point<3>(j.at("color"), where + ".color");
    if (c.minCoeff() < 0.0 || c.maxCoeff() > 1.0) fail(where + ".color", "components must lie in [0, 1]");
    face.color = c;
  }
  if (j.contains("trim")) {
    const json& T = j.at("trim");
    if (!T.is_array()) fail(where + ".trim", "expected an array of loops");
    const double tol = 1e-4 * std::max(surf->bounds().diagonal(), 1e-12);
    std::vector<TrimLoop> loops;
    for (std::size_t l = 0; l < T.size(); ++l) {
      TrimLoop loop;
      loop.curves = parseLoop(T[l], where + ".trim[" + std::to_string(l) + "]");
      loop.polyline = loopPolyline(loop.curves, *surf, tol);
      orientLoop(loop, l == 0);  // the first loop is the outer one (classification is even-odd either way)
      loops.push_back(std::move(loop));
    }
    if (!loops.empty()) face.trim = std::make_shared<Trim>(std::move(loops), tol);
  }
  return face;
}

SurfaceFile parseSurfaceFile(const std::string& text, const std::string& path) {
  const json j = parseJsonText(text, path);
  try {
    SurfaceFile f;
    if (j.is_object() && j.contains("unit")) {
      if (!j.at("unit").is_string()) fail("unit", "expected a string");
      const std::string name = j.at("unit").get<std::string>();
      const LengthUnitRow* unit = findLengthUnit(name);
      if (!unit) fail("unit", unknownLengthUnit(name));
      f.unit = unit->name;
    }
    const json& faces = need(j, "faces", "surface file");
    if (!faces.is_array() || faces.empty()) fail("faces", "expected a non-empty array");
    for (std::size_t i = 0; i < faces.size(); ++i) {
      f.faces.push_back(parseFace(faces[i], "face " + std::to_string(i)));
      f.faces.back().sourceIndex = static_cast<int>(i);
    }
    return f;
  } catch (const InputError& e) {
    rethrowWithFile(path, e);
  } catch (const json::exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

SurfaceFile readSurfaceFile(const std::string& path) {
  return parseSurfaceFile(readTextFile(path), path);
}

namespace {

template <int D>
json pointJson(const Eigen::Matrix<double, D, 1>& p) {
  json a = json::array();
  for (int k = 0; k < D; ++k) a.push_back(p[k]);
  return a;
}

json curveJson(const NurbsCurve2& c) {
  json j{{"degree", c.degree()}, {"knots", c.knots()}};
  json P = json::array(), W = json::array();
  for (int i = 0; i < c.poleCount(); ++i) {
    P.push_back(pointJson<2>(c.pole(i)));
    W.push_back(c.weight(i));
  }
  j["poles"] = P;
  if (c.rational()) j["weights"] = W;
  return j;
}

}  // namespace

json faceToJson(const Face& face) {
  const NurbsSurface* s = face.nurbs();
  if (!s) throw std::invalid_argument("faceToJson: only NURBS faces have a native form");
  json j;
  if (!face.name.empty()) j["name"] = face.name;
  j["degree"] = {s->degreeU(), s->degreeV()};
  j["knots"] = {s->knotsU(), s->knotsV()};
  json P = json::array(), W = json::array();
  for (int i = 0; i < s->nU(); ++i) {
    json row = json::array(), wrow = json::array();
    for (int k = 0; k < s->nV(); ++k) {
      row.push_back(pointJson<3>(s->pole(i, k)));
      wrow.push_back(s->weight(i, k));
    }
    P.push_back(row);
    W.push_back(wrow);
  }
  j["poles"] = P;
  if (s->rational()) j["weights"] = W;
  if (s->periodicU() || s->periodicV()) j["periodic"] = {s->periodicU(), s->periodicV()};
  if (face.reversed) j["reversed"] = true;
  if (face.color) j["color"] = pointJson<3>(*face.color);
  if (face.trim) {
    json T = json::array();
    for (const TrimLoop& loop : face.trim->loops()) {
      json L = json::array();
      for (const TrimCurve& c : loop.curves) L.push_back(curveJson(c.curve));
      T.push_back(L);
    }
    j["trim"] = T;
  }
  return j;
}

std::string surfaceFileToJson(const SurfaceFile& file) {
  json j{{"format", "silimp-surfaces"}, {"version", 1}, {"unit", file.unit}};
  json F = json::array();
  for (const Face& f : file.faces) F.push_back(faceToJson(f));
  j["faces"] = F;
  return j.dump(1) + "\n";
}

}  // namespace silimp
