#include "io/isolated_decode.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "io/series.h"

// Present only in sanitizer builds; weak so that other builds link without it.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace io::detail {
namespace {

using Clock = std::chrono::steady_clock;

// The first page of the shared memory: how the child's last request ended.
struct Report {
  enum State : int { Unset = 0, Done = 1, Threw = 2 };
  State state = Unset;
  char message[2000] = {};
};
constexpr std::size_t kReportBytes = 4096;
static_assert(sizeof(Report) <= kReportBytes, "the report must fit its page");
constexpr std::size_t kKeptBytes = std::size_t(16) << 20;  // shared memory kept between requests

// What the parent sends per request, followed by the request's bytes.
struct RequestHeader {
  uint64_t sharedBytes = 0;  // the whole shared memory, report page included
  uint64_t outBytes = 0;
  uint64_t requestBytes = 0;
};

bool writeAll(int fd, const void* data, std::size_t n) {
  auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t put = ::send(fd, p, n, MSG_NOSIGNAL);  // a dead reader must not SIGPIPE us
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0) return false;
    p += put, n -= std::size_t(put);
  }
  return true;
}

bool readAll(int fd, void* data, std::size_t n) {
  auto* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t got = ::read(fd, p, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got, n -= std::size_t(got);
  }
  return true;
}

unsigned char* mapShared(int fd, std::size_t bytes) {
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  return p == MAP_FAILED ? nullptr : static_cast<unsigned char*>(p);
}

// The crash handlers a host installs (libFuzzer's, the sanitizers') would report the child's
// crash as the host's own; in the child a crash must simply end the child.
void restoreDefaultCrashSignals() {
  for (int s : {SIGABRT, SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGTRAP}) std::signal(s, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
}

// The child: one request after another until its socket closes.
[[noreturn]] void serve(int socket, int sharedFd, int stderrFd, pid_t parent, const IsolatedDecoder::Work& work) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the thread that owns us
  if (::getppid() != parent) ::_exit(0);
  restoreDefaultCrashSignals();
  if (stderrFd >= 0) ::dup2(stderrFd, STDERR_FILENO);  // codec chatter goes to the parent's message
  unsigned char* shared = nullptr;
  std::size_t mapped = 0;
  for (RequestHeader h; readAll(socket, &h, sizeof h);) {
    std::string request(h.requestBytes, '\0');
    if (!readAll(socket, request.data(), request.size())) break;
    if (h.sharedBytes != mapped) {
      if (shared) ::munmap(shared, mapped);
      shared = mapShared(sharedFd, h.sharedBytes);
      mapped = h.sharedBytes;
      if (!shared) ::_exit(3);
    }
    auto* report = reinterpret_cast<Report*>(shared);
    try {
      work(request, shared + kReportBytes, h.outBytes);
      report->state = Report::Done;
    } catch (const std::exception& e) {
      std::strncpy(report->message, e.what(), sizeof report->message - 1);
      report->state = Report::Threw;
    } catch (...) {
      std::strncpy(report->message, "unknown failure", sizeof report->message - 1);
      report->state = Report::Threw;
    }
    const char done = 1;
    if (!writeAll(socket, &done, 1)) break;
  }
  ::_exit(0);  // no atexit handlers, no destructors of the parent's objects
}

// The last line the child wrote to stderr (an assertion's text, say), or "".
std::string lastLine(int fd) {
  if (fd < 0) return {};
  const off_t end = ::lseek(fd, 0, SEEK_END);
  if (end <= 0) return {};
  const off_t from = std::max<off_t>(0, end - 512);
  std::string text(std::size_t(end - from), '\0');
  if (::pread(fd, text.data(), text.size(), from) != ssize_t(text.size())) return {};
  text.erase(std::remove(text.begin(), text.end(), '\0'), text.end());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::size_t start = text.find_last_of('\n');
  return start == std::string::npos ? text : text.substr(start + 1);
}

const char* signalName(int s) {
  switch (s) {
    case SIGABRT: return "aborted (SIGABRT), e.g. a failed assertion";
    case SIGSEGV: return "crashed (SIGSEGV)";
    case SIGBUS: return "crashed (SIGBUS)";
    case SIGFPE: return "crashed (SIGFPE)";
    case SIGILL: return "crashed (SIGILL)";
    case SIGKILL: return "was killed (SIGKILL), e.g. out of memory";
    default: return "was ended by a signal";
  }
}

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

double isolatedDecodeTimeoutS(std::size_t bytes) {
  // Generous: GDCM's slowest codec (JPEG 2000) decodes well over 10 MiB/s here.
  return 30.0 + double(bytes) / double(1 << 20);
}

IsolatedDecoder::IsolatedDecoder(Work work) : work_(std::move(work)) {}

IsolatedDecoder::~IsolatedDecoder() {
  stop();
  if (shared_) ::munmap(shared_, sharedBytes_);
  closeFd(sharedFd_);
}

