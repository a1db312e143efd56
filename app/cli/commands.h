// Subcommands of sightline-cli. Each takes the arguments after its name and returns the
// process exit code; errors are printed as one "error: ..." line on stderr.
#pragma once
#include <string>
#include <vector>

namespace cli {

using Args = std::vector<std::string>;

int runInfo(const Args& args);       // cmd_info.cpp     (io)
int runPick(const Args& args);       // cmd_pick.cpp     (picking)
int runBenchPick(const Args& args);  // cmd_bench_pick.cpp
int runDemo(const Args& args);       // cmd_demo.cpp     (phantom generator)
int runStudy(const Args& args);      // cmd_study.cpp    (evaluation)
int runPacs(const Args& args);       // cmd_pacs*.cpp    (PACS: DICOMweb and DIMSE)
int runTrace(const Args& args);      // cmd_trace.cpp    (picking's trace)
int runCpr(const Args& args);        // cmd_cpr.cpp      (reformat)
int runReslice(const Args& args);    // cmd_reslice.cpp  (render: oblique planes and slabs)
int runSegment(const Args& args);  // cmd_segment.cpp  (segment: grow, measure, label/mesh/SEG)
int runSr(const Args& args);         // cmd_sr.cpp       (pacs: measurement reports read back)

}  // namespace cli
