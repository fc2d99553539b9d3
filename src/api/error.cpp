#include "silimp/error.hpp"

namespace silimp::api {

Error::Error(const std::string& message, int status) : std::runtime_error(message), status_(status) {}

}  // namespace silimp::api
