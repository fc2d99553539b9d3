// A whole file read into a string, with the error every reader gives when
// it cannot be opened. Plumbing.
#pragma once

#include <cstddef>
#include <string>

namespace silimp {

// Throws InputError("PATH: cannot open file") when the file cannot be read.
std::string readTextFile(const std::string& path);
// At most `limit` bytes from the start of the file; the same error.
std::string readFilePrefix(const std::string& path, std::size_t limit);

}  // namespace silimp
