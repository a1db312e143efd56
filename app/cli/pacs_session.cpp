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
    const bool shared = a == "--servers" || a == "--server" || a == "--timeout";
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
    } else {
      options.timeoutS = parseNumber(a, v);
      if (!(options.timeoutS >= 1 && options.timeoutS <= 3600)) throw std::runtime_error("--timeout must be 1..3600 s");
    }
  }
  if (name.empty()) throw std::runtime_error("--server NAME is required (a name in " + serversFile + ")");
  s.server = pacs::findServer(pacs::readServersFile(serversFile), name);
  s.client = pacs::makeClient(s.server, pacs::passwordFor(s.server, promptPassword), options);
  return s;
}

}  // namespace cli
