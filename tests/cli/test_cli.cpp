// The program as a user meets it: version, help, probe against closed forms,
// info, and bad input answered with one line and exit status 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "support/test_support.hpp"

namespace silimp::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, VersionAndHelp) {
  const RunResult v = runSilimp({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("silimp ", 0), 0u) << v.out;
  const RunResult h = runSilimp({"--help"});
  EXPECT_EQ(h.status, 0);
  for (const char* cmd : {"info", "probe"}) {
    EXPECT_NE(h.out.find(cmd), std::string::npos) << cmd;
    const RunResult c = runSilimp({cmd, "--help"});
    EXPECT_EQ(c.status, 0) << cmd;
    EXPECT_NE(c.out.find("FILE"), std::string::npos) << cmd;
  }
}

// `silimp help [COMMAND]` prints what --help prints; a word that names no
// command is named back with the list of commands.
TEST(Cli, HelpCommandAndUnknownCommands) {
  EXPECT_EQ(runSilimp({"help"}).out, runSilimp({"--help"}).out);
  const RunResult h = runSilimp({"help", "render"});
  EXPECT_EQ(h.status, 0);
  EXPECT_EQ(h.out, runSilimp({"render", "--help"}).out);
  for (const std::vector<std::string>& args : {std::vector<std::string>{"bogus"}, {"help", "bogus"}, {"bogus", "x.obj"}}) {
    const RunResult r = runSilimp(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("unknown command \"bogus\""), std::string::npos) << r.err;
    for (const char* cmd : {"info", "probe", "render", "importance", "compare", "help"})
      EXPECT_NE(r.err.find(cmd), std::string::npos) << r.err;
  }
}

// Every numeric option of every command, given a word, says so in one line.
TEST(Cli, EveryNumericOptionRefusesAWord) {
  int checked = 0;
  for (const char* cmd : {"info", "probe", "render", "importance", "compare"}) {
    const std::string help = runSilimp({cmd, "--help"}).out;
    std::istringstream in(help);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string option, type;
      if (!(words >> option >> type) || option.rfind("--", 0) != 0) continue;
      const std::string kind = type.substr(0, type.find(':'));
      if (kind != "INT" && kind != "UINT" && kind != "FLOAT") continue;
      const RunResult r = runSilimp({cmd, option, "abc"});
      EXPECT_EQ(r.status, 2) << cmd << " " << option;
      EXPECT_EQ(lineCount(r.err), 1) << r.err;
      EXPECT_NE(r.err.find(option + ": \"abc\" is not a number"), std::string::npos) << r.err;
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

// S(u, v) = (u, v, u v): the bilinear patch through (0,0,0), (1,0,0), (0,1,0), (1,1,1).
const char* kPatch = R"({"faces": [{"degree": [1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1]],
  "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]}, {"type": "sphere", "radius": 2}]})";

TEST(Cli, ProbeMatchesClosedFormsOfTheSaddlePatch) {
  TempDir t;
  const auto surf = t.write("patch.json", kPatch);
  const auto pts = t.write("pts.txt", "# face u v\n0 0.25 0.5\n\n0 1 0   # corner\n");
  const RunResult r = runSilimp({"probe", surf, "--points", pts});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const json j = json::parse(line);
    const double u = j["u"], v = j["v"];
    const double W2 = 1 + u * u + v * v, W = std::sqrt(W2);
    EXPECT_EQ(j["face"], 0);
    EXPECT_NEAR(j["p"][2].get<double>(), u * v, 1e-15);
    EXPECT_NEAR(j["su"][2].get<double>(), v, 1e-15);
    EXPECT_NEAR(j["sv"][2].get<double>(), u, 1e-15);
    EXPECT_NEAR(j["suv"][2].get<double>(), 1.0, 1e-15);
    EXPECT_NEAR(j["suu"][2].get<double>(), 0.0, 1e-15);
    // n = (-v, -u, 1) / W for z = x y.
    EXPECT_NEAR(j["n"][0].get<double>(), -v / W, 1e-15);
    EXPECT_NEAR(j["n"][1].get<double>(), -u / W, 1e-15);
    EXPECT_NEAR(j["n"][2].get<double>(), 1 / W, 1e-15);
    // K = -1 / W^4, H = -u v / W^3, k1,2 = H +- sqrt(H^2 - K).
    const double K = -1 / (W2 * W2), H = -u * v / (W2 * W);
    const double k1 = H + std::sqrt(H * H - K), k2 = H - std::sqrt(H * H - K);
    EXPECT_NEAR(j["k1"].get<double>(), k1, 1e-13);
    EXPECT_NEAR(j["k2"].get<double>(), k2, 1e-13);
    // N_u = dN/du in closed form: d/du of (-v, -u, 1)/W.
    const double dW = u / W;
    EXPECT_NEAR(j["nu"][0].get<double>(), v * dW / W2, 1e-14);
    EXPECT_NEAR(j["nu"][1].get<double>(), -1 / W + u * dW / W2, 1e-14);
    EXPECT_NEAR(j["nu"][2].get<double>(), -dW / W2, 1e-14);
    ++n;
  }
  EXPECT_EQ(n, 2);
}

TEST(Cli, ProbeFlagsThePolesOfASphere) {
  TempDir t;
  const auto surf = t.write("s.json", kPatch);
  // The built-in sphere's latitude runs over [-pi/2, pi/2]: v = pi/2 is the north pole.
  const auto pts = t.write("pts.txt", "1 1.0 1.5707963267948966\n");
  const RunResult r = runSilimp({"probe", surf, "--points", pts});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j.value("degenerate", false));
  EXPECT_NEAR(j["p"][2].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(std::abs(j["n"][2].get<double>()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(j["k1"].get<double>()), 0.5, 1e-6);
  EXPECT_NEAR(std::abs(j["k2"].get<double>()), 0.5, 1e-6);
}

TEST(Cli, InfoJsonCountsFaces) {
  TempDir t;
  const auto surf = t.write("patch.json", kPatch);
  const RunResult r = runSilimp({"info", surf, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["faces"], 2);
  EXPECT_EQ(j["surfaces"][1]["rational"], true);
  EXPECT_EQ(j["surfaces"][0]["degree"], json::array({1, 1}));
}

// `info FILE --json`, parsed, and `info FILE`'s text (both must succeed).
std::pair<json, std::string> infoOf(const std::string& file) {
  const RunResult js = runSilimp({"info", file, "--json"});
  const RunResult text = runSilimp({"info", file});
  EXPECT_EQ(js.status, 0) << js.err;
  EXPECT_EQ(text.status, 0) << text.err;
  return {js.status == 0 ? json::parse(js.out) : json(), text.out};
}

// The text says what the JSON says: each face's domain; and a file that
// states no unit (a mesh) reports none, where a surface file reports its own.
TEST(Cli, InfoShowsDomainsAndOnlyStatedUnits) {
  TempDir t;
  const auto [j, text] = infoOf(t.write("patch.json", kPatch));
  EXPECT_EQ(j["unit"], "mm");
  EXPECT_NE(text.find(", unit mm\n"), std::string::npos) << text;
  for (const json& f : j["surfaces"]) {
    std::ostringstream domain;
    domain << "domain [" << f["domain"][0].get<double>() << ", " << f["domain"][1].get<double>() << "] x ["
           << f["domain"][2].get<double>() << ", " << f["domain"][3].get<double>() << "]";
    EXPECT_NE(text.find(domain.str()), std::string::npos) << domain.str() << "\n" << text;
  }
  const auto [mesh, meshText] = infoOf(t.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_TRUE(mesh["unit"].is_null()) << mesh;
  EXPECT_NE(meshText.find("no unit stated"), std::string::npos) << meshText;
  EXPECT_EQ(meshText.find("unit mm"), std::string::npos) << meshText;
}

// Every command that writes a file says so on stderr, unless --quiet.
TEST(Cli, EveryWriterSaysWhatItWrote) {
  TempDir t;
  const auto surf = t.write("patch.json", kPatch);
  struct Case {
    std::vector<std::string> args;
    std::string file;
  };
  const std::vector<Case> cases{
      {{"importance", surf, "-o", t.file("imp.svg"), "--width", "160", "--height", "120"}, t.file("imp.svg")},
      {{"compare", surf, "--levels", "4,8", "--plot", t.file("conv.svg")}, t.file("conv.svg")}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[0]);
    const RunResult r = runSilimp(c.args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(c.file));
    EXPECT_NE(r.err.find("silimp: wrote " + c.file), std::string::npos) << r.err;
    fs::remove(c.file);
    std::vector<std::string> quiet = c.args;
    quiet.push_back("--quiet");
    const RunResult q = runSilimp(quiet);
    ASSERT_EQ(q.status, 0) << q.err;
    EXPECT_TRUE(fs::exists(c.file));
    EXPECT_TRUE(q.err.empty()) << q.err;
  }
}

struct Bad {
  const char* name;
  std::vector<std::string> args;  // "@x" is replaced by the temp file x
  const char* expect;
};

class CliBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(CliBadInput, OneLineAndStatusTwo) {
  TempDir t;
  t.write("patch.json", kPatch);
  t.write("garbage.bin", std::string("\x01\x02\x03 not a model \xff", 18));
  t.write("broken.json", "{\"faces\": [");
  t.write("pts.txt", "0 0.5 0.5\n");
  t.write("badface.txt", "7 0.5 0.5\n");
  t.write("outside.txt", "0 2 0.5\n");
  t.write("words.txt", "zero one two\n");
  std::vector<std::string> args;
  for (std::string a : GetParam().args) args.push_back(a[0] == '@' ? t.file(a.substr(1)) : a);
  const RunResult r = runSilimp(args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    All, CliBadInput,
    ::testing::Values(Bad{"missing", {"info", "@nothing.step"}, "nothing.step"},
                      Bad{"garbage", {"info", "@garbage.bin"}, "garbage.bin"},
                      Bad{"brokenjson", {"info", "@broken.json"}, "invalid JSON"},
                      Bad{"badface", {"probe", "@patch.json", "--points", "@badface.txt"}, "badface.txt:1"},
                      Bad{"outside", {"probe", "@patch.json", "--points", "@outside.txt"}, "outside"},
                      Bad{"words", {"probe", "@patch.json", "--points", "@words.txt"}, "words.txt:1"},
                      Bad{"nopoints", {"probe", "@patch.json", "--points", "@none.txt"}, "none.txt"},
                      Bad{"unknownoption", {"info", "@patch.json", "--frobnicate"}, "frobnicate"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, InfoOnSharedCadFiles) {
  SILIMP_NEED_SHARED_DATA();
  const RunResult r = runSilimp({"info", sharedData("cad/step/linkrods.step"), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["faces"], 37);
  EXPECT_EQ(json::parse(r.out)["skipped_faces"], 0);
}

// marsCapsule.igs holds its 18 faces twice (IGES groups): each drawn once,
// none skipped, the repeats named among the warnings.
TEST(Cli, InfoCountsRepeatedFacesApartFromSkippedOnes) {
  SILIMP_NEED_SHARED_DATA();
  const std::string file = sharedData("cad/iges/marsCapsule.igs");
  const RunResult r = runSilimp({"info", file, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["faces"], 18);
  EXPECT_EQ(j["skipped_faces"], 0);
  EXPECT_TRUE(j["skipped"].empty());
  ASSERT_EQ(j["warnings"].size(), 18u);
  for (const json& w : j["warnings"]) EXPECT_NE(w.get<std::string>().find("drawn once"), std::string::npos) << w;
  const RunResult text = runSilimp({"info", file});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_EQ(text.out.find("skipped"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  warning   face 18 "), std::string::npos) << text.out;
}

// In a periodic direction probe takes u modulo the period: a point given a
// period (or two) away is the same point.
TEST(Cli, ProbeTakesPeriodicParametersModuloThePeriod) {
  TempDir t;
  const auto surf = t.write("cyl.json", R"({"faces": [{"type": "cylinder", "radius": 1.5, "height": 2}]})");
  const RunResult info = runSilimp({"info", surf, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  const json face = json::parse(info.out)["surfaces"][0];
  ASSERT_EQ(face["periodic"][0], true);
  const double u0 = face["domain"][0], u1 = face["domain"][1], v0 = face["domain"][2], v1 = face["domain"][3];
  const double u = u0 + 0.3 * (u1 - u0), v = 0.5 * (v0 + v1), period = u1 - u0;
  std::ostringstream pts;
  pts.precision(17);
  pts << "0 " << u << " " << v << "\n0 " << u + period << " " << v << "\n0 " << u - 2 * period << " " << v << "\n";
  const RunResult r = runSilimp({"probe", surf, "--points", t.write("pts.txt", pts.str())});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::vector<json> out;
  while (std::getline(lines, line)) out.push_back(json::parse(line));
  ASSERT_EQ(out.size(), 3u);
  for (int k = 1; k < 3; ++k)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(out[k]["p"][c].get<double>(), out[0]["p"][c].get<double>(), 1e-12);
      EXPECT_NEAR(out[k]["su"][c].get<double>(), out[0]["su"][c].get<double>(), 1e-12);
    }
  // Not so in v (not periodic): past the domain is bad input.
  const RunResult bad =
      runSilimp({"probe", surf, "--points", t.write("bad.txt", "0 " + std::to_string(u) + " " + std::to_string(v1 + 1.0) + "\n")});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("outside face 0's domain"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace silimp::test
