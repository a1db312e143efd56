// Bounds beyond --timeout's bound on each wait: an overall deadline and a minimum transfer
// rate. A server that trickles (one byte every 2 s) never leaves a wait unanswered, so only
// these end it. Both protocols use one guard per request or association: the DICOMweb reader
// feeds it the bytes it reads (plain_http, http_session), the DIMSE watchdog the socket's byte
// counts (dimse_watchdog). Standard library only; one thread uses a guard.
#pragma once
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace pacs {

// What the guard throws; its message names the server and the bound that was crossed.
struct TransferTooSlow : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TransferLimits {
  double deadlineS = 0;     // counted from deadlineFrom (a client's creation: a command, a GUI job); 0: none
  double minRateKBps = 0;   // KB/s (1 KB = 1024 bytes), measured over each window; 0: none
  double rateWindowS = 30;  // the window (the clients use their timeout)
  std::chrono::steady_clock::time_point deadlineFrom = std::chrono::steady_clock::now();
};

class TransferGuard {
 public:
  using Clock = std::chrono::steady_clock;
  // The first rate window starts at `start` (the request or association).
  TransferGuard(std::string serverName, const TransferLimits& limits, Clock::time_point start = Clock::now());

  // `n` more bytes arrived; then check().
  void add(uint64_t n, Clock::time_point now = Clock::now());
  // Throws TransferTooSlow when the deadline has passed, or when a window has ended with fewer
  // bytes than the minimum rate asks for; else a new window starts when one has ended.
  void check(Clock::time_point now = Clock::now());
  // Milliseconds until check() should run again (a window's end or the deadline; at least 1),
  // or `otherwise` when neither bound is set or both are further away.
  int msUntilCheck(int otherwise, Clock::time_point now = Clock::now()) const;
  uint64_t bytes() const { return total_; }
  void dropMinRate() { limits_.minRateKBps = 0; }  // when the bytes cannot be counted

 private:
  std::string server_;
  TransferLimits limits_;
  Clock::time_point start_, windowStart_;
  uint64_t total_ = 0, windowBytes_ = 0;
};

}  // namespace pacs

namespace pacs {

// Bytes received plus bytes sent and acknowledged so far on a TCP socket (Linux TCP_INFO);
// false when the kernel does not say.
bool socketBytesMoved(int fd, uint64_t& bytes);

}  // namespace pacs
