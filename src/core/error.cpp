#include "core/error.hpp"

namespace silimp {

void rethrowWithFile(const std::string& file, const InputError& e) {
  const std::string msg = e.what();
  if (msg.rfind(file + ":", 0) == 0) throw e;  // already named
  throw InputError(file + ": " + msg);
}

}  // namespace silimp
