// sightline-cli: the headless face of Sightline (see README "Command line"). A dispatcher
// that links the C++ standard library only: it holds the usage table and execs the lean
// program that implements the command (docs/architecture.md "app/"), so a command pays the
// start-up of only the libraries it uses.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/terminal_text.h"

namespace {

struct Command {
  const char* name;
  const char* program;  // the executable under the programs folder that runs it
  const char* usage;
};

const Command kCommands[] = {
    {"info", "sightline-info", "info DIR [--json] [--stats]"},
    {"pick", "sightline-imaging",
     "pick DIR --ray OX OY OZ DX DY DZ [--preset NAME | --tf FILE] [--method M]\n"
     "       [--position front|centre] [--sample-distance MM] [--renderer gpu|cpu] [--series UID] [--json]\n"
     "       [--sr FILE.dcm] [--mesh FILE.stl|.obj|.ply|.vtp --mesh-opacity A]..."},
    {"bench-pick", "sightline-imaging",
     "bench-pick DIR [--rays N] [--sample-distance MM] [--preset NAME] [--series UID] [--json]\n"
     "       [--sample-distances VOXELS,... [--neighbourhood-sizes K,...]]"},
    {"trace", "sightline-imaging",
     "trace DIR --rays RAYS.json [--preset NAME | --tf FILE] [--series UID] [--json]\n"
     "       [--mrk OUT.mrk.json]"},
    {"cpr", "sightline-imaging",
     "cpr DIR --curve FILE.mrk.json --out FILE.nrrd [--width MM] [--pixel MM]\n"
     "       [--mode straightened|stretched] [--rotation DEG] [--series UID]"},
#if SIGHTLINE_RENDER
    {"reslice", "sightline-imaging",
     "reslice DIR --point X Y Z --normal NX NY NZ [--up UX UY UZ] [--size W H] [--pixel MM]\n"
     "       [--slab MM --slab-mode mip|minip|mean] [--series UID] --out FILE.nrrd"},
#endif
    {"demo", "sightline-imaging", "demo OUTDIR"},
    {"study", "sightline-imaging", "study [--out DIR] [--json] [--data DIR]"},
    {"segment", "sightline-imaging",
     "segment DIR (--ray OX OY OZ DX DY DZ | --seed X Y Z) [--preset NAME | --tf FILE] [--series UID]\n"
     "       [--out LABEL.nrrd] [--mesh OUT.stl] [--seg OUT.dcm] [--json]"},
    {"sr", "sightline-imaging", "sr FILE.dcm --images DIR [--series UID] [--json] [--mrk OUT.mrk.json]"},
    {"pacs", "sightline-pacs",
     "pacs echo|studies|series|get|store --server NAME [--servers FILE] [--timeout S] ...\n"
     "       [--deadline S] [--min-rate KB/S]   (defaults 7200 s and 1 KB/s; 0: none)\n"
     "       studies [--patient-name P] [--patient-id ID] [--date YYYYMMDD[-YYYYMMDD]] [--modality M]\n"
     "               [--accession A] [--json]\n"
     "       series --study UID [--json];  get --series UID | --study UID --out DIR;  store FILE..."},
};

void printHelp() {
  std::printf("usage: sightline-cli COMMAND [ARGS]\n\ncommands:\n");
  for (const auto& c : kCommands) std::printf("  sightline-cli %s\n", c.usage);
  std::printf("\n  sightline-cli --help | --version\n");
}

// The folder of this executable, symlinks resolved (a link in PATH to an installed copy
// still finds that copy's programs).
std::string ownFolder() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return {};
  const std::string self(buf.data(), size_t(n));
  return self.substr(0, self.rfind('/'));
}

// Replaces this process with `program` (same pid, streams, signals and exit code): first
// from the install layout (bin/ -> libexec/sightline/), then beside this executable (the
// build tree). Returns only on failure, with the exit code.
int execProgram(const char* program, char** argv) {
  const std::string folder = ownFolder();
  const std::string candidates[] = {folder + "/" + SIGHTLINE_PROGRAMS_FROM_BIN + "/" + program,
                                    folder + "/" + program};
  for (const std::string& path : candidates) {
    argv[0] = const_cast<char*>(path.c_str());
    execv(path.c_str(), argv);
    if (errno != ENOENT) {
      const int err = errno;
      std::fprintf(stderr, "error: cannot run %s: %s\n", cli::terminalSafe(path).c_str(), std::strerror(err));
      return 126;
    }
  }
  std::fprintf(stderr, "error: %s is missing (a broken installation): neither %s nor %s exists\n", program,
               cli::terminalSafe(candidates[0]).c_str(), cli::terminalSafe(candidates[1]).c_str());
  return 127;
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
    if (name == c.name) return execProgram(c.program, argv);
  }
  std::fprintf(stderr, "error: unknown command '%s' (try --help)\n", cli::terminalSafe(name).c_str());
  return 2;
}
