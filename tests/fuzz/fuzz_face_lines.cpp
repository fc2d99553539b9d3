// The `probe --points` ("face u v") and `importance --cells` ("face u0 u1 v0
// v1") line files: the first byte picks which.
#include <cmath>

#include "core/error.hpp"
#include "fuzz_support.hpp"
#include "io/face_lines.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace silimp;
  if (size == 0) return 0;
  const int count = data[0] % 2 ? 4 : 2;
  try {
    for (const FaceLine& f : parseFaceLines(fuzz::text(data + 1, size - 1), "fuzz.txt", count, "face ..."))
      for (double v : f.values)
        if (!std::isfinite(v) || f.values.size() != static_cast<std::size_t>(count)) fuzz::fail("bad face line");
  } catch (const InputError&) {
  }
  return 0;
}
