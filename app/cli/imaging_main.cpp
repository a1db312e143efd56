// sightline-imaging: the commands that load a volume or write phantoms (picking, reformat,
// render's reslice, phantom, accuracy), and sr (a measurement report read against a series).
#include "cli/program_main.h"

int main(int argc, char** argv) {
  return cli::programMain(argc, argv, "sightline-imaging",
                          {{"pick", cli::runPick},
                           {"bench-pick", cli::runBenchPick},
                           {"trace", cli::runTrace},
                           {"cpr", cli::runCpr},
#if SIGHTLINE_RENDER
                           {"reslice", cli::runReslice},
#endif
                           {"demo", cli::runDemo},
                           {"study", cli::runStudy},
                           {"sr", cli::runSr},
                           {"segment", cli::runSegment}});
}
