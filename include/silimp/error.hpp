// The one error the public API throws: the one-line message the program
// prints for the same failure, and the program's exit status for it.
#pragma once

#include <stdexcept>
#include <string>

#include "silimp/export.hpp"

namespace silimp::api {

class SILIMP_API Error : public std::runtime_error {
 public:
  Error(const std::string& message, int status);
  // 2: bad input (an unreadable or invalid file, a bad value); 1: any other
  // failure (a missing module, out of memory, an internal error).
  int status() const noexcept { return status_; }

 private:
  int status_;
};

}  // namespace silimp::api
