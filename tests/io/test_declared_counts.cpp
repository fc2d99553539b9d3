// What STEP and IGES files declare, read from their text: repeated instance
// names (found outside strings and comments, and refused by the reader
// before OCCT parses them), instance counts, the end keyword, and IGES's
// terminate section.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad/declared_counts.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

namespace fs = std::filesystem;

struct InstanceCase {
  const char* name;
  const char* data;  // the DATA section's statements
  std::uint64_t repeated;
  std::uint64_t count;
};

std::string stepFile(const std::string& data) {
  return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('#1=x;'),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
         "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n" +
         data + "\nENDSEC;\nEND-ISO-10303-21;\n";
}

class StepInstances : public ::testing::TestWithParam<InstanceCase> {};

TEST_P(StepInstances, SmallestRepeatedName) {
  const fs::path path = fs::temp_directory_path() / (std::string("silimp_instances_") + GetParam().name + ".stp");
  std::ofstream(path, std::ios::binary) << stepFile(GetParam().data);
  const occt::StepInstances got = occt::scanStepInstances(path.string());
  EXPECT_EQ(got.repeated, GetParam().repeated);
  EXPECT_EQ(got.count, GetParam().count);
  EXPECT_TRUE(got.ended);
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StepInstances,
    ::testing::Values(
        InstanceCase{"unique", "#1=CARTESIAN_POINT('',(0.,0.,0.));\n#2=VERTEX_POINT('',#1);", 0, 2},
        InstanceCase{"repeated", "#1=CARTESIAN_POINT('',(0.,0.,0.));\n#1=VERTEX_POINT('',#1);", 1, 2},
        InstanceCase{"smallest", "#9=A();#7=B();#9=C();#7=D();#12=E();", 7, 5},
        InstanceCase{"spaces", "#5 = A();\n  #5\t=\r\nB();", 5, 2},
        InstanceCase{"reference_is_no_name", "#3=A(#4,#4);#4=B(#3);", 0, 2},
        InstanceCase{"in_string", "#3=A('x;#3=y');#4=B();", 0, 2},
        InstanceCase{"quote_in_string", "#3=A('it''s;#3=');#4=B();", 0, 2},
        InstanceCase{"in_comment", "#3=A();/* #3=B(); */#4=C();", 0, 2},
        InstanceCase{"after_comment", "#3=A();/* x */#3=B();", 3, 2},
        InstanceCase{"slash_not_comment", "#3=A(1/2);#3=B();", 3, 2},
        InstanceCase{"complex_entity", "#8=(A()B(#1));#8=(C());", 8, 2},
        InstanceCase{"long_digits", "#123456789012=A();#123456789012=B();", 123456789012u, 2}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(StepInstances, ReaderRefusesRepeatedNames) {
  const fs::path path = fs::temp_directory_path() / "silimp_instances_reader.stp";
  std::ofstream(path, std::ios::binary) << stepFile("#1=CARTESIAN_POINT('',(0.,0.,0.));\n#1=CARTESIAN_POINT('',(1.,0.,0.));");
  try {
    occt::readCad(path.string());
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path.string() + ": entity #1 is defined more than once", 0), 0u) << msg;
  }
  fs::remove(path);
}

// Every shared STEP file names its instances once (the check refuses none)
// and ends with its end keyword.
TEST(StepInstances, SharedFilesHaveUniqueNames) {
  SILIMP_NEED_SHARED_DATA();
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(test::sharedData("cad"))) {
    const std::string ext = e.path().extension().string();
    if (ext != ".stp" && ext != ".step") continue;
    const occt::StepInstances got = occt::scanStepInstances(e.path().string());
    EXPECT_EQ(got.repeated, 0u) << e.path();
    EXPECT_GT(got.count, 10u) << e.path();
    EXPECT_TRUE(got.ended) << e.path();
    ++files;
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace silimp

namespace silimp {
namespace {

TEST(StepInstances, CutShortFileHasNoEnd) {
  const fs::path path = fs::temp_directory_path() / "silimp_instances_cut.stp";
  std::ofstream(path, std::ios::binary) << stepFile("#1=A();#2=B();").substr(0, 150);
  EXPECT_FALSE(occt::scanStepInstances(path.string()).ended);
  fs::remove(path);
}

// The terminate line's D field counts directory lines, two per entity.
TEST(IgesDeclaredEntities, ReadsTheTerminateSection) {
  const fs::path path = fs::temp_directory_path() / "silimp_declared.igs";
  const std::string t = "S      1G      4D   1302P  11517" + std::string(40, ' ') + "T0000001";
  std::ofstream(path, std::ios::binary) << std::string(72, ' ') << "S0000001\n" << t << "\r\n";
  EXPECT_EQ(occt::igesDeclaredEntities(path.string()), 651u);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << std::string(72, ' ') << "S0000001\n";
  EXPECT_EQ(occt::igesDeclaredEntities(path.string()), 0u);  // cut before its terminate line
  fs::remove(path);
}

TEST(IgesDeclaredEntities, SharedFilesCountWhatOcctParses) {
  SILIMP_NEED_SHARED_DATA();
  EXPECT_EQ(occt::igesDeclaredEntities(test::sharedData("cad/iges/hammer.iges")), 651u);
}

}  // namespace
}  // namespace silimp
