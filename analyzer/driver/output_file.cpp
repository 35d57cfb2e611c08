#include "driver/output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "driver/interrupt.h"

namespace tierlint {

bool WriteOutputFile(const std::string& path, const std::string& text, std::string* error) {
  if (path.empty() || path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return true;
  }
  // The common cause first, in words: a folder that does not exist (the
  // system's "No such file or directory" would not say which part is missing).
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::exists(folder, ec) && !ec) {
    *error = "tierlint: error: cannot write " + path + ": the folder " + folder.string() +
             " does not exist";
    return false;
  }
  // Written to a temporary file and renamed: a report is never half-written.
  const std::string temp = path + ".tmp";
  SetOutputInProgress(temp);  // removed if SIGINT/SIGTERM arrives meanwhile
  bool written;
  errno = 0;
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.flush();
    written = static_cast<bool>(out);
  }
  written = written && std::rename(temp.c_str(), path.c_str()) == 0;
  const int saved_errno = errno;
  if (!written) std::remove(temp.c_str());
  ClearOutputInProgress();
  if (!written)
    *error = "tierlint: error: cannot write " + path + ": " +
             (saved_errno ? std::strerror(saved_errno) : "write failed");
  return written;
}

}  // namespace tierlint
