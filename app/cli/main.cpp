// sightline-cli: the headless face of Sightline (see README "Command line").
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"

namespace {

struct Command {
  const char* name;
  int (*run)(const cli::Args&);
  const char* usage;
};

const Command kCommands[] = {
    {"info", cli::runInfo, "info DIR [--json] [--stats]"},
    {"pick", cli::runPick,
     "pick DIR --ray OX OY OZ DX DY DZ [--preset NAME | --tf FILE] [--method M]\n"
     "       [--position front|centre] [--sample-distance MM] [--series UID] [--json]"},
    {"bench-pick", cli::runBenchPick,
     "bench-pick DIR [--rays N] [--sample-distance MM] [--preset NAME] [--series UID] [--json]\n"
     "       [--sample-distances VOXELS,... [--neighbourhood-sizes K,...]]"},
#if SIGHTLINE_RENDER
    {"reslice", cli::runReslice,
     "reslice DIR --point X Y Z --normal NX NY NZ [--up UX UY UZ] [--size W H] [--pixel MM]\n"
     "       [--slab MM --slab-mode mip|minip|mean] [--series UID] --out FILE.nrrd"},
#endif
    {"demo", cli::runDemo, "demo OUTDIR"},
    {"study", cli::runStudy, "study [--out DIR] [--json] [--data DIR]"},
};

void printHelp() {
  std::printf("usage: sightline-cli COMMAND [ARGS]\n\ncommands:\n");
  for (const auto& c : kCommands) std::printf("  sightline-cli %s\n", c.usage);
  std::printf("\n  sightline-cli --help | --version\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printHelp();
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printHelp();
    return 0;
  }
  if (name == "--version") {
    std::printf("sightline-cli %s\n", SIGHTLINE_VERSION);
    return 0;
  }
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    try {
      return c.run(cli::Args(argv + 2, argv + argc));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "error: unknown command '%s' (try --help)\n", name.c_str());
  return 2;
}
