// The program's run-time modules (core/module.hpp): the real ones load and
// work; a module built for another ABI version is refused before any of its
// entry points runs, in one line naming the module file and both versions,
// with exit status 1 (docs/cli.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/cad_module_abi.hpp"
#include "io/image_module_abi.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

// S(u, v) = (u, v, u v) as a surface file.
const char* kPatch = R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
  "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}]})";

// `silimp info` on a STEP file opens the CAD module; `importance --maps`
// writes EXR files through the image module.
RunResult readCad() { return runSilimp({"info", sourcePath("scenes/mask/mask.step")}); }
RunResult writeImage(const TempDir& t) {
  return runSilimp({"importance", t.write("patch.json", kPatch), "--maps", t.file("maps"), "--quiet"});
}

TEST(Modules, TheRealModulesLoad) {
  const RunResult cad = readCad();
  EXPECT_EQ(cad.status, 0) << cad.err;
  EXPECT_NE(cad.out.find("STEP"), std::string::npos) << cad.out;
  TempDir t;
  const RunResult image = writeImage(t);
  EXPECT_EQ(image.status, 0) << image.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(t.file("maps/o0_f0.exr")));
}

// The stand-ins in build/tests/stale_modules report the next version.
class StaleModules : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("SILIMP_MODULE_DIR", binaryPath("tests/stale_modules").c_str(), 1); }
  void TearDown() override { ::unsetenv("SILIMP_MODULE_DIR"); }
  static void expectRefused(const RunResult& r, const ModuleAbi& abi) {
    EXPECT_EQ(r.status, 1) << r.err;
    const std::string file = binaryPath(std::string("tests/stale_modules/lib") + abi.name + ".so");
    const std::string versions = file + ": module ABI version " + std::to_string(abi.version + 1) +
                                 ", this silimp needs version " + std::to_string(abi.version);
    EXPECT_NE(r.err.find(versions), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("entry point was called"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("silimp: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  }
};

TEST_F(StaleModules, CadModuleIsRefused) { expectRefused(readCad(), kCadModuleAbi); }

TEST_F(StaleModules, ImageModuleIsRefused) {
  TempDir t;
  expectRefused(writeImage(t), kImageModuleAbi);
  EXPECT_FALSE(std::filesystem::exists(t.file("maps/o0_f0.exr")));
}

}  // namespace
}  // namespace silimp::test
