#include "occusim/io/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace occusim::io {

namespace fs = std::filesystem;

std::string errno_message(const std::string& what) { return what + ": " + std::strerror(errno); }

namespace {

// The process's umask, read without changing it for longer than two calls.
mode_t current_umask() {
  const mode_t m = ::umask(022);
  ::umask(m);
  return m;
}

// DIR/.NAME.XXXXXX: hidden, in the same directory (so rename() is atomic), unique per process.
std::string temp_template(const std::string& final_path) {
  const fs::path p(final_path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  return (dir / ("." + p.filename().string() + ".XXXXXX")).string();
}

}  // namespace

AtomicFile::AtomicFile(std::string final_path) : final_path_(std::move(final_path)) {
  std::string tmpl = temp_template(final_path_);
  // mkostemp opens with O_CREAT | O_EXCL (and O_CLOEXEC here): it fails on any existing name,
  // a symlink included, so it can only create a new file.
  const int fd = ::mkostemp(tmpl.data(), O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(errno_message("cannot create a file for " + final_path_ + " in its directory"));
  temp_path_ = tmpl;
  file_ = ::fdopen(fd, "w");
  if (!file_) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_path_.c_str());
    errno = err;
    throw std::runtime_error(errno_message("cannot write " + final_path_));
  }
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
  if (!file_) return;
  std::fclose(file_);
  file_ = nullptr;
  ::unlink(temp_path_.c_str());
}

void AtomicFile::commit() {
  if (!file_) throw std::runtime_error("cannot write " + final_path_ + ": already closed");
  errno = 0;
  bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  ok = ok && ::fchmod(::fileno(file_), 0666 & ~current_umask()) == 0;
  const int err = errno;
  ok = (std::fclose(file_) == 0) && ok;
  file_ = nullptr;
  if (!ok) {
    ::unlink(temp_path_.c_str());
    errno = err ? err : errno;
    throw std::runtime_error(errno_message("cannot write " + final_path_));
  }
  // rename() replaces the directory entry itself: a symlink at the final path is replaced, not followed.
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const std::string msg = errno_message("cannot write " + final_path_);
    ::unlink(temp_path_.c_str());
    throw std::runtime_error(msg);
  }
}

void write_file_atomically(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  if (!text.empty()) std::fwrite(text.data(), 1, text.size(), f.stream());
  f.commit();
}

void require_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw std::runtime_error(errno_message(path));
  if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory, expected a file");
  if (!S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": not a regular file (a device, FIFO or socket is never read)");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw std::runtime_error(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                             std::to_string(max_bytes) + " bytes occusim reads from such a file");
}

std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  require_regular_file(path, max_bytes);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(errno_message("cannot read " + path));
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string msg = errno_message("cannot read " + path);
      ::close(fd);
      throw std::runtime_error(msg);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {  // the file grew after stat
      ::close(fd);
      throw std::runtime_error(path + ": more than the " + std::to_string(max_bytes) + " bytes occusim reads");
    }
  }
  ::close(fd);
  return text;
}

DirectoryLock::DirectoryLock(const std::string& dir) : path_((fs::path(dir) / ".occusim.lock").string()) {
  const std::string& path = path_;
  // O_NOFOLLOW: a symlink planted as the lock file is refused, never followed.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(errno_message("cannot lock the output directory " + dir + " (" + path + ")"));
  struct flock lk {};
  lk.l_type = F_WRLCK;
  lk.l_whence = SEEK_SET;
  if (::fcntl(fd_, F_SETLK, &lk) == 0) return;
  const int err = errno;
  long holder = 0;
  struct flock probe {};
  probe.l_type = F_WRLCK;
  probe.l_whence = SEEK_SET;
  if (::fcntl(fd_, F_GETLK, &probe) == 0 && probe.l_type != F_UNLCK) holder = probe.l_pid;
  ::close(fd_);
  fd_ = -1;
  if (err != EACCES && err != EAGAIN) {
    errno = err;
    throw std::runtime_error(errno_message("cannot lock the output directory " + dir));
  }
  throw DirectoryBusy(dir + " is in use by another occusim run" +
                          (holder > 0 ? " (pid " + std::to_string(holder) + ")" : std::string()) +
                          ": wait for it to end, or write to another directory",
                      holder);
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the fcntl lock
}

void DirectoryLock::remove_and_release() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
  fd_ = -1;
}

}  // namespace occusim::io
