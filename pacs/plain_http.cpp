#include "pacs/plain_http.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "pacs/http_response.h"

namespace pacs {

namespace {

class Socket {
 public:
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket() {
    if (fd_ >= 0) ::close(fd_);
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_;
};

[[noreturn]] void fail(const PlainHttpRequest& r, const std::string& what) {
  throw std::runtime_error("server '" + r.serverName + "': " + what);
}

[[noreturn]] void timedOut(const PlainHttpRequest& r) {
  throw std::runtime_error("server '" + r.serverName + "' did not answer within " + std::to_string(r.timeoutMs / 1000) + " s");
}

// Waits until fd is ready for `events`; throws on the timeout, and when the request's guard
// (a retrieve's deadline and minimum rate) says so while waiting.
void await(const PlainHttpRequest& r, int fd, short events) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point giveUp = Clock::now() + std::chrono::milliseconds(r.timeoutMs);
  pollfd p{fd, events, 0};
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(giveUp - Clock::now()).count();
    if (left <= 0) timedOut(r);
    const int wait = r.guard ? r.guard->msUntilCheck(int(left)) : int(left);
    const int n = ::poll(&p, 1, std::min(wait, int(left)));
    if (n > 0) return;
    if (n < 0 && errno != EINTR) fail(r, std::string("poll failed: ") + std::strerror(errno));
    if (r.guard) r.guard->check();
  }
}

std::unique_ptr<Socket> connectTo(const PlainHttpRequest& r) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int e = ::getaddrinfo(r.host.c_str(), std::to_string(r.port).c_str(), &hints, &found);
  if (e != 0) fail(r, "cannot resolve '" + r.host + "': " + ::gai_strerror(e));
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found, &::freeaddrinfo);
  std::string last = "no address";
  for (const addrinfo* a = found; a; a = a->ai_next) {
    auto s = std::make_unique<Socket>(::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol));
    if (s->fd() < 0) continue;
    if (::connect(s->fd(), a->ai_addr, a->ai_addrlen) != 0) {
      if (errno != EINPROGRESS) {
        last = std::strerror(errno);
        continue;
      }
      await(r, s->fd(), POLLOUT);
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(s->fd(), SOL_SOCKET, SO_ERROR, &err, &len);
      if (err != 0) {
        last = std::strerror(err);
        continue;
      }
    }
    const int one = 1;  // the request goes out at once
    ::setsockopt(s->fd(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    return s;
  }
  fail(r, "cannot connect to " + r.host + ":" + std::to_string(r.port) + ": " + last);
}

void sendAll(const PlainHttpRequest& r, int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += size_t(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      await(r, fd, POLLOUT);
    } else {
      fail(r, std::string("sending the request failed: ") + std::strerror(errno));
    }
  }
}

}  // namespace

HttpReply plainHttpGet(const PlainHttpRequest& r, const HttpSession::DataHandler& onData) {
  const auto socket = connectTo(r);
  std::string request = "GET " + r.target + " HTTP/1.1\r\nHost: " + r.host + ":" + std::to_string(r.port) +
                        "\r\nConnection: close\r\n";
  for (const auto& [name, value] : r.headers) request += name + ": " + value + "\r\n";
  sendAll(r, socket->fd(), request + "\r\n");

  HttpReply out;
  const HttpResponseParser* head = nullptr;  // the parser, once built: the body comes after its head
  HttpResponseParser parser([&](const char* data, size_t n) {
    if (out.status == 0) {
      out.status = head->head().status;
      out.contentType = head->head().contentType;
    }
    if (out.status != 200 || !onData) {
      if (out.body.size() < size_t(1) << 26) out.body.append(data, n);
      return true;
    }
    if (!onData(out, data, n)) out.cancelled = true;
    return !out.cancelled;
  });
  head = &parser;
  // Reads go straight to the parser and on to the handler: no copy in between.
  std::vector<char> buffer(size_t(1) << 20);
  for (;;) {
    const ssize_t n = ::recv(socket->fd(), buffer.data(), buffer.size(), 0);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) {
        await(r, socket->fd(), POLLIN);
        continue;
      }
      fail(r, std::string("the connection broke: ") + std::strerror(errno));
    }
    if (r.guard) r.guard->add(uint64_t(n));  // throws past the deadline or below the minimum rate
    if (n == 0) {
      if (out.status == 0) fail(r, "the connection closed without an answer");
      parser.finishAtClose();  // throws when the answer was cut off
      break;
    }
    const bool more = parser.feed(buffer.data(), size_t(n));
    if (parser.headComplete() && out.status == 0) {
      out.status = parser.head().status;
      out.contentType = parser.head().contentType;
    }
    if (!more || parser.complete()) break;
  }
  if (out.status == 401 || out.status == 403) {
    throw std::runtime_error("server '" + r.serverName + "' refused the credentials (HTTP " + std::to_string(out.status) + ")");
  }
  return out;
}

}  // namespace pacs
