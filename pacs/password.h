// Where a server's password comes from: the environment variable the servers file names,
// else the caller's prompt. Never from the file, a URL or a command line; nothing here
// prints or logs it.
#pragma once
#include <functional>
#include <string>

#include "pacs/servers_file.h"

namespace pacs {

// Asks the user (the question names user and server); returns the answer.
using PasswordPrompt = std::function<std::string(const std::string& question)>;

// "" when the server has no user. Throws std::runtime_error when a password is needed,
// the variable is unset and there is no prompt.
std::string passwordFor(const Server& server, const PasswordPrompt& prompt);

}  // namespace pacs
