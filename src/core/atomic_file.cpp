#include "core/atomic_file.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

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

}  // namespace

void removePendingTemporaries() {
  for (int i = 0; i < kMaxPending; ++i)
    if (gUsed[i].load()) ::unlink(gPending[i].data());
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  // Hidden sibling that keeps the extension (writers choose formats by it).
  const std::filesystem::path p(path);
  std::string name(".");
  name += p.stem().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += p.extension().string();
  const std::string tmp = (p.parent_path() / name).string();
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
