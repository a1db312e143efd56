// sightline-cli: the headless face of Sightline (see README "Command line").
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "cli/terminal_text.h"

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
     "       [--position front|centre] [--sample-distance MM] [--series UID] [--json] [--sr FILE.dcm]"},
    {"bench-pick", cli::runBenchPick,
     "bench-pick DIR [--rays N] [--sample-distance MM] [--preset NAME] [--series UID] [--json]\n"
     "       [--sample-distances VOXELS,... [--neighbourhood-sizes K,...]]"},
    {"trace", cli::runTrace,
     "trace DIR --rays RAYS.json [--preset NAME | --tf FILE] [--series UID] [--json]\n"
     "       [--mrk OUT.mrk.json]"},
    {"cpr", cli::runCpr,
     "cpr DIR --curve FILE.mrk.json --out FILE.nrrd [--width MM] [--pixel MM]\n"
     "       [--mode straightened|stretched] [--rotation DEG] [--series UID]"},
#if SIGHTLINE_RENDER
    {"reslice", cli::runReslice,
     "reslice DIR --point X Y Z --normal NX NY NZ [--up UX UY UZ] [--size W H] [--pixel MM]\n"
     "       [--slab MM --slab-mode mip|minip|mean] [--series UID] --out FILE.nrrd"},
#endif
    {"demo", cli::runDemo, "demo OUTDIR"},
    {"study", cli::runStudy, "study [--out DIR] [--json] [--data DIR]"},
    {"pacs", cli::runPacs,
     "pacs echo|studies|series|get|store --server NAME [--servers FILE] [--timeout S] ...\n"
     "       studies [--patient-name P] [--patient-id ID] [--date YYYYMMDD[-YYYYMMDD]] [--modality M]\n"
     "               [--accession A] [--json]\n"
     "       series --study UID [--json];  get --series UID | --study UID --out DIR;  store FILE..."},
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
      std::fprintf(stderr, "error: %s\n", cli::terminalSafe(e.what()).c_str());
      return 1;
    }
  }
  std::fprintf(stderr, "error: unknown command '%s' (try --help)\n", cli::terminalSafe(name).c_str());
  return 2;
}
