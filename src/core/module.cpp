#include "core/module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace silimp {
namespace {

std::filesystem::path executableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

void* openModule(const std::string& name) {
  const std::string file = "lib" + name + ".so";
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("SILIMP_MODULE_DIR")) dirs.emplace_back(env);
  const auto exeDir = executableDir();
  if (!exeDir.empty()) {
    dirs.push_back(exeDir / ".." / "lib");
    dirs.push_back(exeDir);
  }
#ifdef SILIMP_BUILD_MODULE_DIR
  dirs.emplace_back(SILIMP_BUILD_MODULE_DIR);
#endif
  std::string tried;
  for (const auto& d : dirs) {
    const auto path = d / file;
    if (!std::filesystem::exists(path)) continue;
    if (void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return h;
    tried += std::string(" (") + ::dlerror() + ")";
  }
  throw std::runtime_error("cannot load module " + file + tried);
}

}  // namespace

void* moduleSymbol(const std::string& name, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;
  std::lock_guard lock(mutex);
  void*& h = handles[name];
  if (!h) h = openModule(name);
  void* s = ::dlsym(h, symbol);
  if (!s) throw std::runtime_error("module lib" + name + ".so lacks " + symbol);
  return s;
}

}  // namespace silimp
