// Writing a report where the user said: stdout for "" or "-", else a file that
// is never left half-written (a temporary file renamed into place, removed if
// SIGINT/SIGTERM arrives meanwhile).
#pragma once

#include <string>

namespace tierlint {

// False, with the line to print in `*error`, when the file cannot be written
// (the folder does not exist, or the system's reason).
bool WriteOutputFile(const std::string& path, const std::string& text, std::string* error);

}  // namespace tierlint
