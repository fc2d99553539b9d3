#include "core/module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

namespace silimp {
namespace {

struct OpenModule {
  void* handle = nullptr;
  std::string path;
  int version = 0;
};

std::filesystem::path executableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::vector<std::filesystem::path> moduleDirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("SILIMP_MODULE_DIR")) dirs.emplace_back(env);
  // Installed: the modules' own folder beside the library, or as seen from
  // the program's folder. Built: ../lib from the program, or beside it.
  const auto libDir = codeDirectory();
  if (!libDir.empty()) {
    dirs.push_back(libDir / "silimp");
    dirs.push_back(libDir);
  }
  const auto exeDir = executableDir();
  if (!exeDir.empty()) {
#ifdef SILIMP_INSTALL_MODULE_DIR
    dirs.push_back(exeDir / SILIMP_INSTALL_MODULE_DIR);
#endif
    dirs.push_back(exeDir / ".." / "lib");
    dirs.push_back(exeDir);
  }
#ifdef SILIMP_BUILD_MODULE_DIR
  dirs.emplace_back(SILIMP_BUILD_MODULE_DIR);
#endif
  return dirs;
}

// The first lib<name>.so found that loads, with the version it reports.
OpenModule openModule(const std::string& name) {
  const std::string file = "lib" + name + ".so";
  std::string tried;
  for (const auto& d : moduleDirs()) {
    const auto path = d / file;
    if (!std::filesystem::exists(path)) continue;
    void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      tried += std::string(" (") + ::dlerror() + ")";
      continue;
    }
    // The one entry point every version of every module has, called first.
    const auto version = reinterpret_cast<decltype(&silimp_module_abi_version)>(::dlsym(h, kModuleAbiVersionSymbol));
    if (!version) {
      ::dlclose(h);
      throw ModuleError(path.string() + ": a module without an ABI version (older than this silimp: rebuild it)");
    }
    return {h, path.string(), version()};
  }
  throw ModuleError("cannot load module " + file + tried);
}

}  // namespace

std::filesystem::path codeDirectory() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&codeDirectory), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const auto file = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::filesystem::path() : file.parent_path();
}

void* moduleSymbol(const ModuleAbi& abi, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, OpenModule> modules;
  std::lock_guard lock(mutex);
  auto it = modules.find(abi.name);
  if (it == modules.end()) it = modules.emplace(abi.name, openModule(abi.name)).first;
  const OpenModule& m = it->second;
  if (m.version != abi.version)
    throw ModuleError(m.path + ": module ABI version " + std::to_string(m.version) + ", this silimp needs version " +
                      std::to_string(abi.version) + " (a stale build: rebuild the modules with the program)");
  void* s = ::dlsym(m.handle, symbol);
  if (!s) throw ModuleError(m.path + ": lacks " + symbol);
  return s;
}

}  // namespace silimp
