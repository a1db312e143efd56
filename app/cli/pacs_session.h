// What every `sightline-cli pacs ...` subcommand shares: --servers FILE (default: the XDG
// config folder's servers.json), --server NAME, --timeout S, the password (environment
// variable or terminal prompt) and the client for the server's protocol.
#pragma once
#include <QCoreApplication>

#include <memory>
#include <string>

#include "cli/commands.h"
#include "pacs/client.h"

namespace cli {

struct PacsSession {
  pacs::Server server;
  std::unique_ptr<pacs::Client> client;
  Args rest;  // the subcommand's own arguments
};

// Takes the shared options out of `args`; throws std::runtime_error on bad ones.
PacsSession openPacsSession(const Args& args);

int runPacsStudies(PacsSession& s);  // cmd_pacs_query.cpp
int runPacsSeries(PacsSession& s);
int runPacsGet(PacsSession& s);      // cmd_pacs_get.cpp

}  // namespace cli
