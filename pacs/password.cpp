#include "pacs/password.h"

#include <cstdlib>
#include <stdexcept>

namespace pacs {

std::string passwordFor(const Server& server, const PasswordPrompt& prompt) {
  if (server.user.empty()) return {};
  if (!server.passwordEnv.empty()) {
    if (const char* value = std::getenv(server.passwordEnv.c_str())) return value;
  }
  if (!prompt) {
    throw std::runtime_error("server '" + server.name + "' needs a password: set " +
                             (server.passwordEnv.empty() ? std::string("\"password-env\" in the servers file")
                                                         : "the environment variable " + server.passwordEnv));
  }
  return prompt("password for " + server.user + " on " + server.name + ": ");
}

}  // namespace pacs
