#include "io/image_file.hpp"

#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/module.hpp"
#include "io/image_module_abi.hpp"

namespace silimp {
namespace {

template <typename Fn>
Fn symbol(const char* name) {
  return moduleEntry<Fn>(kImageModuleAbi, name, "image files need OpenImageIO");
}

}  // namespace

void writeImageFile(const std::string& path, const FloatImage& image, PixelType type) {
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height * image.channels.size();
  if (image.width <= 0 || image.height <= 0 || image.channels.empty() || image.pixels.size() != n)
    throw std::invalid_argument("writeImageFile: inconsistent image");
  const auto write = symbol<decltype(&silimp_image_write)>("silimp_image_write");
  std::vector<const char*> names;
  for (const auto& c : image.channels) names.push_back(c.c_str());
  writeAtomically(path, [&](const std::string& tmp) {
    std::string error;
    if (write(tmp.c_str(), image.width, image.height, static_cast<int>(names.size()), names.data(), image.pixels.data(),
              static_cast<int>(type), &error) != kExitOk)
      throw InputError(path + ": " + error);
  });
}

FloatImage readImageFile(const std::string& path) {
  const auto read = symbol<decltype(&silimp_image_read)>("silimp_image_read");
  FloatImage img;
  std::string error;
  if (read(path.c_str(), &img, &error) != kExitOk) throw InputError(path + ": " + error);
  return img;
}

}  // namespace silimp
