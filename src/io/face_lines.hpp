// The text files of numbered faces and parameters that `probe --points`
// ("face u v") and `importance --cells` ("face u0 u1 v0 v1") read: one entry
// per line, '#' starts a comment, blank lines are skipped. Plumbing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace silimp {

struct FaceLine {
  int line = 0;         // 1-based, for messages
  long long face = 0;   // as written (the caller checks that it exists)
  std::vector<double> values;
};

// Each entry is a face number and exactly `count` finite numbers; anything
// else throws InputError("PATH:LINE: expected \"SHAPE\"").
std::vector<FaceLine> parseFaceLines(std::string_view text, const std::string& path, int count, const std::string& shape);
// The same for a file; InputError("PATH: cannot open file") when it cannot be read.
std::vector<FaceLine> readFaceLines(const std::string& path, int count, const std::string& shape);

}  // namespace silimp
