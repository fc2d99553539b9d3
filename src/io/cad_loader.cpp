#include <stdexcept>

#include "core/error.hpp"
#include "core/module.hpp"
#include "io/cad_model.hpp"
#include "io/cad_module_abi.hpp"

namespace silimp {
namespace {

decltype(&silimp_cad_read) cadReader() {
  return moduleEntry<decltype(&silimp_cad_read)>(kCadModuleAbi, "silimp_cad_read",
                                                 "STEP and IGES files need the CAD module");
}

}  // namespace

CadModel loadCad(const std::string& path) {
  // The module repeats this check; doing it here first means that a file
  // that is plainly not STEP or IGES never loads OpenCASCADE.
  if (cadFormat(path, fileHead(path)) == FileFormat::Unknown) throw InputError(path + ": not a STEP or IGES file");

  CadModel model;
  std::string error;
  const int status = cadReader()(path.c_str(), &model, &error);
  if (status == kExitBadInput) throw InputError(error);
  if (status != kExitOk) throw std::runtime_error(path + ": " + error);
  return model;
}

}  // namespace silimp
