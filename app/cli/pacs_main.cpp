// sightline-pacs: `sightline-cli pacs ...` (pacs/: DCMTK, Qt Core and Network; no ITK, GDCM or VTK).
#include "cli/program_main.h"

int main(int argc, char** argv) { return cli::programMain(argc, argv, "sightline-pacs", {{"pacs", cli::runPacs}}); }
