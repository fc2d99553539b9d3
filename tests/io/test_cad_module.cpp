// silimp::loadCad goes through the CAD module (libsilimp_cad.so, opened on
// first use) and gives what occt::readCad gives; errors cross it as
// InputError; its ABI version is checked before its entry points are used.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad_model.hpp"
#include "io/cad_module_abi.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

TEST(CadModule, LoadsLikeTheReader) {
  SILIMP_NEED_SHARED_DATA();
  for (const char* rel : {"cad/step/screw.step", "cad/iges/sunglasses_lens.igs"}) {
    const std::string path = test::sharedData(rel);
    const CadModel a = loadCad(path), b = occt::readCad(path);
    EXPECT_EQ(a.format, b.format);
    EXPECT_EQ(a.unit, b.unit);
    ASSERT_EQ(a.faces.size(), b.faces.size());
    for (std::size_t i = 0; i < a.faces.size(); ++i) {
      EXPECT_EQ(a.faces[i].sourceIndex, b.faces[i].sourceIndex);
      ASSERT_NE(a.faces[i].nurbs(), nullptr);  // the type survives the module boundary
      const Domain d = a.faces[i].surface->domain();
      for (double s : {0.1, 0.5, 0.9}) {
        const double u = d.u0 + s * d.width(), v = d.v1 - s * d.height();
        EXPECT_EQ(a.faces[i].surface->point(u, v), b.faces[i].surface->point(u, v));
        EXPECT_EQ(a.faces[i].inside(u, v), b.faces[i].inside(u, v));
      }
    }
  }
}

TEST(CadModule, ErrorsArriveAsInputError) {
  const auto dir = std::filesystem::temp_directory_path() / "silimp_cad_module";
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "broken.step").string();
  std::ofstream(bad) << "ISO-10303-21;\nHEADER;\nthis is not STEP at all\n";
  try {
    loadCad(bad);
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
  }
  const std::string mesh = (dir / "mesh.obj").string();
  std::ofstream(mesh) << "v 0 0 0\n";
  EXPECT_THROW(loadCad(mesh), InputError);
  std::filesystem::remove_all(dir);
}

TEST(CadModule, AbiVersionIsChecked) {
  const auto version = reinterpret_cast<decltype(&silimp_module_abi_version)>(
      moduleSymbol(kCadModuleAbi, kModuleAbiVersionSymbol));
  EXPECT_EQ(version(), kCadModuleAbi.version);
  // A program expecting another version refuses the module, naming both.
  const ModuleAbi other{kCadModuleAbi.name, kCadModuleAbi.version + 1};
  try {
    moduleSymbol(other, "silimp_cad_read");
    ADD_FAILURE() << "accepted";
  } catch (const ModuleError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("libsilimp_cad.so: module ABI version " + std::to_string(kCadModuleAbi.version) +
                     ", this silimp needs version " + std::to_string(other.version)),
              std::string::npos)
        << m;
  }
  EXPECT_THROW(moduleSymbol(ModuleAbi{"silimp_no_such_module", 1}, "f"), ModuleError);
}

}  // namespace
}  // namespace silimp
