#include "syntax/atomic_write.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rc {

bool writeFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  struct stat original {};
  const bool exists = ::stat(path.c_str(), &original) == 0;
  std::string temp = path + ".robochart-XXXXXX";
  int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    *error = std::string("cannot create a temporary file beside it (") + std::strerror(errno) + "); the file is unchanged";
    return false;
  }
  auto failWith = [&](const char* what) {
    *error = std::string(what) + " (" + std::strerror(errno) + "); the file is unchanged";
    ::close(fd);
    ::unlink(temp.c_str());
    return false;
  };
  for (std::size_t done = 0; done < text.size();) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return failWith("could not be written");
    done += static_cast<std::size_t>(n);
  }
  if (exists && ::fchmod(fd, original.st_mode & 07777) != 0) return failWith("could not keep its permissions");
  if (::fsync(fd) != 0) return failWith("could not be flushed to disk");
  if (::close(fd) != 0) {
    *error = std::string("could not be written (") + std::strerror(errno) + "); the file is unchanged";
    ::unlink(temp.c_str());
    return false;
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    *error = std::string("could not be replaced (") + std::strerror(errno) + "); the file is unchanged";
    ::unlink(temp.c_str());
    return false;
  }
  return true;
}

}  // namespace rc
