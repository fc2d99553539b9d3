#include "support/test_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace silimp::test {

std::string sharedData(const std::string& relative) {
  return (std::filesystem::path(SILIMP_SHARED_DIR) / "data" / relative).lexically_normal().string();
}

bool haveSharedData() { return std::filesystem::is_directory(std::filesystem::path(SILIMP_SHARED_DIR) / "data"); }

bool sharedDataRequired() {
  const char* v = std::getenv("SILIMP_REQUIRE_SHARED");
  return v && std::string(v) == "1";
}

std::string sourcePath(const std::string& relative) {
  return (std::filesystem::path(SILIMP_SOURCE_DIR) / relative).string();
}

std::string binaryPath(const std::string& relative) {
  return (std::filesystem::path(SILIMP_BINARY_DIR) / relative).string();
}

namespace {

std::string quote(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

}  // namespace

RunResult runSilimp(const std::vector<std::string>& args) {
  TempDir tmp;
  std::string cmd = quote(binaryPath("bin/silimp"));
  for (const auto& a : args) {
    cmd += ' ';
    cmd += quote(a);
  }
  cmd += " >";
  cmd += quote(tmp.file("out"));
  cmd += " 2>";
  cmd += quote(tmp.file("err"));
  const int raw = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(tmp.file("out"));
  r.err = slurp(tmp.file("err"));
  return r;
}

Spawned spawnSilimp(const std::vector<std::string>& args, const std::string& errFile) {
  std::vector<std::string> argv{binaryPath("bin/silimp")};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Spawned s;
  if (posix_spawn(&s.pid, cargv[0], &fa, nullptr, cargv.data(), environ) != 0) s.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return s;
}

bool stillRunning(Spawned& s) {
  int raw = 0;
  if (::waitpid(s.pid, &raw, WNOHANG) == s.pid) {
    s.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    s.finishedEarly = true;
    return false;
  }
  return true;
}

void signalAndWait(Spawned& s, int sig) {
  ::kill(s.pid, sig);
  int raw = 0;
  ::waitpid(s.pid, &raw, 0);
  s.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

std::pair<int, int> pngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24];
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return {-1, -1};
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (int k = 0; k < 8; ++k)
    if (h[k] != sig[k]) return {-1, -1};
  if (h[12] != 'I' || h[13] != 'H' || h[14] != 'D' || h[15] != 'R') return {-1, -1};
  auto be32 = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
  return {be32(16), be32(20)};
}

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "silimp-test-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::string p = file(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace silimp::test