void IsolatedDecoder::start(const std::string& failed) {
  int pair[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
    throw Error(failed + "cannot start a decoder process: " + std::strerror(errno));
  }
  if (sharedFd_ < 0) sharedFd_ = ::memfd_create("sightline-decoded-pixels", MFD_CLOEXEC);
  stderrFd_ = ::memfd_create("sightline-decoder-stderr", MFD_CLOEXEC);
  if (stderrFd_ >= 0) ::fcntl(stderrFd_, F_SETFL, O_APPEND);  // writes land at the end after a truncate
  if (sharedFd_ < 0) {
    ::close(pair[0]), ::close(pair[1]);
    throw Error(failed + "cannot create shared memory: " + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  forker_ = pid_t(::syscall(SYS_gettid));
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(pair[0]), ::close(pair[1]);
    throw Error(failed + "cannot start a decoder process: " + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::close(pair[0]);
    serve(pair[1], sharedFd_, stderrFd_, parent, work_);
  }
  ::close(pair[1]);
  socketFd_ = pair[0];
  pidFd_ = int(::syscall(SYS_pidfd_open, pid_, 0));  // -1 before Linux 5.3: then we poll
}

bool IsolatedDecoder::orphaned() const {
  return ::syscall(SYS_tgkill, ::getpid(), forker_, 0) != 0 && errno == ESRCH;
}

void IsolatedDecoder::ensureStarted() {
  if (pid_ > 0) {
    int status = 0;
    // Still running, and not about to be killed for the end of the thread that forked it.
    if (!orphaned() && ::waitpid(pid_, &status, WNOHANG) != pid_) return;
    stop();  // it died between requests (e.g. with that thread), or is dying: reaped
  }
  start("");
}

void IsolatedDecoder::stop(int* status) {
  // Killing an exited (zombie) child changes nothing: waitpid still reports how it ended.
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  closeFd(pidFd_);
  closeFd(socketFd_);
  closeFd(stderrFd_);
}

void IsolatedDecoder::reserve(std::size_t bytes, const std::string& failed) {
  const std::size_t needed = (kReportBytes + bytes + 4095) / 4096 * 4096;
  if (shared_ && sharedBytes_ >= needed && (sharedBytes_ <= kKeptBytes || needed >= sharedBytes_ / 2)) return;
  if (shared_) ::munmap(shared_, sharedBytes_);
  shared_ = nullptr;
  if (::ftruncate(sharedFd_, off_t(needed)) != 0 || !(shared_ = mapShared(sharedFd_, needed))) {
    sharedBytes_ = 0;
    throw Error(failed + "cannot map " + std::to_string(needed >> 20) + " MiB of shared memory: " + std::strerror(errno));
  }
  sharedBytes_ = needed;
}

const unsigned char* IsolatedDecoder::decode(const std::string& request, std::size_t bytes, const std::string& file,
                                             const std::string& codec, double timeoutS) {
  const std::string failed = "cannot decode '" + file + "' (" + codec + "): ";
  if (pid_ > 0 && orphaned()) stop();  // doomed with its thread: it fails no request
  if (pid_ < 0) start(failed);  // after a crash: normally prepare() has started it already
  reserve(bytes, failed);
  auto* report = reinterpret_cast<Report*>(shared_);
  *report = Report{};
  if (stderrFd_ >= 0 && ::ftruncate(stderrFd_, 0) != 0) closeFd(stderrFd_);

  const RequestHeader header{sharedBytes_, bytes, request.size()};
  bool replied = writeAll(socketFd_, &header, sizeof header) && writeAll(socketFd_, request.data(), request.size());
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeoutS));
  bool timedOut = false, reaped = false;
  int status = 0;
  while (replied) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timedOut = true;
      replied = false;
      break;
    }
    pollfd fds[2] = {{socketFd_, POLLIN, 0}, {pidFd_, POLLIN, 0}};
    const int ready = ::poll(fds, pidFd_ >= 0 ? 2 : 1, int(std::min<long long>(left, pidFd_ >= 0 ? 1000 : 10)));
    if (ready < 0 && errno != EINTR) replied = false;
    if (ready > 0 && (fds[0].revents & POLLIN)) {
      char done = 0;
      replied = readAll(socketFd_, &done, 1);  // false: the child died mid-request
      break;
    }
    if (ready > 0 && ((fds[0].revents & (POLLHUP | POLLERR)) || (pidFd_ >= 0 && fds[1].revents))) {
      replied = false;  // the child has ended
    } else if (pidFd_ < 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped = true;  // no pidfd: ask
      replied = false;
    }
  }
  if (replied && report->state == Report::Done) return shared_ + kReportBytes;
  if (replied && report->state == Report::Threw) throw Error(report->message);

  // The child is gone or must go: say why, and start a fresh one on the next request.
  const std::string said = lastLine(stderrFd_);  // a child that ended has written all it will
  const std::string saying = said.empty() ? "" : ": " + said;
  if (reaped) pid_ = -1;
  stop(&status);
  if (timedOut) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", timeoutS);
    throw Error(failed + "the decoder ran past its time limit (" + limit + " s) and was stopped");
  }
  if (WIFSIGNALED(status)) throw Error(failed + "the decoder " + signalName(WTERMSIG(status)) + saying);
  throw Error(failed + "the decoder ended without a result (exit status " +
              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" + saying);
}

DecoderPool::DecoderPool(IsolatedDecoder::Work work) : work_(std::move(work)) {}

void DecoderPool::growTo(std::size_t count) {
  while (decoders_.size() < count) {
    decoders_.push_back(std::make_unique<IsolatedDecoder>(work_));
    busy_.push_back(false);
  }
}

void DecoderPool::prepare(std::size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  growTo(count);
  for (std::size_t i = 0; i < count; ++i)
    if (!busy_[i]) decoders_[i]->ensureStarted();
}

DecoderPool::Lease DecoderPool::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  growTo(1);
  for (;;) {
    for (std::size_t i = 0; i < busy_.size(); ++i) {
      if (!busy_[i]) {
        busy_[i] = true;
        return Lease(*this, i);
      }
    }
    freed_.wait(lock);
  }
}

DecoderPool::Lease::~Lease() {
  {
    std::lock_guard<std::mutex> lock(pool_.mutex_);
    pool_.busy_[index_] = false;
  }
  pool_.freed_.notify_one();
}

}  // namespace io::detail
