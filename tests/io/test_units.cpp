// One table of length units (io/units.hpp), read the same way everywhere: the
// scene and surface JSON "unit", the names OCCT's writers take, and the unit
// OCCT reports for a STEP or IGES file written in it. Letter case never matters.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad/occt_units.hpp"
#include "io/scene_json.hpp"
#include "io/surface_json.hpp"
#include "io/units.hpp"
#include "nurbs/construct.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

// Every spelling a row accepts, and each in upper case and capitalised.
std::vector<std::string> spellings(const LengthUnitRow& u) {
  std::vector<std::string> out;
  std::istringstream in(u.aliases);
  std::string a;
  while (std::getline(in, a, '|')) {
    if (a.empty()) continue;
    std::string upper = a, capital = a;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    capital[0] = upper[0];
    out.insert(out.end(), {a, upper, capital});
  }
  return out;
}

// A scene and a surface file naming the unit; the face is a bilinear patch.
const char* kFace = R"({"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
  "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]})";
std::string sceneJson(const std::string& unit) {
  return R"({"unit": ")" + unit + R"(", "objects": [{"surface": )" + kFace + "}]}";
}
std::string surfaceJson(const std::string& unit) {
  return R"({"unit": ")" + unit + R"(", "faces": [)" + kFace + "]}";
}

// The definitions: the international inch (25.4 mm exactly), 12 inches a
// foot, 5280 feet a mile, a thousandth of an inch a mil, a millionth a
// microinch; the metric units by their prefixes.
TEST(Units, TableHoldsTheDefinitions) {
  const std::map<std::string, double> mm = {{"mm", 1.0},        {"cm", 10.0},          {"m", 1000.0},
                                            {"km", 1e6},        {"um", 1e-3},          {"in", 25.4},
                                            {"ft", 12 * 25.4},  {"mi", 5280 * 12 * 25.4}, {"mil", 25.4e-3},
                                            {"uin", 25.4e-6}};
  ASSERT_EQ(kLengthUnits.size(), mm.size());
  for (const LengthUnitRow& u : kLengthUnits) {
    ASSERT_TRUE(mm.count(u.name)) << u.name;
    EXPECT_NEAR(u.millimetres, mm.at(u.name), 1e-15 * mm.at(u.name)) << u.name;
  }
}

TEST(Units, NoSpellingNamesTwoUnits) {
  std::set<std::string> seen;
  for (const LengthUnitRow& u : kLengthUnits)
    for (const std::string& s : spellings(u)) {
      EXPECT_EQ(findLengthUnit(s), &u) << s;
      seen.insert(s);
    }
  EXPECT_GT(seen.size(), 3 * kLengthUnits.size());
}

TEST(Units, EverySpellingConvertsAlikeOnEveryPath) {
  for (const LengthUnitRow& u : kLengthUnits) {
    const double meters = metersPerUnit(u.name);
    EXPECT_GT(meters, 0.0) << u.name;
    EXPECT_STREQ(unitName(meters), u.name);
    for (const std::string& s : spellings(u)) {
      EXPECT_EQ(metersPerUnit(s), meters) << s;
      const occt::LengthUnit cad = occt::unitByName(s);
      EXPECT_EQ(cad.name, u.name) << s;
      EXPECT_EQ(cad.millimetres * 1e-3, meters) << s;
      EXPECT_EQ(occt::occtUnitName(cad), u.occtName) << s;
      EXPECT_EQ(parseScene(sceneJson(s), "scene.json").unit, u.name) << s;
      EXPECT_EQ(parseSurfaceFile(surfaceJson(s), "faces.json").unit, u.name) << s;
    }
  }
}

// The same message everywhere (the JSON readers put the file and key first).
void expectMessage(const std::function<void()>& read, const std::string& message) {
  try {
    read();
    ADD_FAILURE() << "read: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), message);
  }
}

TEST(Units, UnknownNamesFailAlikeOnEveryPath) {
  for (const std::string s : {"furlong", "mm|m", "milli metre", "mms"}) {
    EXPECT_EQ(metersPerUnit(s), 0.0) << s;
    EXPECT_EQ(findLengthUnit(s), nullptr) << s;
    const std::string why = unknownLengthUnit(s);
    expectMessage([&] { occt::unitByName(s); }, why);
    expectMessage([&] { parseScene(sceneJson(s), "scene.json"); }, "scene.json: unit: " + why);
    expectMessage([&] { parseSurfaceFile(surfaceJson(s), "faces.json"); }, "faces.json: unit: " + why);
  }
  EXPECT_EQ(metersPerUnit(""), 0.0);
  EXPECT_THROW(occt::unitByName(""), InputError);
}

// OCCT's own reading of the unit in a file written in it (the STEP unit
// context, the IGES global section's unit flag) lands on the same row.
TEST(Units, WhatOcctReportsIsTheTablesUnit) {
  const auto dir = std::filesystem::temp_directory_path() / "silimp_units_test";
  std::filesystem::create_directories(dir);
  Face f;
  f.surface = std::make_shared<NurbsSurface>(bilinear(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 1)));
  for (const LengthUnitRow& u : kLengthUnits)
    for (const auto& [format, ext] : {std::pair{FileFormat::Step, ".step"}, std::pair{FileFormat::Iges, ".igs"}}) {
      const std::string path = (dir / (std::string(u.name) + ext)).string();
      occt::writeCad(path, {f}, format, spellings(u)[1]);  // upper case
      const CadModel m = occt::readCad(path);
      EXPECT_EQ(m.unit, u.name) << path;
      EXPECT_EQ(m.metersPerUnit, metersPerUnit(u.name)) << path;
    }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace silimp
