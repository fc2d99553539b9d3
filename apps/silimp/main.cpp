// silimp: the command-line program. Each subcommand lives in its own file
// (cmd_*.cpp) and registers itself through commands.hpp. Exit codes: 0 ok,
// 1 failure, 2 bad input (docs/cli.md).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <map>
#include <memory>
#include <unistd.h>

#include "commands.hpp"
#include "memory_limit.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace silimp::cli {
namespace {

struct Entry {
  std::string name, description;
  CommandSetup setup;
};

std::multimap<int, Entry>& registry() {
  static std::multimap<int, Entry> r;
  return r;
}

// glibc's malloc backs its heap with transparent huge pages only when asked
// at start-up (GLIBC_TUNABLES is read before main), and the kernel gives
// them to a heap only if asked (THP mode "madvise"). A render touches a
// hundred-odd megabytes in small blocks whose page faults are a large share
// of its time (bench_render's Process row), so the program asks once, by
// running itself again. A setting of the user's is left as it is.
void askForHugePages(char** argv) {
#if !defined(__SANITIZE_ADDRESS__)
  const char* given = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = given ? given : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  if (mode.find("[madvise]") == std::string::npos) return;
  const std::string next = (tunables.empty() ? "" : tunables + ":") + "glibc.malloc.hugetlb=1";
  if (::setenv("GLIBC_TUNABLES", next.c_str(), 1) == 0) ::execv("/proc/self/exe", argv);
  // execv returns only when it failed: carry on as we are.
#else
  (void)argv;  // AddressSanitizer's allocator replaces glibc's
#endif
}

extern "C" void onSignal(int sig) {
  removePendingTemporaries();
  ::_exit(128 + sig);
}

}  // namespace

CommandRegistration::CommandRegistration(int order, std::string name, std::string description, CommandSetup setup) {
  registry().emplace(order, Entry{std::move(name), std::move(description), std::move(setup)});
}

void addThreadsOption(CLI::App& sub, CommonOptions& o) {
  sub.add_option("--threads", o.threads, "Worker threads (0: all cores); output does not depend on it")
      ->check(numberIn(0, 4096));
}

}  // namespace silimp::cli

int main(int argc, char** argv) {
  using namespace silimp;
  cli::askForHugePages(argv);
  std::signal(SIGINT, cli::onSignal);
  std::signal(SIGTERM, cli::onSignal);
  std::signal(SIGHUP, cli::onSignal);

  CLI::App app{"silimp: line-art drawings of NURBS surfaces and meshes guided by probabilistic\n"
               "silhouette importance (Elber & Cohen). Exit status: 0 success, 1 failure, 2 bad input."};
  app.name("silimp");
  app.set_version_flag("--version", std::string("silimp ") + SILIMP_VERSION);
  app.require_subcommand(1);
  // Given before or after the command (fallthrough).
  std::string maxMemory;
  app.add_option("--max-memory", maxMemory,
                 "Address space the program may use, e.g. 8G or 512M (default: 3/4 of physical memory, " +
                     cli::describeMemory(cli::defaultMemoryLimit()) +
                     "); a request that needs more ends with an error, exit status 2")
      ->check(CLI::Validator(
          [](std::string& t) { return cli::parseMemorySize(t) ? std::string() : "\"" + t + "\" is not a size (8G, 512M, ...)"; },
          "SIZE"));
  app.fallthrough();
  // Bad command lines get the same one-line treatment as bad files.
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("silimp: ") + e.what() + " (see --help)\n"; });
  std::function<int()> action;
  for (auto& [order, e] : cli::registry()) {
    CLI::App* sub = app.add_subcommand(e.name, e.description);
    auto run = e.setup(*sub);
    sub->callback([&action, run] { action = run; });
  }
  // `silimp help [COMMAND]`, and a first word that names no command.
  if (argc >= 2 && argv[1][0] != '-') {
    std::string names;
    CLI::App* named = nullptr;
    const std::string word = argv[1] == std::string("help") && argc >= 3 ? argv[2] : argv[1];
    for (CLI::App* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      if (sub->get_name() == word) named = sub;
    }
    if (argv[1] == std::string("help") && argc <= 3 && (argc == 2 || named)) {
      std::cout << (named ? named->help("silimp") : app.help());
      return kExitOk;
    }
    if (!named) {
      std::cerr << "silimp: unknown command \"" << word << "\" (commands: " << names << ", help)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  const std::uint64_t limit = maxMemory.empty() ? cli::defaultMemoryLimit() : cli::parseMemorySize(maxMemory);
  const bool limited = cli::applyMemoryLimit(limit);
  try {
    return action ? action() : kExitOk;
  } catch (const InputError& e) {
    std::cerr << "silimp: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    if (!limited) {
      std::cerr << "silimp: out of memory\n";
      return kExitFailure;
    }
    std::cerr << "silimp: out of memory: this needs more than --max-memory allows (" << cli::describeMemory(limit)
              << "); ask for a smaller picture or fewer strokes, or raise --max-memory\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "silimp: " << e.what() << "\n";
    return kExitFailure;
  }
}
