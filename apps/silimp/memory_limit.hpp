// --max-memory: a bound on the address space the program may use
// (RLIMIT_AS), so that a request too large for the machine (a 16384^2
// picture of millions of strokes, 10^7 seeds, a header claiming 10^9
// vertices) ends with an allocation failure the program reports, never with
// the kernel's OOM killer.
#pragma once

#include <cstdint>
#include <string>

namespace silimp::cli {

// "8G", "512M", "1.5G", "64K" or plain bytes; 0 when the text is none of these.
std::uint64_t parseMemorySize(const std::string& text);
// Three quarters of physical memory.
std::uint64_t defaultMemoryLimit();
// "18.0 GiB".
std::string describeMemory(std::uint64_t bytes);
// Lowers RLIMIT_AS to `bytes` (never raises it). Not in sanitizer builds,
// whose shadow memory needs terabytes of address space. False when not set.
bool applyMemoryLimit(std::uint64_t bytes);

}  // namespace silimp::cli
