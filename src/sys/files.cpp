#include "sys/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "sys/text.hpp"

namespace sys {
namespace {

namespace fs = std::filesystem;

std::string os_reason(int error) { return std::strerror(error); }

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw FileError(escaped(path.string()) + ": " + why);
}

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// --- temporaries in flight, for the signal handler ---------------------------------------------------------
// A fixed table of slots (no allocation in the handler): a writer claims a slot, copies its temporary's name
// in, then marks it live; the handler unlinks every live name, then re-raises the signal with its previous
// disposition.
constexpr int kSlots = 32;
constexpr std::size_t kNameMax = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 live
  char name[kNameMax];
};
std::array<Slot, kSlots> g_slots;
struct sigaction g_previous[2];
constexpr int kSignals[2] = {SIGTERM, SIGINT};

void remove_temporaries_and_reraise(int sig) {
  for (auto& s : g_slots)
    if (s.state.load() == 2) ::unlink(s.name);
  for (int i = 0; i < 2; ++i)
    if (kSignals[i] == sig) ::sigaction(sig, &g_previous[i], nullptr);
  ::raise(sig);
}

// Installed once, and only over the default disposition: a program that handles or ignores these signals
// itself keeps its own behaviour.
void install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int i = 0; i < 2; ++i) {
      struct sigaction current {};
      if (::sigaction(kSignals[i], nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
      struct sigaction ours {};
      ours.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&ours.sa_mask);
      ours.sa_flags = SA_RESETHAND;
      g_previous[i] = current;
      ::sigaction(kSignals[i], &ours, nullptr);
    }
  });
}

int claim_slot(const std::string& name) {
  if (name.size() >= kNameMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[std::size_t(i)].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[std::size_t(i)].name, name.c_str(), name.size() + 1);
    g_slots[std::size_t(i)].state.store(2);
    return i;
  }
  return -1;  // more writes at once than slots: that temporary is then not removed on a signal
}

void release_slot(int& slot) {
  if (slot >= 0) g_slots[std::size_t(slot)].state.store(0);
  slot = -1;
}

// --- putting a temporary in place without replacing -----------------------------------------------------
int link_file(const char* from, const char* to) { return ::link(from, to); }
int rename_noreplace(const char* from, const char* to) {
#ifdef RENAME_NOREPLACE
  return ::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE);
#else  // a C library without renameat2 (Emscripten's): as a kernel that does not support it
  (void)from, (void)to;
  errno = EINVAL;
  return -1;
#endif
}
PlaceOperations g_place{link_file, rename_noreplace};

// link(2) refuses an existing target, which a plain rename(2) would replace. A file system without hard links
// (vfat, exFAT: a USB stick) says EPERM; renameat2(RENAME_NOREPLACE) refuses the same way there. Where that is
// not supported either (EINVAL), nothing is put in place: the only rename left would replace silently.
// The temporary is gone afterwards either way. Returns "" or why not.
std::string place_without_replacing(const std::string& tmp, const fs::path& path) {
  if (g_place.link(tmp.c_str(), path.c_str()) == 0) {
    ::unlink(tmp.c_str());
    return "";
  }
  int error = errno;
  if (error == EPERM) {
    if (g_place.rename_noreplace(tmp.c_str(), path.c_str()) == 0) return "";
    error = errno;
    if (error == EINVAL || error == ENOSYS || error == ENOTSUP) {
      ::unlink(tmp.c_str());
      return "cannot put the file in place without risking to overwrite one: this file system has no hard links "
             "and no rename that refuses to replace (" + os_reason(error) + "); not written";
    }
  }
  ::unlink(tmp.c_str());
  return error == EEXIST ? "already exists (not overwritten)" : "cannot put the file in place: " + os_reason(error);
}

std::string temporary_beside(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  fs::path tmp = path;
  std::string name(".");  // built by appending: GCC 12 warns (-Wrestrict, wrongly) on "." + std::string
  name += path.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
  tmp.replace_filename(name);
  return tmp.string();
}

}  // namespace

