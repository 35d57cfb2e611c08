// Writing a report where the user said: stdout for "" or "-", else a file that
// is never left half-written (a temporary file renamed into place, removed if
// SIGINT/SIGTERM arrives meanwhile) — when the path is a regular file or new.
// Anything else is written through and never replaced: a device (`-o
// /dev/null`), a FIFO, a terminal; a symlink stays a link and its target gets
// the report (renamed over atomically when the target is a regular file).
#pragma once

#include <string>

namespace tierlint {

// False, with the line to print in `*error`, when the file cannot be written
// (the folder does not exist, or the system's reason).
bool WriteOutputFile(const std::string& path, const std::string& text, std::string* error);

}  // namespace tierlint
