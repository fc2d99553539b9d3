// The CAD module behind silimp::loadCad: OCCT's readers, opened on first
// use so that the program starts without loading OpenCASCADE. Its contract
// (ABI version, entry point) is io/cad_module_abi.hpp.
#include <exception>
#include <string>

#include "core/error.hpp"
#include "io/cad/cad_reader.hpp"
#include "io/cad_module_abi.hpp"

int silimp_module_abi_version() { return silimp::kCadModuleAbi.version; }

int silimp_cad_read(const char* path, silimp::CadModel* out, std::string* error) {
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
