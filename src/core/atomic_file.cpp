#include "core/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace silimp {
namespace {

// Fixed table of pending temporary paths, readable from a signal handler.
constexpr int kMaxPending = 16;
std::array<std::array<char, 4096>, kMaxPending> gPending{};
std::array<std::atomic<bool>, kMaxPending> gUsed{};

int registerPending(const std::string& tmp) {
  for (int i = 0; i < kMaxPending; ++i) {
    bool expected = false;
    if (gUsed[i].compare_exchange_strong(expected, true)) {
      std::snprintf(gPending[i].data(), gPending[i].size(), "%s", tmp.c_str());
      return i;
    }
  }
  return -1;
}

void unregisterPending(int slot) {
  if (slot >= 0) gUsed[slot].store(false);
}

// "." + stem + ".tmp-" + PID + "-" + N + extension: recognisable as ours,
// naming the process that writes it, unique within that process.
// (Built by appending: GCC 12 warns falsely, -Wrestrict, on "." + string.)
std::string temporaryPrefix(const std::filesystem::path& p) {
  std::string name(".");
  name += p.stem().string();
  name += ".tmp-";
  return name;
}

std::string temporaryName(const std::filesystem::path& p, long pid, std::uint64_t n) {
  std::string name = temporaryPrefix(p);
  name += std::to_string(pid);
  name += '-';
  name += std::to_string(n);
  name += p.extension().string();
  return name;
}

// Whether `name` is a temporary for `p` (prefix, PID-N, extension) of a
// process that no longer runs.
bool staleTemporaryOf(const std::string& name, const std::string& prefix, const std::string& ext) {
  if (name.size() <= prefix.size() + ext.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
    return false;
  const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());  // PID-N
  const std::size_t dash = middle.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == middle.size() ||
      middle.find_first_not_of("0123456789-") != std::string::npos || middle.find('-', dash + 1) != std::string::npos)
    return false;
  const long pid = std::strtol(middle.substr(0, dash).c_str(), nullptr, 10);
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

// Hidden temporaries seen in each folder, listed on the first write there:
// a folder is read once per process, not once per file (a run writing
// thousands of frames into one folder would otherwise pay for all of them at
// every frame). Temporaries left after that listing wait for the next run.
std::mutex gListedMutex;
std::map<std::string, std::vector<std::string>> gListed;

// Temporaries for `p` left by processes that no longer run (killed with
// SIGKILL, which cannot be caught): removed before writing p again. A
// temporary of a running process (another writer of p) is left alone.
void removeStaleTemporaries(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  const std::string prefix = temporaryPrefix(p), ext = p.extension().string();
  std::error_code ec;
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::lock_guard<std::mutex> lock(gListedMutex);
  auto [listed, fresh] = gListed.try_emplace(fs::absolute(dir, ec).lexically_normal().string());
  std::vector<std::string>& names = listed->second;
  if (fresh)
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      std::string name = it->path().filename().string();
      if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos) names.push_back(std::move(name));
    }
  std::erase_if(names, [&](const std::string& name) {
    if (!staleTemporaryOf(name, prefix, ext)) return false;
    fs::remove(dir / name, ec);
    return true;
  });
}

std::atomic<std::uint64_t> gTemporaries{0};

}  // namespace

void removePendingTemporaries() {
  for (int i = 0; i < kMaxPending; ++i)
    if (gUsed[i].load()) ::unlink(gPending[i].data());
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  // Hidden sibling that keeps the extension (writers choose formats by it).
  const std::filesystem::path p(path);
  removeStaleTemporaries(p);
  const std::string tmp = (p.parent_path() / temporaryName(p, ::getpid(), gTemporaries++)).string();
  const int slot = registerPending(tmp);
  try {
    write(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    unregisterPending(slot);
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    unregisterPending(slot);
    throw InputError(path + ": cannot write output (" + why + ")");
  }
  unregisterPending(slot);
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) throw InputError(path + ": write failed");
  });
}

}  // namespace silimp

namespace silimp {

bool sameFile(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::equivalent(a, b, ec) && !ec) return true;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  if (ec) return false;
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ec && ca == cb;
}

}  // namespace silimp
