// Errors for bad input: the program reports them in one line and exits with 2.
// No paper section (plumbing).
#pragma once

#include <stdexcept>
#include <string>

namespace silimp {

// Invalid data from outside (files, options, JSON): the message names the
// problem; callers that know the file prepend it (see withFile).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Rethrows an InputError with "file: " in front of its message.
[[noreturn]] void rethrowWithFile(const std::string& file, const InputError& e);

// Exit codes shared by every command (docs/cli.md).
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2 };

}  // namespace silimp
