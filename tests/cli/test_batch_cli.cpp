// `silimp batch` as a user meets it: each job's files are byte for byte what
// `silimp render` writes for the same options; a bad input fails its own jobs
// only; a rerun skips what the journal has as complete and renders what is
// missing or changed; a bad manifest is one line, status 2 and nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "support/test_support.hpp"

namespace silimp::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kSpheres = R"({"faces": [{"type": "sphere", "radius": 1},
  {"type": "torus", "center": [2.5, 0, 0], "major": 0.8, "minor": 0.25}]})";

struct Spec {
  std::string input, output;
  std::vector<std::string> args;
};

// Two inputs, three views of each, one with its lines JSON, one a PNG, one
// with its own style (so a second preparation of its input).
std::vector<Spec> specs(const TempDir& t) {
  const std::string glass = sourcePath("scenes/wineglass/wineglass.json"), shapes = t.write("shapes.json", kSpheres);
  return {{glass, "glass/a.svg", {"--dir", "0,1,-0.3"}},
          {glass, "glass/b.png", {"--dir", "1,0,-0.2", "--height", "120"}},
          {glass, "glass/c.svg", {"--camera", "persp", "--lines-json", "glass/c.json"}},
          {shapes, "shapes/a.svg", {}},
          {shapes, "shapes/b.svg", {"--dir", "0,0,-1", "--tone", "0.2"}},
          {shapes, "shapes/c.pdf", {"--width", "200", "--seed", "3"}}};
}

std::string manifest(const TempDir& t, const std::vector<Spec>& jobs, const std::string& name = "m.json") {
  json m{{"args", {"--width", "160"}}, {"jobs", json::array()}};
  for (const Spec& s : jobs) m["jobs"].push_back({{"input", s.input}, {"output", s.output}, {"args", s.args}});
  return t.write(name, m.dump());
}

TEST(BatchCli, EachJobWritesWhatRenderWritesForItsOptions) {
  TempDir t;
  const std::vector<Spec> jobs = specs(t);
  const RunResult b = runSilimp({"batch", manifest(t, jobs), "--out-dir", t.file("out"), "--threads", "2"});
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.err.find("6 written, 0 failed, 0 already complete"), std::string::npos) << b.err;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Spec& s = jobs[i];
    const std::string mine = t.file(std::to_string(i) + "_render" + fs::path(s.output).extension().string());
    // The manifest's --width, unless the job gives its own.
    std::vector<std::string> args{"render", s.input, "-o", mine};
    if (std::find(s.args.begin(), s.args.end(), "--width") == s.args.end()) args.insert(args.end(), {"--width", "160"});
    args.insert(args.end(), s.args.begin(), s.args.end());
    for (std::string& a : args)
      if (a == "glass/c.json") a = t.file("r_c.json");
    args.push_back("--quiet");
    const RunResult r = runSilimp(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string batch = slurp(t.file("out/" + s.output));
    EXPECT_FALSE(batch.empty()) << s.output;
    EXPECT_TRUE(batch == slurp(mine)) << s.output << " differs from silimp render's";
  }
  EXPECT_TRUE(slurp(t.file("out/glass/c.json")) == slurp(t.file("r_c.json")));
}

