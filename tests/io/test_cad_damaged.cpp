// Damaged copies of the shared CAD files (truncated, bits flipped, random
// bytes) either load or raise InputError naming the file: never a crash,
// another exception type or non-finite geometry. A copy that loads with
// fewer faces than the file, or cut short, says it was read only in part.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "io/cad/cad_reader.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool hasLossWarning(const CadModel& m) {
  return std::any_of(m.warnings.begin(), m.warnings.end(),
                     [](const std::string& w) { return isPartialReadWarning(w) || isSkippedFaceWarning(w); });
}

// Reads `bytes` as a file named like the original (which has `faces` faces;
// `cut`: the copy is its beginning); checks the outcome.
void expectLoadsOrInputError(const fs::path& dir, const std::string& name, const std::string& bytes,
                             std::size_t faces, bool cut) {
  const std::string path = (dir / name).string();
  {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  try {
    const CadModel m = occt::readCad(path);
    ASSERT_FALSE(m.faces.empty()) << name;
    if (m.faces.size() < faces || cut) {
      EXPECT_TRUE(hasLossWarning(m)) << name << ": " << m.faces.size() << " of " << faces << " faces, no warning";
    }
    if (cut) {
      const auto w = std::find_if(m.warnings.begin(), m.warnings.end(), isPartialReadWarning);
      EXPECT_TRUE(w != m.warnings.end() && w->find("ends early") != std::string::npos) << name;
    }
    for (const Face& f : m.faces) {
      const Domain d = f.surface->domain();
      const SurfacePoint p = f.surface->evaluate(d.center().x(), d.center().y());
      EXPECT_TRUE(p.d.p.allFinite() && p.f.n.allFinite()) << name << " face " << f.sourceIndex;
    }
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": not an InputError: " << e.what();
  }
  fs::remove(path);
}

class CadDamaged : public ::testing::TestWithParam<const char*> {};

TEST_P(CadDamaged, LoadsOrRaisesInputError) {
  SILIMP_NEED_SHARED_DATA();
  const fs::path src = test::sharedData(GetParam());
  const std::string data = readAll(src.string());
  ASSERT_FALSE(data.empty());
  const fs::path dir = fs::temp_directory_path() / ("silimp_cad_damaged_" + src.stem().string());
  fs::create_directories(dir);
  const std::string ext = src.extension().string();
  const CadModel whole = occt::readCad(src.string());
  EXPECT_FALSE(hasLossWarning(whole)) << "the whole file";
  const std::size_t faces = whole.faces.size();
  for (double frac : {0.01, 0.5, 0.97})
    expectLoadsOrInputError(dir, "cut" + std::to_string(int(frac * 100)) + ext,
                            data.substr(0, static_cast<std::size_t>(frac * data.size())), faces, true);
  Rng rng(77, std::hash<std::string>{}(GetParam()));
  for (int k = 0; k < 2; ++k) {
    std::string flipped = data;
    for (int i = 0; i < 40; ++i) flipped[rng.below(flipped.size())] ^= static_cast<char>(1 << rng.below(8));
    expectLoadsOrInputError(dir, "flip" + std::to_string(k) + ext, flipped, faces, false);
  }
  std::string noise(data.size() / 20, '\0');
  for (char& c : noise) c = static_cast<char>(rng.below(256));
  expectLoadsOrInputError(dir, "noise" + ext, noise, faces, true);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, CadDamaged,
                         ::testing::Values("cad/step/screw.step", "cad/step/linkrods.step",
                                           "cad/step/trj2_io1-ca-214.stp", "cad/step/bug27693_cornetta-step.stp",
                                           "cad/iges/bearing.iges", "cad/iges/hammer.iges",
                                           "cad/iges/sunglasses_lens.igs", "cad/iges/ship_kcs.igs",
                                           "cad/iges/marsCapsule.igs"),
                         [](const auto& info) {
                           std::string s = fs::path(info.param).stem().string();
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(CadBadInput, NotCadFilesNameTheProblem) {
  const fs::path dir = fs::temp_directory_path() / "silimp_cad_bad";
  fs::create_directories(dir);
  const auto expectError = [](const std::string& path, const std::string& what) {
    try {
      occt::readCad(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  std::ofstream(dir / "empty.step").close();
  expectError((dir / "empty.step").string(), "empty");
  expectError((dir / "missing.igs").string(), "cannot open");
  std::ofstream(dir / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expectError((dir / "mesh.obj").string(), "not a STEP or IGES file");
  std::ofstream(dir / "text.step") << "this is not STEP\n";
  expectError((dir / "text.step").string(), "STEP");
  // A valid STEP file with no geometry.
  std::ofstream(dir / "nogeom.stp") << "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n"
                                       "FILE_NAME('','',(''),(''),'','','');\nFILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\n"
                                       "ENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n";
  expectError((dir / "nogeom.stp").string(), "no ");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace silimp
