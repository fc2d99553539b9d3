#include "support/test_support.hpp"

#include <cstdlib>
#include <filesystem>

namespace silimp::test {

std::string sharedData(const std::string& relative) {
  return (std::filesystem::path(SILIMP_SHARED_DIR) / "data" / relative).lexically_normal().string();
}

bool haveSharedData() { return std::filesystem::is_directory(std::filesystem::path(SILIMP_SHARED_DIR) / "data"); }

bool sharedDataRequired() {
  const char* v = std::getenv("SILIMP_REQUIRE_SHARED");
  return v && std::string(v) == "1";
}

std::string sourcePath(const std::string& relative) {
  return (std::filesystem::path(SILIMP_SOURCE_DIR) / relative).string();
}

std::string binaryPath(const std::string& relative) {
  return (std::filesystem::path(SILIMP_BINARY_DIR) / relative).string();
}

}  // namespace silimp::test