std::string read_regular_file(const fs::path& path, std::uintmax_t max_bytes, std::string_view what) {
  Fd f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (f.fd < 0) fail(path, "cannot open " + std::string(what) + ": " + os_reason(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) fail(path, "cannot read " + std::string(what) + ": " + os_reason(errno));
  if (!S_ISREG(st.st_mode))
    fail(path, "is " + std::string(file_kind(st.st_mode)) + ", not a regular file (" + std::string(what) + ")");
  if (std::uintmax_t(st.st_size) > max_bytes)
    fail(path, std::to_string(st.st_size) + " bytes is larger than the limit for " + std::string(what) + " (" +
                   std::to_string(max_bytes) + " bytes)");
  std::string text;
  text.resize(std::size_t(st.st_size));
  std::size_t done = 0;
  while (true) {
    if (done == text.size()) {  // the file may have grown since fstat: read on, up to the limit
      if (text.size() > max_bytes) fail(path, "grew past the limit for " + std::string(what));
      text.resize(text.size() + 4096);
    }
    const ssize_t n = ::read(f.fd, text.data() + done, text.size() - done);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) fail(path, "cannot read " + std::string(what) + ": " + os_reason(errno));
    if (n == 0) break;
    done += std::size_t(n);
  }
  text.resize(done);
  if (text.size() > max_bytes) fail(path, "grew past the limit for " + std::string(what));
  return text;
}

AtomicFile::AtomicFile(const fs::path& path, Replace replace) : path_(path), replace_(replace) {
  install_signal_handlers();
  tmp_ = temporary_beside(path);
  slot_ = claim_slot(tmp_);
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int error = errno;
    finished_ = true;
    release_slot(slot_);
    fail(path_, "cannot create a temporary file beside it: " + os_reason(error));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!finished_) ::unlink(tmp_.c_str());
  release_slot(slot_);
}

void AtomicFile::abandon(const std::string& why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  finished_ = true;
  release_slot(slot_);
  fail(path_, why);
}

void AtomicFile::write(std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon("cannot write: " + os_reason(n < 0 ? errno : ENOSPC));
    done += std::size_t(n);
  }
}

// Flushed to the disk and closed, each step checked (a full disk may show only at fsync or close on some file
// systems), then put in place.
void AtomicFile::commit() {
  if (::fsync(fd_) != 0 && errno != EINVAL) abandon("cannot write: " + os_reason(errno));  // EINVAL: no fsync here
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0 && errno != EINTR) abandon("cannot write: " + os_reason(errno));
  std::string problem;
  if (replace_ == Replace::no) {
    problem = place_without_replacing(tmp_, path_);
  } else if (::rename(tmp_.c_str(), path_.c_str()) != 0) {  // rename(2) replaces atomically
    problem = "cannot put the file in place: " + os_reason(errno);
    ::unlink(tmp_.c_str());
  }
  finished_ = true;
  release_slot(slot_);
  if (!problem.empty()) fail(path_, problem);
}

void write_file_atomically(const fs::path& path, std::string_view bytes, Replace replace) {
  AtomicFile file(path, replace);
  file.write(bytes);
  file.commit();
}

ScratchFile::ScratchFile(std::string_view prefix) {
  install_signal_handlers();
  const char* tmpdir = std::getenv("TMPDIR");
  const std::string dir = tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp";
  std::string name = dir + "/" + std::string(prefix) + "-XXXXXX";
  // SIGTERM/SIGINT wait while the file is made and entered in the table, so neither can leave it unlisted.
  sigset_t signals, previous;
  sigemptyset(&signals);
  for (const int sig : kSignals) sigaddset(&signals, sig);
  ::pthread_sigmask(SIG_BLOCK, &signals, &previous);
  const int fd = ::mkstemp(name.data());
  const int error = errno;
  if (fd >= 0) {
    ::close(fd);
    slot_ = claim_slot(name);
  }
  ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (fd < 0) fail(dir, "cannot make a scratch file there: " + os_reason(error));
  path_ = std::move(name);
}

ScratchFile::~ScratchFile() {
  ::unlink(path_.c_str());
  release_slot(slot_);
}

PlaceOperations system_place_operations() { return {link_file, rename_noreplace}; }

PlaceOperations select_place_operations(PlaceOperations operations) {
  const PlaceOperations previous = g_place;
  g_place = operations;
  return previous;
}

int temporaries_in_flight() {
  int n = 0;
  for (const auto& s : g_slots) n += s.state.load() == 2 ? 1 : 0;
  return n;
}

}  // namespace sys
