#include "cli/program_main.h"

#include <cstdio>
#include <exception>
#include <string>

#include "cli/terminal_text.h"

int cli::programMain(int argc, char** argv, const char* program, std::initializer_list<ProgramCommand> commands) {
  const std::string name = argc < 2 ? "" : argv[1];
  if (name == "--version") {
    std::printf("%s %s\n", program, SIGHTLINE_VERSION);
    return 0;
  }
  for (const ProgramCommand& c : commands) {
    if (name != c.name) continue;
    try {
      return c.run(Args(argv + 2, argv + argc));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", terminalSafe(e.what()).c_str());
      return 1;
    }
  }
  std::fprintf(stderr, "error: %s does not run the command '%s' (see sightline-cli --help)\n", program,
               terminalSafe(name).c_str());
  return 2;
}
