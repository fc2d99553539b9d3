#include "memory_limit.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SILIMP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SILIMP_SANITIZED 1
#endif
#endif

namespace silimp::cli {

std::uint64_t parseMemorySize(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value) || !(value > 0.0)) return 0;
  std::string unit(end);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  if (unit.size() == 2 && (unit[1] == 'i' || unit[1] == 'I')) unit.pop_back();  // GiB, MiB
  double scale = 1.0;
  if (unit.size() == 1) {
    switch (std::toupper(static_cast<unsigned char>(unit[0]))) {
      case 'K': scale = 1024.0; break;
      case 'M': scale = 1024.0 * 1024.0; break;
      case 'G': scale = 1024.0 * 1024.0 * 1024.0; break;
      case 'T': scale = 1024.0 * 1024.0 * 1024.0 * 1024.0; break;
      default: return 0;
    }
  } else if (!unit.empty()) {
    return 0;
  }
  const double bytes = value * scale;
  return bytes >= 1.0 && bytes < 1.8e19 ? static_cast<std::uint64_t>(bytes) : 0;
}

std::uint64_t defaultMemoryLimit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || size <= 0) return 0;
  return static_cast<std::uint64_t>(pages) / 4 * 3 * static_cast<std::uint64_t>(size);
}

std::string describeMemory(std::uint64_t bytes) {
  char text[32];
  const double gib = static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0);
  if (gib >= 1.0) std::snprintf(text, sizeof text, "%.1f GiB", gib);
  else std::snprintf(text, sizeof text, "%.0f MiB", gib * 1024.0);
  return text;
}

bool applyMemoryLimit(std::uint64_t bytes) {
#ifdef SILIMP_SANITIZED
  (void)bytes;
  return false;
#else
  rlimit limit{};
  if (bytes == 0 || ::getrlimit(RLIMIT_AS, &limit) != 0) return false;
  if (limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur <= bytes) return true;  // already as low
  limit.rlim_cur = static_cast<rlim_t>(bytes);
  return ::setrlimit(RLIMIT_AS, &limit) == 0;
#endif
}

}  // namespace silimp::cli
