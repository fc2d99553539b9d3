// Assimp's log, kept per import: some loaders report data loss only there
// (OFF clamps an index out of range to the last vertex and logs it). Plumbing.
#pragma once

#include <string>
#include <vector>

namespace silimp {

// Collects the warnings and errors Assimp logs on this thread while alive
// (imports on several threads do not mix). Assimp's logger is otherwise silent.
class AssimpLogCapture {
 public:
  AssimpLogCapture();
  ~AssimpLogCapture();
  AssimpLogCapture(const AssimpLogCapture&) = delete;
  AssimpLogCapture& operator=(const AssimpLogCapture&) = delete;

  // The first message that means the data read is not the data in the file
  // (others, such as a missing OBJ material library, are harmless here).
  const std::string* firstDataLoss() const;

 private:
  std::vector<std::string> messages_;
  std::vector<std::string>* previous_ = nullptr;
};

}  // namespace silimp
