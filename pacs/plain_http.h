// One HTTP/1.1 GET over a plain TCP socket (http:// only), its body streamed to a handler
// straight from the socket's reads: the WADO-RS retrieve's path. Qt Network (http_session.h)
// copies each chunk twice and hands it from its HTTP thread to the caller's, which on a
// busy 2-core machine made a series retrieve slower than curl (docs/performance.md); this
// reads as curl does. Timeout on connecting and on every wait for the next bytes.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "pacs/http_session.h"
#include "pacs/transfer_guard.h"

namespace pacs {

struct PlainHttpRequest {
  std::string serverName;  // in error messages
  std::string host;        // name or address, as in the URL
  int port = 80;
  std::string target;      // path and query, percent-encoded
  std::vector<std::pair<std::string, std::string>> headers;
  int timeoutMs = 30000;
  TransferGuard* guard = nullptr;  // a retrieve's deadline and minimum rate (transfer_guard.h)
};

// A 200 answer's body goes to onData (return false to cancel: the connection is closed);
// any other status keeps its body in the reply. Throws std::runtime_error when connecting
// fails, the server does not answer in time, or the connection breaks before the answer's
// end (MalformedHttp, from http_response.h, for an answer that is not HTTP).
HttpReply plainHttpGet(const PlainHttpRequest& request, const HttpSession::DataHandler& onData);

}  // namespace pacs
