// OCCT is built with OCC_CONVERT_SIGNALS on Linux: signals become
// exceptions only through OCC_CATCH_SIGNALS frames, which need this too
// (OCCT's CMake package may already define it).
#ifndef OCC_CONVERT_SIGNALS
#define OCC_CONVERT_SIGNALS
#endif
#include "io/cad/occt_session.hpp"

#include <signal.h>

#include <Standard_ErrorHandler.hxx>

#include <IGESControl_Controller.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <OSD.hxx>
#include <STEPCAFControl_Controller.hxx>
#include <Standard_Failure.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include "core/error.hpp"

namespace silimp::occt {

void initSession() {
  static std::once_flag once;
  std::call_once(once, [] {
    // OCCT's handlers turn SIGSEGV/SIGFPE inside its code into exceptions
    // (a corrupted IGES file crashed the reader without them); `false`
    // keeps floating-point traps off. SetSignal also takes SIGINT and
    // SIGHUP (and then ignores them outside its own frames): the program's
    // handlers for those and SIGTERM, which remove unfinished output files,
    // are put back.
    constexpr int kKept[] = {SIGINT, SIGTERM, SIGHUP};
    struct sigaction before[3];
    for (int i = 0; i < 3; ++i) ::sigaction(kKept[i], nullptr, &before[i]);
    OSD::SetSignal(false);
    for (int i = 0; i < 3; ++i) ::sigaction(kKept[i], &before[i], nullptr);
    // OCCT prints transfer statistics to stdout with colour codes.
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    STEPCAFControl_Controller::Init();
    IGESControl_Controller::Init();
    // Keep the names STEP files give to faces and other sub-shapes.
    Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
    Interface_Static::SetIVal("write.stepcaf.subshapes.name", 1);
    // No invented names ("FACE", "COMPOUND"): only those the file has.
    XCAFDoc_ShapeTool::SetAutoNaming(false);
  });
}

std::mutex& exchangeMutex() {
  static std::mutex m;
  return m;
}

std::string describeCurrentException() {
  try {
    throw;
  } catch (const Standard_Failure& f) {
    std::string m = f.DynamicType()->Name();
    const char* text = f.GetMessageString();
    if (text && *text) m += std::string(": ") + text;
    return m;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown error";
  }
}

void catchingSignals(const std::function<void()>& body) {
  OCC_CATCH_SIGNALS
  body();
}

void guarded(const std::string& file, const char* what, const std::function<void()>& body) {
  try {
    catchingSignals(body);
  } catch (const InputError& e) {
    rethrowWithFile(file, e);
  } catch (...) {
    throw InputError(file + ": " + what + " failed (" + describeCurrentException() + ")");
  }
}

}  // namespace silimp::occt
