// Helpers shared by the test programs: where the shared data and the built
// program are, and a visible skip when ../shared is absent.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace silimp::test {

// Absolute path of a file under ../shared/data (may not exist).
std::string sharedData(const std::string& relative);
// True when ../shared/data is present.
bool haveSharedData();
// True when SILIMP_REQUIRE_SHARED=1: absent shared data is then a failure.
bool sharedDataRequired();
// Path of a file in the source tree / build tree.
std::string sourcePath(const std::string& relative);
std::string binaryPath(const std::string& relative);

// Result of running a program.
struct RunResult {
  int status = -1;  // exit status (128 + signal when killed)
  std::string out, err;
};
// Runs build/bin/silimp with the given arguments (each shell-quoted here).
RunResult runSilimp(const std::vector<std::string>& args);

// A running silimp, its stderr to errFile, to be signalled.
struct Spawned {
  int pid = -1;
  int status = -1;  // exit status, 128 + signal when killed by one
  bool finishedEarly = false;
};
Spawned spawnSilimp(const std::vector<std::string>& args, const std::string& errFile);
// False once it has ended (then status and finishedEarly are set).
bool stillRunning(Spawned& s);
void signalAndWait(Spawned& s, int sig);

// A file's bytes (empty if it cannot be read).
std::string slurp(const std::string& path);

// Width and height from a PNG's IHDR chunk ({-1, -1} if it is not a PNG).
std::pair<int, int> pngSize(const std::string& path);

// A fresh temporary folder removed when the object goes away.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes text to file(name) and returns that path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
};

}  // namespace silimp::test

// Skips the test (or fails it under SILIMP_REQUIRE_SHARED=1) when the shared
// data folder is missing. Use at the top of a test body.
#define SILIMP_NEED_SHARED_DATA()                                                                  \
  do {                                                                                             \
    if (!::silimp::test::haveSharedData()) {                                                       \
      if (::silimp::test::sharedDataRequired()) FAIL() << "../shared/data is required but absent"; \
      GTEST_SKIP() << "needs ../shared/data (absent in this clone)";                               \
    }                                                                                              \
  } while (0)
