// The library itself: its version, and the program installed with it
// (which runs `silimp batch` for the Dask runner, docs/distributed.md).
#pragma once

#include <string>

#include "silimp/export.hpp"

namespace silimp::api {

// "MAJOR.MINOR.PATCH".
SILIMP_API const char* version();

// The silimp program beside this library: $SILIMP_PROGRAM when set, else
// bin/silimp of the tree the library was installed or built in. Error
// (status 1) when there is none.
SILIMP_API std::string program();

}  // namespace silimp::api
