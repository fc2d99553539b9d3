// A whole file read into a string, with the error every reader gives when
// it cannot be opened. Plumbing.
#pragma once

#include <string>

namespace silimp {

// Throws InputError("PATH: cannot open file") when the file cannot be read.
std::string readTextFile(const std::string& path);

}  // namespace silimp
