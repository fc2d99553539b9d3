// Repeated instance names in STEP files: found outside strings and comments,
// and refused by the reader with the file's name, before OCCT parses them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad/step_instances.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

namespace fs = std::filesystem;

struct InstanceCase {
  const char* name;
  const char* data;  // the DATA section's statements
  std::uint64_t repeated;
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
  EXPECT_EQ(occt::repeatedStepInstance(path.string()), GetParam().repeated);
  fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, StepInstances,
    ::testing::Values(
        InstanceCase{"unique", "#1=CARTESIAN_POINT('',(0.,0.,0.));\n#2=VERTEX_POINT('',#1);", 0},
        InstanceCase{"repeated", "#1=CARTESIAN_POINT('',(0.,0.,0.));\n#1=VERTEX_POINT('',#1);", 1},
        InstanceCase{"smallest", "#9=A();#7=B();#9=C();#7=D();#12=E();", 7},
        InstanceCase{"spaces", "#5 = A();\n  #5\t=\r\nB();", 5},
        InstanceCase{"reference_is_no_name", "#3=A(#4,#4);#4=B(#3);", 0},
        InstanceCase{"in_string", "#3=A('x;#3=y');#4=B();", 0},
        InstanceCase{"quote_in_string", "#3=A('it''s;#3=');#4=B();", 0},
        InstanceCase{"in_comment", "#3=A();/* #3=B(); */#4=C();", 0},
        InstanceCase{"after_comment", "#3=A();/* x */#3=B();", 3},
        InstanceCase{"slash_not_comment", "#3=A(1/2);#3=B();", 3},
        InstanceCase{"complex_entity", "#8=(A()B(#1));#8=(C());", 8},
        InstanceCase{"long_digits", "#123456789012=A();#123456789012=B();", 123456789012u}),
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

// Every shared STEP file names its instances once: the check refuses none.
TEST(StepInstances, SharedFilesHaveUniqueNames) {
  SILIMP_NEED_SHARED_DATA();
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(test::sharedData("cad"))) {
    const std::string ext = e.path().extension().string();
    if (ext != ".stp" && ext != ".step") continue;
    EXPECT_EQ(occt::repeatedStepInstance(e.path().string()), 0u) << e.path();
    ++files;
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace silimp
