// What a STEP or IGES file says it holds, read from its text before OCCT
// parses it: to refuse what OCCT must not be given, and to tell a file read
// only in part. Plumbing for the reader.
#pragma once

#include <cstdint>
#include <string>

namespace silimp::occt {

struct StepInstances {
  std::uint64_t count = 0;     // instances (#12 = ...) in the file
  std::uint64_t repeated = 0;  // the smallest name defined more than once (0: none)
  bool ended = false;          // the file ends with END-ISO-10303-21; (it was not cut short)
};

// Part 21 requires unique instance names; OCCT does not refuse a file that
// repeats them, and on some such files its reference resolution
// (StepData_StepReaderData::SetEntityNumbers) never ends. Names inside
// strings and comments are not names. Reads the file in pieces; throws
// InputError("PATH: cannot open file").
StepInstances scanStepInstances(const std::string& path);

// The entities an IGES file's terminate section counts (its directory
// entries, two lines each); 0 when the file has no readable terminate line
// (it was cut short).
std::uint64_t igesDeclaredEntities(const std::string& path);

}  // namespace silimp::occt
