#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace uavcov {

namespace {

// The problem with a file of this status, or nothing.
std::optional<std::string> status_problem(const struct stat& st, std::uintmax_t max_bytes) {
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (!S_ISREG(st.st_mode)) return "not a regular file";
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    return std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
           " allowed";
  }
  return std::nullopt;
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::optional<std::string> input_file_problem(const std::string& path, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return std::string("cannot open it: ") + std::strerror(errno);
  }
  return status_problem(st, max_bytes);
}

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes) {
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) throw std::runtime_error(std::string("cannot open it: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw std::runtime_error(std::string("cannot read it: ") + std::strerror(errno));
  }
  if (const auto problem = status_problem(st, max_bytes)) throw std::runtime_error(*problem);
  // A regular file never blocks; the size is read again as it goes, since the file may grow.
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("cannot read it: ") + std::strerror(errno));
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw std::runtime_error("more than the " + std::to_string(max_bytes) +
                               " bytes allowed (it grew while being read)");
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace uavcov
