// How subcommands plug into the program: each cmd_*.cpp defines a static
// CommandRegistration that adds its CLI11 subcommand and the action to run.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace silimp::cli {

// Adds the subcommand's options to `sub` and returns the action to run when
// it is chosen. The action returns the exit code; InputError means status 2.
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandRegistration {
  // `order` sorts the commands in --help.
  CommandRegistration(int order, std::string name, std::string description, CommandSetup setup);
};

// Options most commands share.
struct CommonOptions {
  int threads = 0;   // 0: all cores
  bool quiet = false;
};
void addThreadsOption(CLI::App& sub, CommonOptions& o);

}  // namespace silimp::cli
