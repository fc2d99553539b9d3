#include "io/text_file.hpp"

#include <algorithm>
#include <array>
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

std::string readFilePrefix(const std::string& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string data;
  std::array<char, 65536> buf;
  while (data.size() < limit && in) {
    in.read(buf.data(), static_cast<std::streamsize>(std::min(buf.size(), limit - data.size())));
    data.append(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return data;
}

}  // namespace silimp
