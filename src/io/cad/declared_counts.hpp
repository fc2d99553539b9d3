// Instance names of an ISO 10303-21 (STEP) file, checked before OCCT parses
// it. Plumbing for the reader.
#pragma once

#include <cstdint>
#include <string>

namespace silimp::occt {

// The smallest instance name (#12 = ...) that the file defines more than
// once, or 0 when every name is unique. Part 21 requires unique names; OCCT
// does not refuse a file that repeats them, and on some such files its
// reference resolution (StepData_StepReaderData::SetEntityNumbers) never
// ends. Names inside strings and comments are not names. Reads the file in
// pieces; throws InputError("PATH: cannot open file").
std::uint64_t repeatedStepInstance(const std::string& path);

}  // namespace silimp::occt
