#include "driver/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "driver/interrupt.h"

namespace tierlint {
namespace {

std::string CannotWrite(const std::string& path, int saved_errno) {
  return "tierlint: error: cannot write " + path + ": " +
         (saved_errno ? std::strerror(saved_errno) : "write failed");
}

// Written to `target`.tmp and renamed over `target` (a regular file or a new
// path): a report is never half-written. `shown` is the path the user gave.
bool WriteAtomically(const std::string& target, const std::string& shown, const std::string& text,
                     std::string* error) {
  // The common cause first, in words: a folder that does not exist (the
  // system's "No such file or directory" would not say which part is missing).
  const std::filesystem::path folder = std::filesystem::path(target).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::exists(folder, ec) && !ec) {
    *error = "tierlint: error: cannot write " + shown + ": the folder " + folder.string() +
             " does not exist";
    return false;
  }
  const std::string temp = target + ".tmp";
  SetOutputInProgress(temp);  // removed if SIGINT/SIGTERM arrives meanwhile
  bool written;
  errno = 0;
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.flush();
    written = static_cast<bool>(out);
  }
  // The replaced file's permissions are kept (a report made read-only for the
  // group, or executable, stays so).
  struct stat old_stat {};
  if (written && ::stat(target.c_str(), &old_stat) == 0 && S_ISREG(old_stat.st_mode))
    ::chmod(temp.c_str(), old_stat.st_mode & 07777);
  written = written && std::rename(temp.c_str(), target.c_str()) == 0;
  const int saved_errno = errno;
  if (!written) std::remove(temp.c_str());
  ClearOutputInProgress();
  if (!written) *error = CannotWrite(shown, saved_errno);
  return written;
}

// Opened and written in place: a device, a FIFO, a terminal, /dev/stdout, or a
// dangling symlink (whose target is created). Such a path cannot be replaced
// without destroying it (`-o /dev/null` as root would leave a regular file).
bool WriteThrough(const std::string& path, const std::string& text, std::string* error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    *error = CannotWrite(path, errno);
    return false;
  }
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved_errno = errno;
      ::close(fd);
      *error = CannotWrite(path, saved_errno);
      return false;
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && errno != EINTR) {
    *error = CannotWrite(path, errno);
    return false;
  }
  return true;
}

}  // namespace

bool WriteOutputFile(const std::string& path, const std::string& text, std::string* error) {
  if (path.empty() || path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return true;
  }
  struct stat link_stat {};
  if (::lstat(path.c_str(), &link_stat) != 0) return WriteAtomically(path, path, text, error);
  if (S_ISREG(link_stat.st_mode)) return WriteAtomically(path, path, text, error);
  if (S_ISLNK(link_stat.st_mode)) {
    // The link stays; its target gets the report. A regular target is renamed
    // over by its resolved path (in the target's folder, so the rename stays on
    // one file system); /proc/self/fd magic links to a deleted file, devices
    // and dangling links are written through.
    struct stat target_stat {};
    std::error_code ec;
    if (::stat(path.c_str(), &target_stat) == 0 && S_ISREG(target_stat.st_mode)) {
      const std::filesystem::path target = std::filesystem::canonical(path, ec);
      if (!ec) return WriteAtomically(target.string(), path, text, error);
    }
  }
  return WriteThrough(path, text, error);
}

}  // namespace tierlint
