// IRIT (.itd) files through the program as a user meets it: render, info,
// probe and importance on the shared files, and every hostile file of the
// reader's tests answered by `silimp render` with one line, exit status 2
// and nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "io/irit_hostile_inputs.hpp"
#include "support/test_support.hpp"

namespace silimp::test {
namespace {

namespace fs = std::filesystem;

std::string irit(const std::string& stem) { return sharedData("cad/irit/" + stem + ".itd"); }

TEST(IritCli, RendersTheB58WithFiniteNumbers) {
  SILIMP_NEED_SHARED_DATA();
  TempDir t;
  const std::string out = t.file("out.svg");
  const RunResult r = runSilimp({"render", irit("ai_b58"), "-o", out, "--width", "400", "--height", "300", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(out);
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_FALSE(std::regex_search(svg, std::regex("\\b(nan|inf|infinity)\\b", std::regex::icase)));
  const std::regex number("[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?");
  int numbers = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), number); it != std::sregex_iterator(); ++it, ++numbers)
    ASSERT_TRUE(std::isfinite(std::stod(it->str()))) << it->str();
  EXPECT_GT(numbers, 1000);
}

TEST(IritCli, InfoProbeAndImportance) {
  SILIMP_NEED_SHARED_DATA();
  const RunResult info = runSilimp({"info", irit("ai_b58"), "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  const nlohmann::json j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["kind"], "IRIT");
  EXPECT_EQ(j["faces"], 26);
  EXPECT_TRUE(j["skipped"].empty());

  TempDir t;
  const RunResult probe = runSilimp({"probe", irit("ih_pawns"), "--points", t.write("pts.txt", "1 2 7\n")});
  ASSERT_EQ(probe.status, 0) << probe.err;
  const nlohmann::json p = nlohmann::json::parse(probe.out);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(p["p"][k].get<double>()));

  const RunResult imp = runSilimp({"importance", irit("ih_trim")});
  EXPECT_EQ(imp.status, 0) << imp.err;
}

class IritCliHostile : public ::testing::TestWithParam<HostileIrit> {};

TEST_P(IritCliHostile, OneLineStatusTwoNothingWritten) {
  TempDir t;
  const std::string in = t.write("bad.itd", GetParam().text), out = t.file("out.svg");
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = runSilimp({"render", in, "-o", out, "--quiet"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("silimp: " + in + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_LT(seconds, 10.0) << "fails fast";
}

INSTANTIATE_TEST_SUITE_P(All, IritCliHostile, ::testing::ValuesIn(hostileIritInputs()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp::test
