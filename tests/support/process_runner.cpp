#include "tests/support/process_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/support/file_text.h"

namespace testsupport {
namespace {

// A temporary file for one output stream; removed with this object.
struct CaptureFile {
  std::string path;
  int fd = -1;
  CaptureFile() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/sightline-capture-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd = ::mkstemp(name.data());
    if (fd < 0) throw std::runtime_error("cannot create a capture file in " + pattern);
    path = name.data();
  }
  ~CaptureFile() {
    ::close(fd);
    ::unlink(path.c_str());
  }
  CaptureFile(const CaptureFile&) = delete;
  CaptureFile& operator=(const CaptureFile&) = delete;
};

}  // namespace

std::string ProcessResult::summary() const {
  std::ostringstream s;
  if (timedOut) s << "TIMED OUT after " << seconds << " s";
  else if (!exited) s << "KILLED by signal " << signal;
  else s << "exit " << exitCode;
  s << " in " << seconds << " s; stderr: ";
  std::istringstream lines(err);
  std::string line;
  for (int n = 0; n < 4 && std::getline(lines, line); ++n) s << (n ? " | " : "") << line;
  return s.str();
}

ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessLimits& limits) {
  if (argv.empty()) throw std::invalid_argument("runProcess needs a program");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  CaptureFile out, err;
  const int devNull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    if (limits.addressSpaceBytes > 0) {
      const rlimit as{limits.addressSpaceBytes, limits.addressSpaceBytes};
      if (::setrlimit(RLIMIT_AS, &as) != 0) ::_exit(125);
    }
    ::dup2(devNull, 0);
    ::dup2(out.fd, 1);
    ::dup2(err.fd, 2);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(devNull);

  ProcessResult r;
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (r.seconds > limits.timeoutS) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!r.timedOut && WIFEXITED(status)) {
    r.exited = true;
    r.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  r.out = fileText(out.path);
  r.err = fileText(err.path);
  return r;
}

std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
  std::vector<std::string> found;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.compare(first, prefix.size(), prefix) == 0) found.push_back(line.substr(first));
  }
  return found;
}

}  // namespace testsupport
