// Output files written through an exclusively created temporary file, renamed over the target.
#include "cli/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "dsl/diagnostics.hpp"

namespace selfsim::cli {

namespace {

[[noreturn]] void cannot_write(const std::string& path, const std::string& reason) {
  throw InputError({{path, 0, 0, ""}, "cannot write the file: " + reason, ""});
}

std::string system_reason(int error) {
  std::string text = std::strerror(error);
  if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = static_cast<char>(text[0] + 32);
  return text;
}

// The temporary files of this process, for the signal handler: fixed storage, so that the
// handler reads no memory that the program may be freeing.
constexpr int kSlots = 8;
constexpr std::size_t kPathBytes = 4096;
char temporary_paths[kSlots][kPathBytes];
volatile std::sig_atomic_t slot_used[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
struct sigaction previous_actions[sizeof kSignals / sizeof kSignals[0]];
bool handler_installed[sizeof kSignals / sizeof kSignals[0]];

extern "C" void remove_temporaries_and_die(int signal) {
  for (int slot = 0; slot < kSlots; ++slot) {
    if (slot_used[slot]) ::unlink(temporary_paths[slot]);
  }
  // Then die of the signal as the process would have without us.
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

int used_slots() {
  int used = 0;
  for (int slot = 0; slot < kSlots; ++slot) used += slot_used[slot] ? 1 : 0;
  return used;
}

// Installed while a temporary file exists, over the default action only (an ignored SIGHUP
// stays ignored, a handler of the program's own is not replaced).
void install_handler() {
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) {
    struct sigaction current {};
    if (::sigaction(kSignals[i], nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction ours {};
    ours.sa_handler = remove_temporaries_and_die;
    sigemptyset(&ours.sa_mask);
    for (int other : kSignals) sigaddset(&ours.sa_mask, other);
    handler_installed[i] = ::sigaction(kSignals[i], &ours, &previous_actions[i]) == 0;
  }
}

void uninstall_handler() {
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) {
    if (handler_installed[i]) ::sigaction(kSignals[i], &previous_actions[i], nullptr);
    handler_installed[i] = false;
  }
}

int take_slot(const std::string& temporary) {
  if (temporary.size() >= kPathBytes) return -1;
  for (int slot = 0; slot < kSlots; ++slot) {
    if (slot_used[slot]) continue;
    std::memcpy(temporary_paths[slot], temporary.c_str(), temporary.size() + 1);
    if (used_slots() == 0) install_handler();
    slot_used[slot] = 1;  // after the path is whole: the handler may run at any moment
    return slot;
  }
  return -1;
}

void free_slot(int slot) {
  if (slot < 0) return;
  slot_used[slot] = 0;
  if (used_slots() == 0) uninstall_handler();
}

// Attempts at a free temporary name: PATH.tmp-selfsim, then .1, .2, ...
constexpr int kTemporaryNames = 100;

}  // namespace

// A stream buffer writing to a file descriptor; remembers the first error.
class OutputFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd) { setp(data_, data_ + sizeof data_); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* from = pbase();
    while (error_ == 0 && from < pptr()) {
      const ssize_t written = ::write(fd_, from, static_cast<std::size_t>(pptr() - from));
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) {
        error_ = written < 0 ? errno : EIO;
        break;
      }
      from += written;
    }
    setp(data_, data_ + sizeof data_);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  char data_[1 << 16];
};

void check_output_target(const std::string& path) {
  struct stat status {};
  if (::lstat(path.c_str(), &status) != 0) {
    if (errno == ENOENT) return;  // absent: created (its folder must exist, which open checks)
    cannot_write(path, system_reason(errno));
  }
  if (S_ISREG(status.st_mode)) return;
  if (S_ISLNK(status.st_mode)) {
    cannot_write(path, "it is a symbolic link (links are not followed: name the file itself)");
  }
  if (S_ISDIR(status.st_mode)) cannot_write(path, "it is a directory");
  if (S_ISFIFO(status.st_mode)) cannot_write(path, "it is a pipe (FIFO), not a regular file");
  if (S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode)) {
    cannot_write(path, "it is a device, not a regular file");
  }
  cannot_write(path, "it is not a regular file");
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)), stream_(nullptr) {
  check_output_target(path_);
  struct stat target {};
  const bool exists = ::lstat(path_.c_str(), &target) == 0;
  for (int attempt = 0; attempt < kTemporaryNames && fd_ < 0; ++attempt) {
    temporary_ = path_ + ".tmp-selfsim" + (attempt == 0 ? "" : "." + std::to_string(attempt));
    // O_EXCL: created here, now, by us; a link standing at the name makes it fail (EEXIST).
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) {
      const int error = errno;
      cannot_write(path_,
                   "cannot create the temporary file " + temporary_ + ": " + system_reason(error));
    }
  }
  if (fd_ < 0) {
    cannot_write(path_, "every temporary name from " + path_ + ".tmp-selfsim to .tmp-selfsim." +
                            std::to_string(kTemporaryNames - 1) + " is taken");
  }
  slot_ = take_slot(temporary_);
  // The new file keeps the permissions of the one it replaces.
  if (exists) (void)::fchmod(fd_, target.st_mode & 07777);
  buffer_ = std::make_unique<Buffer>(fd_);
  stream_.rdbuf(buffer_.get());
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  free_slot(slot_);
  slot_ = -1;
}

void OutputFile::commit() {
  stream_.flush();
  int error = buffer_->error();
  if (error == 0 && !stream_) error = EIO;
  if (error == 0 && ::close(fd_) != 0) error = errno;
  fd_ = -1;
  if (error != 0) {
    discard();
    cannot_write(path_, system_reason(error));
  }
  try {
    check_output_target(path_);  // it may have changed while the file was written
  } catch (...) {
    discard();
    throw;
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    error = errno;
    discard();
    cannot_write(path_, system_reason(error));
  }
  temporary_.clear();
  free_slot(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  OutputFile file(path);
  file.stream() << text;
  file.commit();
}

}  // namespace selfsim::cli
