// OpenCASCADE start-up and error handling shared by the CAD readers and
// writers: quiet console, damaged files raise instead of crash. Plumbing.
#pragma once

#include <functional>
#include <mutex>
#include <string>

namespace silimp::occt {

// Once per process: OSD::SetSignal(false) (so that a damaged file raises an
// exception instead of crashing), no console printer, reader settings.
void initSession();

// OCCT's data exchange keeps units and parameters in process-wide state
// (Interface_Static, StepData_GlobalFactors): every reader and writer holds
// this lock while it runs.
std::mutex& exchangeMutex();

// Runs body so that a signal inside OCCT (damaged files make it follow bad
// pointers) comes back as a Standard_Failure exception: OCCT's handlers
// jump to the nearest OCC_CATCH_SIGNALS frame, this one at the latest.
// What lies between is not unwound (leaks, on a damaged file only).
void catchingSignals(const std::function<void()>& body);

// Runs body (catching signals). Standard_Failure and std::exception (other than InputError)
// become InputError "<file>: <what> failed (<message>)".
void guarded(const std::string& file, const char* what, const std::function<void()>& body);

// Message of an OCCT exception caught as Standard_Failure (its type and text).
std::string describeCurrentException();

}  // namespace silimp::occt
