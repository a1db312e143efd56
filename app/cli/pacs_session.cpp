#include "cli/pacs_session.h"

#include <stdexcept>

#include "cli/number_args.h"
#include "cli/password_prompt.h"
#include "pacs/password.h"

namespace cli {

PacsSession openPacsSession(const Args& args) {
  std::string serversFile = pacs::defaultServersPath(), name;
  pacs::ClientOptions options;
  PacsSession s;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool shared = a == "--servers" || a == "--server" || a == "--timeout" || a == "--deadline" || a == "--min-rate";
    if (!shared) {
      s.rest.push_back(a);
      continue;
    }
    if (i + 1 >= args.size()) throw std::runtime_error(a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--servers") {
      serversFile = v;
    } else if (a == "--server") {
      name = v;
    } else if (a == "--timeout") {
      options.timeoutS = parseNumber(a, v);
      if (!(options.timeoutS >= 1 && options.timeoutS <= 3600)) throw std::runtime_error("--timeout must be 1..3600 s");
    } else if (a == "--deadline") {  // the whole command (docs/pacs.md, "Deadline and minimum rate")
      options.deadlineS = parseNumber(a, v);
      if (!(options.deadlineS >= 0 && options.deadlineS <= 7 * 86400))
        throw std::runtime_error("--deadline must be 0 (none) to 604800 s");
    } else {
      options.minRateKBps = parseNumber(a, v);
      if (!(options.minRateKBps >= 0 && options.minRateKBps <= 1e6))
        throw std::runtime_error("--min-rate must be 0 (none) to 1000000 KB/s");
    }
  }
  if (name.empty()) throw std::runtime_error("--server NAME is required (a name in " + serversFile + ")");
  s.server = pacs::findServer(pacs::readServersFile(serversFile), name);
  s.client = pacs::makeClient(s.server, pacs::passwordFor(s.server, promptPassword), options);
  return s;
}

}  // namespace cli
