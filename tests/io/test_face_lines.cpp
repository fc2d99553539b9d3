// The "face u v" / "face u0 u1 v0 v1" line files of probe and importance.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/face_lines.hpp"

namespace silimp {
namespace {

TEST(FaceLines, CommentsAndBlankLinesAreSkippedAndLinesNumbered) {
  const std::vector<FaceLine> got = parseFaceLines("# face u v\n0 0.25 0.5\n\n  \t\r\n3 1 -2e-3   # corner\n", "p.txt", 2, "face u v");
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].line, 2);
  EXPECT_EQ(got[0].face, 0);
  EXPECT_EQ(got[0].values, (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(got[1].line, 5);
  EXPECT_EQ(got[1].face, 3);
  EXPECT_EQ(got[1].values, (std::vector<double>{1.0, -2e-3}));
}

class FaceLinesBad : public ::testing::TestWithParam<const char*> {};

TEST_P(FaceLinesBad, NameTheFileAndLine) {
  try {
    parseFaceLines(std::string("0 0 0 1 1\n") + GetParam() + "\n", "c.txt", 4, "face u0 u1 v0 v1");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "c.txt:2: expected \"face u0 u1 v0 v1\"");
  }
}

INSTANTIATE_TEST_SUITE_P(Lines, FaceLinesBad,
                         ::testing::Values("0 0 1 0", "0 0 1 0 1 1", "x 0 1 0 1", "0 0 1 0 y", "0.5 0 1 0 1x",
                                           "0 0 1 0 1e999", "0 nan 1 0 1"));

}  // namespace
}  // namespace silimp
