// The CAD module behind silimp::loadCad: OCCT's readers, opened on first
// use so that the program starts without loading OpenCASCADE. No exception
// leaves it: 0 ok, 2 bad input (`error` holds the message), 1 other failure.
#include <exception>
#include <string>

#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"

extern "C" __attribute__((visibility("default"))) int silimp_cad_read(const char* path, silimp::CadModel* out,
                                                                      std::string* error) {
  try {
    *out = silimp::occt::readCad(path);
    return silimp::kExitOk;
  } catch (const silimp::InputError& e) {
    *error = e.what();
    return silimp::kExitBadInput;
  } catch (const std::exception& e) {
    *error = e.what();
    return silimp::kExitFailure;
  } catch (...) {
    *error = "unknown error in the CAD module";
    return silimp::kExitFailure;
  }
}
