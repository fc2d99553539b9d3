// A duration as a person reads it on a clock: "h:mm:ss", rounded to the
// second (plot times, time left in a progress line).
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>

namespace silimp {

inline std::string clockText(double seconds) {
  char buf[32];
  const long t = static_cast<long>(std::max(0.0, seconds) + 0.5);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

}  // namespace silimp
