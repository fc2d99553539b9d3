// A module built for the ABI version after the program's (as a module left
// from another build would be): the program must refuse it before calling
// any entry point. Built as libsilimp_cad.so or libsilimp_image.so; its
// entry points say so if they are ever called.
#include "core/error.hpp"

#if defined(SILIMP_STALE_cad)
#include "io/cad_module_abi.hpp"

int silimp_module_abi_version() { return silimp::kCadModuleAbi.version + 1; }

int silimp_cad_read(const char*, silimp::CadModel*, std::string* error) {
  *error = "the stale module's entry point was called";
  return silimp::kExitFailure;
}
#else
#include "io/image_module_abi.hpp"

int silimp_module_abi_version() { return silimp::kImageModuleAbi.version + 1; }

int silimp_image_write(const char*, int, int, int, const char* const*, const float*, int, std::string* error) {
  *error = "the stale module's entry point was called";
  return silimp::kExitFailure;
}

int silimp_image_read(const char*, silimp::FloatImage*, std::string* error) {
  *error = "the stale module's entry point was called";
  return silimp::kExitFailure;
}
#endif
