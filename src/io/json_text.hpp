// JSON text parsed into a document, with the error every JSON reader gives
// when it is not JSON. Plumbing.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace silimp {

// Throws InputError("PATH: invalid JSON at byte N") for a syntax error, and
// InputError("PATH: invalid JSON: ...") for what nlohmann rejects otherwise
// (a number too large for a double, say).
nlohmann::json parseJsonText(const std::string& text, const std::string& path);

}  // namespace silimp
