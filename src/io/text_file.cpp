#include "io/text_file.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace silimp {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace silimp