// The manifest of scene file keys: "defaults" with each job's own keys over
// them (object by object), as a scene file would set them, then "args".
TEST(BatchCli, SceneKeysAreLaidOverTheDefaultsAsInAScene) {
  TempDir t;
  const std::string glass = sourcePath("scenes/wineglass/wineglass.json");
  const json m{
      {"defaults", {{"style", {{"seed", 5}, {"preset", "technical"}}}, {"output", {{"width", 180}, {"height", 120}}}}},
      {"jobs",
       {{{"input", glass}, {"picture", "a.svg"}, {"camera", {{"direction", {-1, -0.5, -0.8}}}}},
        {{"input", glass}, {"picture", "b.svg"}, {"style", {{"seed", 9}}}, {"output", {{"width", 150}}}},
        {{"input", glass},
         {"picture", "c.svg"},
         {"lights", {{{"direction", {0, 1, 0}}}}},
         {"args", {"--dir", "1,-1,-1"}}}}}};
  const RunResult b = runSilimp({"batch", t.write("m.json", m.dump()), "--out-dir", t.file("out")});
  ASSERT_EQ(b.status, 0) << b.err;
  const std::vector<std::pair<std::string, std::vector<std::string>>> same = {
      {"a.svg", {"--seed", "5", "--style", "technical", "--width", "180", "--height", "120", "--dir", "-1,-0.5,-0.8"}},
      {"b.svg", {"--seed", "9", "--style", "technical", "--width", "150", "--height", "120"}},
      {"c.svg",
       {"--seed", "5", "--style", "technical", "--width", "180", "--height", "120", "--light", "0,1,0", "--dir",
        "1,-1,-1"}}};
  for (const auto& [name, args] : same) {
    std::vector<std::string> words{"render", glass, "-o", t.file(name), "--quiet"};
    words.insert(words.end(), args.begin(), args.end());
    const RunResult r = runSilimp(words);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(slurp(t.file("out/" + name)) == slurp(t.file(name))) << name << " differs from silimp render's";
  }
  // One input, so one group for a distributed runner, however many preparations it needs.
  const RunResult plan = runSilimp({"batch", t.file("m.json"), "--out-dir", t.file("again"), "--plan"});
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_EQ(json::parse(plan.out)["groups"].size(), 1u);
}

TEST(BatchCli, ABadInputFailsOnlyItsOwnJobs) {
  TempDir t;
  std::vector<Spec> jobs = specs(t);
  const std::string bad = t.write("bad.step", "ISO-10303-21;\nHEADER;\nnot a STEP file");
  jobs.push_back({bad, "bad/a.svg", {}});
  jobs.push_back({bad, "bad/b.svg", {"--dir", "0,1,0"}});
  const RunResult b = runSilimp({"batch", manifest(t, jobs), "--out-dir", t.file("out"), "--quiet"});
  EXPECT_EQ(b.status, 1) << b.err;
  // One line for each failed job, naming its output and the bad file.
  EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 2) << b.err;
  EXPECT_NE(b.err.find(bad), std::string::npos) << b.err;
  for (const Spec& s : jobs) EXPECT_EQ(fs::exists(t.file("out/" + s.output)), s.input != bad) << s.output;
  std::ifstream journal(t.file("out/silimp-batch.journal"));
  int done = 0, failed = 0;
  for (std::string line; std::getline(journal, line);) {
    const json e = json::parse(line);
    done += e["status"] == "done";
    if (e["status"] == "failed") {
      ++failed;
      EXPECT_NE(e["error"].get<std::string>().find(bad), std::string::npos);
    }
  }
  EXPECT_EQ(done, 6);
  EXPECT_EQ(failed, 2);
}

TEST(BatchCli, ARerunRendersOnlyWhatIsMissingOrChanged) {
  TempDir t;
  std::vector<Spec> jobs = specs(t);
  const std::string m = manifest(t, jobs);
  ASSERT_EQ(runSilimp({"batch", m, "--out-dir", t.file("out"), "--quiet"}).status, 0);
  const std::string kept = slurp(t.file("out/glass/a.svg"));
  fs::remove(t.file("out/shapes/b.svg"));
  const RunResult again = runSilimp({"batch", m, "--out-dir", t.file("out")});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("1 written, 0 failed, 5 already complete"), std::string::npos) << again.err;
  EXPECT_TRUE(fs::exists(t.file("out/shapes/b.svg")));
  // A job whose options changed renders again, with its new options.
  jobs[0].args = {"--dir", "0,-1,-0.3"};
  const RunResult changed = runSilimp({"batch", manifest(t, jobs), "--out-dir", t.file("out")});
  ASSERT_EQ(changed.status, 0) << changed.err;
  EXPECT_NE(changed.err.find("1 written, 0 failed, 5 already complete"), std::string::npos) << changed.err;
  EXPECT_FALSE(slurp(t.file("out/glass/a.svg")) == kept);
}

