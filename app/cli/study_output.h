// What `sightline-cli study --out DIR` writes: the summary JSON, per-case tables and the
// data behind docs/accuracy.md's plots (scripts/plot_study.py reads them).
#pragma once
#include <QJsonObject>

#include <string>
#include <vector>

#include "accuracy/evaluation.h"

namespace cli {

// The summary printed by --json: {"cases": N, "methods": {...}, "categories": {...}}.
QJsonObject studySummaryJson(const std::vector<accuracy::StudyCase>& cases, const accuracy::StudyResult& result);

// Creates DIR or reuses it when it is empty or holds an earlier study's output (marked by
// a .sightline-study file); throws std::runtime_error for any other non-empty folder.
void prepareStudyFolder(const std::string& dir);

// study.json (summary + every case), cases.csv (one row per case and method),
// errors.csv (method, case, error/tolerance: the plots' data).
void writeStudyFolder(const std::string& dir, const std::vector<accuracy::StudyCase>& cases,
                      const accuracy::StudyResult& result);

}  // namespace cli
