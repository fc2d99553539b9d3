// The OpenImageIO module behind io/image_file.hpp (opened on first use).
// Its contract (ABI version, entry points) is io/image_module_abi.hpp.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "io/image_module_abi.hpp"

namespace {

OIIO::TypeDesc storageType(const std::string& path, int pixelType) {
  using silimp::PixelType;
  switch (static_cast<PixelType>(pixelType)) {
    case PixelType::Float: return OIIO::TypeDesc::FLOAT;
    case PixelType::Half: return OIIO::TypeDesc::HALF;
    case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case PixelType::Auto: break;
  }
  std::string ext = path.substr(path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == "png") return OIIO::TypeDesc::UINT16;
  if (ext == "jpg" || ext == "jpeg") return OIIO::TypeDesc::UINT8;
  return OIIO::TypeDesc::FLOAT;
}

}  // namespace

int silimp_module_abi_version() { return silimp::kImageModuleAbi.version; }

int silimp_image_write(const char* path, int w, int h, int nch, const char* const* names, const float* data,
                       int pixelType, std::string* error) {
  try {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
      *error = "no image format for this file name (" + OIIO::geterror() + ")";
      return silimp::kExitBadInput;
    }
    OIIO::ImageSpec spec(w, h, nch, storageType(path, pixelType));
    spec.channelnames.assign(names, names + nch);
    spec.alpha_channel = -1;
    if (!out->open(path, spec)) {
      *error = out->geterror();
      return silimp::kExitBadInput;
    }
    if (!out->write_image(OIIO::TypeDesc::FLOAT, data) || !out->close()) {
      *error = out->geterror();
      return silimp::kExitBadInput;
    }
    return silimp::kExitOk;
  } catch (const std::exception& e) {
    *error = e.what();
    return silimp::kExitFailure;
  }
}

int silimp_image_read(const char* path, silimp::FloatImage* img, std::string* error) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      *error = "cannot read image (" + OIIO::geterror() + ")";
      return silimp::kExitBadInput;
    }
    const OIIO::ImageSpec& spec = in->spec();
    img->width = spec.width;
    img->height = spec.height;
    img->channels = spec.channelnames;
    img->pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img->pixels.data())) {
      *error = in->geterror();
      return silimp::kExitBadInput;
    }
    in->close();
    return silimp::kExitOk;
  } catch (const std::exception& e) {
    *error = e.what();
    return silimp::kExitFailure;
  }
}
