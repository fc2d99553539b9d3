#include "io/json_text.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace silimp {

nlohmann::json parseJsonText(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": invalid JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception& e) {
    const std::string what = e.what();  // "[json.exception.out_of_range.406] number overflow ..."
    const auto tag = what.find("] ");
    throw InputError(path + ": invalid JSON: " + what.substr(tag == std::string::npos ? 0 : tag + 2));
  }
}

}  // namespace silimp
