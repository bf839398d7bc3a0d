#include "occusim/io/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace occusim::io {

namespace fs = std::filesystem;

std::string errno_message(const std::string& what) { return what + ": " + std::strerror(errno); }

namespace {

// The process's umask. Reading it means setting it, so it is read once, at the first output (before
// any thread of a study could create a file in between); occusim never changes it.
mode_t current_umask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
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
  // The first error wins; a write that failed earlier (ENOSPC while a row was buffered) leaves
  // ferror set but maybe no errno now: then EIO, never "Success".
  int err = 0;
  errno = 0;
  if (std::fflush(file_) != 0 || std::ferror(file_)) err = errno ? errno : EIO;
  if (!err && ::fchmod(::fileno(file_), 0666 & ~current_umask()) != 0) err = errno;
  if (std::fclose(file_) != 0 && !err) err = errno ? errno : EIO;
  file_ = nullptr;
  if (err) {
    ::unlink(temp_path_.c_str());
    errno = err;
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

std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  // O_NONBLOCK: opening a FIFO (swapped in after any earlier check) returns at once instead of
  // waiting for a writer; the type and size are then checked on the open file itself (fstat).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw FileError(path, std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw FileError(path, std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw FileError(path, "is a directory, not a regular file");
  if (!S_ISREG(st.st_mode))
    throw FileError(path, "not a regular file (a device, FIFO or socket is never read)");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw FileError(path, std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
                                  " bytes occusim reads from such a file");
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) throw FileError(path, std::strerror(errno));
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileError(path, std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes)  // the file grew after fstat
      throw FileError(path, "more than the " + std::to_string(max_bytes) + " bytes occusim reads");
  }
  return text;
}

namespace {

// The pid a holder wrote into the lock file, 0 when unreadable.
long holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::strtol(buf, nullptr, 10) : 0;
}

// Whether fd is still the file at path (not unlinked or replaced by a holder that let go).
bool still_linked(int fd, const std::string& path) {
  struct stat open_st {}, path_st {};
  return ::fstat(fd, &open_st) == 0 && ::lstat(path.c_str(), &path_st) == 0 && open_st.st_nlink > 0 &&
         open_st.st_dev == path_st.st_dev && open_st.st_ino == path_st.st_ino;
}

// The pid into the lock file, for the message of a refused run; only into a file of our own with
// one link (a hard link planted as the lock file is not truncated).
void write_pid_if_own(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1 || st.st_uid != ::geteuid()) return;
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool written = ::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) > 0;
  (void)written;  // the pid is for messages only
}

}  // namespace

// An open-file-description lock (F_OFD_SETLK): it belongs to this open file, so no other fd of the
// process on the same file can release it, and a second lock in the same process conflicts too.
// A lock won on a file its previous holder has just unlinked is retried on the new file.
DirectoryLock::DirectoryLock(const std::string& dir) : path_((fs::path(dir) / ".occusim.lock").string()) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    // O_NOFOLLOW: a symlink planted as the lock file is refused, never followed.
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(errno_message("cannot lock the output directory " + dir + " (" + path_ + ")"));
    struct flock lk {};
    lk.l_type = F_WRLCK;
    lk.l_whence = SEEK_SET;
    if (::fcntl(fd_, F_OFD_SETLK, &lk) != 0) {
      const int err = errno;
      const long holder = holder_pid(fd_);
      ::close(fd_);
      fd_ = -1;
      errno = err;
      if (err != EACCES && err != EAGAIN) throw std::runtime_error(errno_message("cannot lock the output directory " + dir));
      throw DirectoryBusy(dir + " is in use by another occusim run" +
                              (holder > 0 ? " (pid " + std::to_string(holder) + ")" : std::string()) +
                              ": wait for it to end, or write to another directory",
                          holder);
    }
    if (still_linked(fd_, path_)) {
      write_pid_if_own(fd_);
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw std::runtime_error("cannot lock the output directory " + dir + ": its lock file keeps changing");
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the fcntl lock
}

void DirectoryLock::remove_and_release() {
  if (fd_ < 0) return;
  if (still_linked(fd_, path_)) ::unlink(path_.c_str());  // never another run's new lock file
  ::close(fd_);
  fd_ = -1;
}

}  // namespace occusim::io
