// Files as a careful command-line tool handles them (docs/reliability.md, "Security model"):
// outputs are created under a unique temporary name in their own directory (mkstemp: O_CREAT |
// O_EXCL, so a planted symlink is never followed) and renamed into place only when complete; an
// output directory is held by one run at a time (an advisory lock); inputs must be regular files of
// bounded size (no /dev/zero, no FIFO that never ends). Every I/O error carries strerror(errno).
#pragma once
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace occusim::io {

// "what: No such file or directory": the message of the last failed system call.
std::string errno_message(const std::string& what);

// A file being written under a unique temporary name beside its final path, renamed onto it by
// commit(). Until then the final path keeps its previous content; an uncommitted file is removed.
class AtomicFile {
 public:
  explicit AtomicFile(std::string final_path);  // throws std::runtime_error (with strerror)
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return file_; }
  // Flushes, checks every write, gives the file the usual 0666 & ~umask mode, renames it into place.
  void commit();
  void discard();  // closes and removes the temporary (what the destructor does uncommitted)
  const std::string& final_path() const { return final_path_; }
  const std::string& temp_path() const { return temp_path_; }

 private:
  std::string final_path_, temp_path_;
  std::FILE* file_ = nullptr;
};

// The whole of TEXT to PATH through an AtomicFile.
void write_file_atomically(const std::string& path, std::string_view text);

// An input that cannot be read: what() is "PATH: REASON"; `reason` alone for messages that name the
// file their own way.
struct FileError : std::runtime_error {
  FileError(const std::string& path, std::string why) : std::runtime_error(path + ": " + why), reason(std::move(why)) {}
  std::string reason;
};

// The whole file; throws FileError unless PATH names a regular file (after symlinks) of at most max_bytes: a
// device, a FIFO, a directory or an absurdly large input is refused before anything is read (the
// checks are made on the opened file, so nothing swapped in between can slip through).
std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes);

// Inputs read whole into memory (scenarios, run directories' JSON and CSV) are refused above these.
constexpr std::uintmax_t kMaxScenarioBytes = 64ull << 20;  // a scenario YAML, 64 MiB
constexpr std::uintmax_t kMaxDataBytes = 8ull << 30;       // a CSV or JSON time history, 8 GiB

// Thrown when another process holds the directory's lock.
struct DirectoryBusy : std::runtime_error {
  DirectoryBusy(const std::string& what, long holder_pid) : std::runtime_error(what), pid(holder_pid) {}
  long pid;  // the holder's process id (0 when the system could not tell)
};

// An exclusive advisory lock (fcntl F_OFD_SETLK) on DIR/.occusim.lock, held while this object lives,
// so that two runs into one output directory cannot interleave their files. The lock file stays
// (it holds the holder's pid, for the message of a refused run); the lock itself goes with the
// process, however it ends.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir);  // throws DirectoryBusy, or runtime_error on I/O
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  // Removes the lock file while still holding it, then releases (for a run that leaves nothing).
  void remove_and_release();

 private:
  std::string path_;  // DIR/.occusim.lock
  int fd_ = -1;
};

}  // namespace occusim::io