// Stopped by SIGTERM once a few jobs are done, then run again: every output
// is there once and whole (an SVG to its end), no temporary is left, and
// the rerun renders only what the first run did not finish.
TEST(BatchCli, AKilledBatchResumesWhereItStopped) {
  TempDir t;
  std::vector<Spec> jobs;
  for (int k = 0; k < 24; ++k) {
    const double a = 0.26 * k;
    jobs.push_back({sourcePath("scenes/wineglass/wineglass.json"),
                    std::to_string(k) + "_view.svg",
                    {"--dir", std::to_string(std::cos(a)) + "," + std::to_string(std::sin(a)) + ",-0.4", "--isoclines",
                     "3000", "--orthoclines", "3000", "--width", "400"}});
  }
  const std::string m = manifest(t, jobs), out = t.file("out"), journal = out + "/silimp-batch.journal";
  Spawned s = spawnSilimp({"batch", m, "--out-dir", out, "--threads", "2", "--quiet"}, t.file("err.txt"));
  ASSERT_GT(s.pid, 0);
  auto journalLines = [&] {
    std::ifstream in(journal);
    return static_cast<int>(std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
  };
  while (stillRunning(s) && journalLines() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_FALSE(s.finishedEarly) << "the batch ended before it could be stopped: " << slurp(t.file("err.txt"));
  signalAndWait(s, SIGTERM);
  EXPECT_EQ(s.status, 128 + SIGTERM);
  const int done = journalLines();
  ASSERT_LT(done, 24);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();

  const RunResult again = runSilimp({"batch", m, "--out-dir", out});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(
      again.err.find(std::to_string(24 - done) + " written, 0 failed, " + std::to_string(done) + " already complete"),
      std::string::npos)
      << again.err;
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().extension() != ".svg") continue;
    ++files;
    const std::string svg = slurp(e.path().string());
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << e.path() << " is cut short";
  }
  EXPECT_EQ(files, 24);
}

TEST(BatchCli, ABadManifestIsOneLineStatusTwoAndNothingWritten) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"not JSON", "not a batch manifest"},
      {R"({"jobs": 3})", "not a batch manifest"},
      {R"({"jobs": [{"input": "a.step"}]})", "job 1: needs \"input\" and \"picture\""},
      {R"({"defaults": [], "jobs": []})", "\"defaults\" must be an object"},
      {R"({"defaults": {"objects": []}, "jobs": []})", "defaults: unknown key \"objects\""},
      {R"({"jobs": [{"input": "a.step", "picture": "a.svg", "camera": {"fov": 200}}]})",
       "job 1: camera.fov: must lie in (0, 180) degrees"},
      {R"({"defaults": {"style": {"tone": "dark"}}, "jobs": [{"input": "a.step", "picture": "a.svg"}]})",
       "job 1: style.tone"},
      {R"({"jobs": [{"input": "a.step", "output": "a.svg", "args": ["--width", "abc"]}]})",
       "job 1: --width: \"abc\" is not a number"},
      {R"({"jobs": [{"input": "a.step", "output": "a.svg", "args": ["--no-such-option"]}]})", "job 1:"},
      {R"({"jobs": [{"input": "a.step", "output": "a.txt"}]})", "unknown picture format"},
      {R"({"jobs": [{"input": "a.step", "output": "a.svg"}, {"input": "b.step", "output": "a.svg"}]})",
       "job 2: writes"},
      {R"({"args": "--width", "jobs": []})", "\"args\" must be a list of strings"},
  };
  for (const auto& [text, message] : cases) {
    TempDir t;
    const RunResult r = runSilimp({"batch", t.write("m.json", text), "--out-dir", t.file("out")});
    EXPECT_EQ(r.status, 2) << text;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << text << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << text << ": " << r.err;
    EXPECT_NE(r.err.find("m.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(t.file("out"))) << text;
  }
}

}  // namespace
}  // namespace silimp::test
