// sightline-info: `sightline-cli info` (io/: ITK and GDCM; no Qt, DCMTK or VTK).
#include "cli/program_main.h"

int main(int argc, char** argv) { return cli::programMain(argc, argv, "sightline-info", {{"info", cli::runInfo}}); }
