// Output files appear whole or not at all: written to a temporary file in the
// same folder, then renamed. A failed or interrupted run leaves nothing behind.
#pragma once

#include <functional>
#include <string>

namespace silimp {

// Calls write(tmpPath) and renames tmpPath to path on success. On any
// exception the temporary file is removed and the exception propagates.
void writeAtomically(const std::string& path, const std::function<void(const std::string& tmpPath)>& write);

// Same, for text or binary content already in memory.
void writeFileAtomically(const std::string& path, const std::string& content);

// Whether two output paths name one file: the same path once made absolute
// and resolved (".." and symbolic links), or two names of one existing file.
bool sameFile(const std::string& a, const std::string& b);

// Removes temporary files still registered (called from signal handlers:
// async-signal-safe, uses unlink only).
void removePendingTemporaries();

}  // namespace silimp
