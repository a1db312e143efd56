// sightline-cli study [--out DIR] [--json] [--data DIR]
// Runs the pick study (accuracy/): every method on every case against the analytic
// truth; prints the per-case table and the share within tolerance (or the JSON summary).
#include <QJsonDocument>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "accuracy/cases.h"
#include "accuracy/evaluation.h"
#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/study_output.h"

namespace {

void printTable(const std::vector<accuracy::StudyCase>& cases, const accuracy::StudyResult& r) {
  std::printf("%-34s %-18s %7s %7s %6s", "case", "truth", "front", "centre", "tol");
  for (const auto& m : r.methods) std::printf(" %9.9s", m.key.c_str());
  std::printf("\n%61s(mm along the ray; per method: error in mm, * = outside tolerance, miss = no hit)\n", "");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const accuracy::StudyCase& c = cases[i];
    std::printf("%-34s %-18.18s %7.1f %7.1f %6.2f", c.name.c_str(), c.truth.structure.c_str(), c.truth.sFrontMm,
                c.truth.sCentreMm(), c.toleranceMm);
    for (const accuracy::Outcome& o : r.cases[i].outcomes) {
      if (o.hit) std::printf(" %8.2f%c", o.errorMm, o.within ? ' ' : '*');
      else std::printf(" %9s", "miss");
    }
    std::printf("\n");
  }
  std::printf("\n%-17s %8s %6s %10s %10s %10s\n", "method", "within", "share", "misses", "median mm", "p90 mm");
  for (const accuracy::MethodSummary& s : r.summaries)
    std::printf("%-17s %4d/%-3d %6.2f %10d %10.2f %10.2f\n", s.key.c_str(), s.within, s.cases, s.withinShare,
                s.misses, s.medianErrorMm, s.p90ErrorMm);
}

}  // namespace

int cli::runStudy(const Args& args) {
  // The real volumes: --data, else $SIGHTLINE_DATA; without either the study runs without them.
  const char* dataEnv = std::getenv("SIGHTLINE_DATA");
  std::string outDir, dataDir = dataEnv ? dataEnv : "";
  bool json = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--out") outDir = cli::flagValue(args, i);
    else if (a == "--data") dataDir = cli::flagValue(args, i);
    else if (a == "--json") json = true;
    else throw std::runtime_error("unknown argument '" + a + "' for study");
  }
  if (!outDir.empty()) prepareStudyFolder(outDir);
  if (dataDir.empty())
    std::fprintf(stderr, "note: no --data DIR nor SIGHTLINE_DATA; the real-volume cases are left out\n");
  else if (!std::filesystem::is_directory(std::filesystem::path(dataDir) / "volumes"))
    std::fprintf(stderr, "note: no %s/volumes; the real-volume cases are left out\n", dataDir.c_str());

  const std::vector<accuracy::StudyCase> cases = accuracy::buildCases(dataDir);
  const accuracy::StudyResult result = accuracy::evaluate(cases);
  if (!outDir.empty()) writeStudyFolder(outDir, cases, result);
  if (json) std::printf("%s", QJsonDocument(studySummaryJson(cases, result)).toJson(QJsonDocument::Indented).constData());
  else printTable(cases, result);
  return 0;
}
