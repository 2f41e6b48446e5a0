#pragma once
// Reading and writing files that may be hostile or may fail: only regular files are read, never more than a
// stated limit; every write is atomic (a temporary beside the target, written, flushed to disk, then put in
// place) and checked, and a SIGTERM/SIGINT during a write removes the temporary.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sys {

// Any failure; the message starts with the file's name and says why (the OS's reason where there is one).
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole content of a regular file of at most max_bytes. A FIFO, device or directory is refused without
// blocking on it (opened O_NONBLOCK, checked with fstat before any read); `what` names the file's role and
// limit in the message, e.g. "a mesh file".
std::string read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string_view what);

enum class Replace { no, yes };

// Writes `bytes` to `path` atomically: a temporary `.NAME.tmp-PID-N` beside it (N from a process-wide atomic
// counter, so threads never share one), every write checked, fsync, close, then rename(2) (Replace::yes) or
// link(2) (Replace::no: an existing `path` stays untouched, "already exists"). A file system without hard
// links (vfat, exFAT: link(2) fails with EPERM) gets renameat2(RENAME_NOREPLACE) instead; one that has neither
// is told in the message, and nothing is written rather than risking an overwrite. On any failure the
// temporary is removed, nothing is at `path`, and FileError says why. SIGTERM/SIGINT during the write remove
// the temporary.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes, Replace replace);

// The same, in parts (e.g. an animation frame by frame): the temporary is created by the constructor,
// write() appends, commit() flushes, closes and puts it in place. Destroyed without commit() (an exception, an
// early return), the temporary is removed and nothing is at `path`.
class AtomicFile {
 public:
  AtomicFile(const std::filesystem::path& path, Replace replace);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(std::string_view bytes);
  void commit();
  const std::string& temporary() const { return tmp_; }

 private:
  [[noreturn]] void abandon(const std::string& why);
  std::filesystem::path path_;
  Replace replace_;
  std::string tmp_;
  int slot_ = -1;  // this temporary's entry in the table the signal handler cleans up
  int fd_ = -1;
  bool finished_ = false;  // committed or abandoned: the temporary is gone
};

// A private scratch file for a library that writes only to a named file (OpenImageIO's GIF writer): made by
// mkstemp in $TMPDIR (/tmp without it) as PREFIX-XXXXXX, removed by the destructor, and by SIGTERM/SIGINT
// while it exists (it is in the same table as the temporaries). Throws FileError if it cannot be made.
class ScratchFile {
 public:
  explicit ScratchFile(std::string_view prefix);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int slot_ = -1;
};

// The temporaries and scratch files that exist right now (for tests: a signal must leave none).
int temporaries_in_flight();

// The seam under Replace::no, for tests: how a finished temporary is put in place without replacing. Each
// returns 0 or -1 with errno set, as link(2) and renameat2(2) do. A test selects operations that fail (EPERM
// from link on vfat, EINVAL from a renameat2 the file system does not support) to reach each path.
struct PlaceOperations {
  int (*link)(const char* from, const char* to);
  int (*rename_noreplace)(const char* from, const char* to);
};
PlaceOperations system_place_operations();
// Selects the operations for every later write (not thread-safe: tests only); returns the previous ones.
PlaceOperations select_place_operations(PlaceOperations operations);

}  // namespace sys
