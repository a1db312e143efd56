// sightline-cli pacs echo|studies|series|get|store --servers FILE --server NAME ...
// (docs/pacs.md). This file: the dispatch, echo and store.
#include <cstdio>
#include <stdexcept>

#include "cli/pacs_session.h"
#include "cli/terminal_text.h"

namespace {

const char kUsage[] =
    "pacs echo|studies|series|get|store --server NAME [--servers FILE] [--timeout S] [--deadline S] [--min-rate KB/S] ...";

int runEcho(cli::PacsSession& s) {
  if (!s.rest.empty()) throw std::runtime_error("echo takes no arguments besides the server");
  s.client->echo();
  std::printf("server %s answered (%s)\n", cli::terminalSafe(s.server.name).c_str(), s.server.dimse ? "C-ECHO" : "DICOMweb");
  return 0;
}

int runStore(cli::PacsSession& s) {
  if (s.rest.empty()) throw std::runtime_error("store needs one or more DICOM files");
  for (const std::string& f : s.rest) {
    if (!f.empty() && f[0] == '-') throw std::runtime_error("unknown option '" + f + "' for store");
  }
  const int stored = s.client->store(s.rest);
  std::printf("stored %d file%s on %s\n", stored, stored == 1 ? "" : "s", cli::terminalSafe(s.server.name).c_str());
  return 0;
}

}  // namespace

int cli::runPacs(const Args& args) {
  if (args.empty()) throw std::runtime_error(std::string("missing subcommand (usage: ") + kUsage + ")");
  const std::string sub = args[0];
  int (*run)(PacsSession&) = sub == "echo"      ? runEcho
                             : sub == "studies" ? runPacsStudies
                             : sub == "series"  ? runPacsSeries
                             : sub == "get"     ? runPacsGet
                             : sub == "store"   ? runStore
                                                : nullptr;
  if (!run) throw std::runtime_error("unknown pacs subcommand '" + sub + "' (usage: " + kUsage + ")");
  // Qt Network (DICOMweb) needs an application object for its event loop.
  int argc = 1;
  char name[] = "sightline-cli";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  PacsSession session = openPacsSession(Args(args.begin() + 1, args.end()));
  return run(session);
}
