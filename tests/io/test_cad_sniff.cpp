// Recognising STEP and IGES by content (io/cad_sniff.hpp): the shared
// files' own heads, and near misses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/cad_model.hpp"
#include "support/test_support.hpp"

namespace silimp {
namespace {

std::string igesLine(const std::string& text, char section, int seq) {
  std::string line = text;
  line.resize(72, ' ');
  line += section;
  const std::string n = std::to_string(seq);
  line += std::string(7 - n.size(), ' ') + n;
  return line;
}

TEST(CadSniff, StepHeads) {
  EXPECT_TRUE(looksLikeStep("ISO-10303-21;\nHEADER;\n"));
  EXPECT_TRUE(looksLikeStep("\xEF\xBB\xBF  \r\n\tISO-10303-21;HEADER;"));
  EXPECT_FALSE(looksLikeStep("ISO-10303-22;\n"));
  EXPECT_FALSE(looksLikeStep("HEADER;\nISO-10303-21;\n"));
  EXPECT_FALSE(looksLikeStep("ISO-10303-2"));
  EXPECT_FALSE(looksLikeStep(""));
}

TEST(CadSniff, IgesHeads) {
  const std::string s = igesLine("made by a test", 'S', 1) + "\n" + igesLine("1H,,1H;,", 'G', 1) + "\r\n" +
                        igesLine("     128       1", 'D', 1) + "\n";
  EXPECT_TRUE(looksLikeIges(s));
  EXPECT_TRUE(looksLikeIges(igesLine("start", 'S', 1)));  // one line, no newline
  // Wrong section letter, first section not S/G, no sequence number,
  // short lines, STEP text.
  EXPECT_FALSE(looksLikeIges(igesLine("start", 'X', 1) + "\n"));
  EXPECT_FALSE(looksLikeIges(igesLine("     128", 'D', 1) + "\n"));
  std::string noSeq = igesLine("start", 'S', 1);
  noSeq.replace(73, 7, "       ");
  EXPECT_FALSE(looksLikeIges(noSeq + "\n"));
  EXPECT_FALSE(looksLikeIges("S      1\n"));
  EXPECT_FALSE(looksLikeIges("ISO-10303-21;\nHEADER;\n"));
  EXPECT_FALSE(looksLikeIges(""));
}

TEST(CadSniff, ContentBeatsExtension) {
  const std::string step = "ISO-10303-21;\n", iges = igesLine("x", 'S', 1) + "\n";
  EXPECT_EQ(cadFormat("a.igs", step), FileFormat::Step);
  EXPECT_EQ(cadFormat("a.step", iges), FileFormat::Iges);
  EXPECT_EQ(cadFormat("a.txt", step), FileFormat::Step);
  EXPECT_EQ(cadFormat("a.STP", "garbage"), FileFormat::Step);  // unclear content: the name decides
  EXPECT_EQ(cadFormat("a.IGES", "garbage"), FileFormat::Iges);
  EXPECT_EQ(cadFormat("a.obj", "v 0 0 0\n"), FileFormat::Unknown);
}

TEST(CadSniff, FileHeadProblemsNameTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "silimp_cad_sniff";
  std::filesystem::create_directories(dir);
  const std::string empty = (dir / "empty.step").string();
  std::ofstream(empty).close();
  for (const std::string& p : {empty, (dir / "missing.step").string(), dir.string()}) {
    try {
      fileHead(p);
      ADD_FAILURE() << p << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(p + ": ", 0), 0u) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(CadSniff, SharedFilesAreRecognised) {
  SILIMP_NEED_SHARED_DATA();
  for (const char* d : {"cad/step", "cad/iges"}) {
    for (const auto& e : std::filesystem::directory_iterator(test::sharedData(d))) {
      const std::string head = fileHead(e.path().string());
      const bool step = std::string(d) == "cad/step";
      EXPECT_EQ(looksLikeStep(head), step) << e.path();
      EXPECT_EQ(looksLikeIges(head), !step) << e.path();
    }
  }
}

}  // namespace
}  // namespace silimp
