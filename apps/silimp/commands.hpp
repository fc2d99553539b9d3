// How subcommands plug into the program: each cmd_*.cpp defines a static
// CommandRegistration that adds its CLI11 subcommand and the action to run.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "scene/scene.hpp"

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
  int threads = 0;  // 0: all cores
  bool quiet = false;
  bool operator==(const CommonOptions&) const = default;
};
void addThreadsOption(CLI::App& sub, CommonOptions& o);

// What reading the scene's files lost, one line per object that lost any:
// "FILE: read only in part: 406 of 651 entities could not be parsed; 3 faces
// skipped". Every command that reads a scene says them the same way:
// reportReadingLosses prints them as warnings on stderr and returns them,
// or with --strict throws the first as an InputError (exit status 2).
std::vector<std::string> reportReadingLosses(const Scene& scene, bool strict);
void addStrictOption(CLI::App& sub, bool& strict);

// A number in [lo, hi]: the check for every numeric option, so that "abc"
// reads "not a number" (CLI11's Range says "not in range" for both).
template <typename T>
CLI::Validator numberIn(T lo, T hi) {
  std::ostringstream range;
  range << lo << " to " << hi;
  const std::string bounds = range.str();
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        T value{};
        if (!CLI::detail::lexical_cast(text, value)) {
          double real = 0.0;
          if (std::is_integral_v<T> && CLI::detail::lexical_cast(text, real))
            return real == static_cast<double>(static_cast<long long>(real)) ? text + " is not in the range " + bounds
                                                                             : "\"" + text + "\" is not a whole number";
          return "\"" + text + "\" is not a number";
        }
        const bool negative = std::is_unsigned_v<T> && text.find('-') != std::string::npos;  // no wrapping
        if (negative || !(value >= lo && value <= hi)) return text + " is not in the range " + bounds;
        return {};
      },
      bounds);
}
// Any unsigned 64-bit number (a random seed).
inline CLI::Validator seedNumber() {
  CLI::Validator v = numberIn<std::uint64_t>(0, std::numeric_limits<std::uint64_t>::max());
  v.description("0 to 2^64-1");
  return v;
}
// A number greater than zero.
inline CLI::Validator positiveNumber() {
  CLI::Validator v = numberIn(std::numeric_limits<double>::min(), std::numeric_limits<double>::max());
  v.description("> 0");
  return v;
}

}  // namespace silimp::cli
