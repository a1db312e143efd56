#include "pacs/transfer_guard.h"

#include <netinet/in.h>
#include <sys/socket.h>
// After netinet/in.h and instead of netinet/tcp.h: glibc's tcp_info lacks the byte counts.
#include <linux/tcp.h>

#include <cstddef>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pacs {

namespace {

double seconds(TransferGuard::Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

}  // namespace

TransferGuard::TransferGuard(std::string serverName, const TransferLimits& limits, Clock::time_point start)
    : server_(std::move(serverName)), limits_(limits), start_(limits.deadlineFrom), windowStart_(start) {
  if (!(limits_.rateWindowS > 0)) limits_.rateWindowS = 30;
}

void TransferGuard::add(uint64_t n, Clock::time_point now) {
  total_ += n;
  windowBytes_ += n;
  check(now);
}

void TransferGuard::check(Clock::time_point now) {
  if (limits_.deadlineS > 0 && seconds(now - start_) >= limits_.deadlineS) {
    throw TransferTooSlow("server '" + server_ + "': the transfer did not finish within the deadline of " +
                          number(limits_.deadlineS) + " s");
  }
  const double window = seconds(now - windowStart_);
  if (limits_.minRateKBps > 0 && window >= limits_.rateWindowS) {
    const double rate = double(windowBytes_) / 1024.0 / window;
    if (rate < limits_.minRateKBps) {
      char r[32];
      std::snprintf(r, sizeof r, "%.3g", rate);
      throw TransferTooSlow("server '" + server_ + "' sent " + std::to_string(windowBytes_) + " bytes in the last " +
                            number(std::round(window * 10) / 10) + " s (" + r +
                            " KB/s), below the minimum transfer rate of " + number(limits_.minRateKBps) + " KB/s");
    }
    windowStart_ = now;
    windowBytes_ = 0;
  }
}

int TransferGuard::msUntilCheck(int otherwise, Clock::time_point now) const {
  double s = otherwise / 1000.0;
  if (limits_.deadlineS > 0) s = std::min(s, limits_.deadlineS - seconds(now - start_));
  if (limits_.minRateKBps > 0) s = std::min(s, limits_.rateWindowS - seconds(now - windowStart_));
  return std::max(1, int(std::ceil(s * 1000)));
}

bool socketBytesMoved(int fd, uint64_t& bytes) {
  tcp_info info{};
  socklen_t len = sizeof info;
  if (::getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &len) != 0) return false;
  if (len < offsetof(tcp_info, tcpi_bytes_received) + sizeof info.tcpi_bytes_received) return false;
  bytes = info.tcpi_bytes_received + info.tcpi_bytes_acked;
  return true;
}

}  // namespace pacs
