#include "cli/study_output.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kMarker = ".sightline-study";

QJsonObject summaryJson(const accuracy::MethodSummary& s) {
  return QJsonObject{{"within_tolerance", s.withinShare},     {"within", s.within},
                     {"misses", s.misses},                    {"median_error_mm", s.medianErrorMm},
                     {"p90_error_mm", s.p90ErrorMm},          {"max_error_mm", s.maxErrorMm},
                     {"median_error_tolerances", s.medianErrorTolerances}};
}

QJsonObject caseJson(const accuracy::StudyCase& c, const accuracy::CaseResult& r,
                     const std::vector<accuracy::StudyMethod>& methods) {
  QJsonObject picks;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const accuracy::Outcome& o = r.outcomes[m];
    QJsonObject p{{"hit", o.hit}, {"within", o.within}};
    if (o.hit) {
      p["s_mm"] = o.sMm;
      p["error_mm"] = o.errorMm;
    } else {
      p["miss"] = QString::fromStdString(o.missReason);
    }
    picks[QString::fromStdString(methods[m].key)] = p;
  }
  return QJsonObject{{"name", QString::fromStdString(c.name)},
                     {"category", QString::fromStdString(c.category)},
                     {"description", QString::fromStdString(c.description)},
                     {"transfer_function", QString::fromStdString(c.scene.tf.name)},
                     {"sample_distance_mm", c.scene.sampleDistanceMm},
                     {"truth",
                      QJsonObject{{"structure", QString::fromStdString(c.truth.structure)},
                                  {"front_mm", c.truth.sFrontMm},
                                  {"centre_mm", c.truth.sCentreMm()},
                                  {"back_mm", c.truth.sBackMm},
                                  {"contribution", c.truth.contribution},
                                  {"runner_up_contribution", c.truth.runnerUpContribution}}},
                     {"tolerance_mm", c.toleranceMm},
                     {"picks", picks}};
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

QJsonObject studySummaryJson(const std::vector<accuracy::StudyCase>& cases, const accuracy::StudyResult& result) {
  QJsonObject methods;
  for (const accuracy::MethodSummary& s : result.summaries) methods[QString::fromStdString(s.key)] = summaryJson(s);
  std::map<std::string, std::vector<int>> byCategory;
  for (std::size_t i = 0; i < cases.size(); ++i) byCategory[cases[i].category].push_back(static_cast<int>(i));
  QJsonObject categories;
  for (const auto& [name, subset] : byCategory) {
    QJsonObject shares;
    for (const accuracy::MethodSummary& s : accuracy::summarize(result, cases, subset))
      shares[QString::fromStdString(s.key)] = s.withinShare;
    categories[QString::fromStdString(name)] =
        QJsonObject{{"cases", static_cast<int>(subset.size())}, {"within_tolerance", shares}};
  }
  return QJsonObject{{"cases", static_cast<int>(cases.size())},
                     {"methods", methods},
                     {"categories", categories},
                     {"tolerance_rule",
                      "within max(largest voxel spacing, thickness/4) of the dominant structure's front or "
                      "centre, whichever is nearer (wysiwyp-front/-centre: their own reference only)"}};
}

void prepareStudyFolder(const std::string& dir) {
  const fs::path p(dir);
  std::error_code ec;
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) throw std::runtime_error("--out " + dir + " is not a folder");
    if (!fs::is_empty(p, ec) && !fs::exists(p / kMarker, ec))
      throw std::runtime_error("--out " + dir + " is not empty and holds no earlier study output; refusing to write there");
  } else if (!fs::create_directories(p, ec)) {
    throw std::runtime_error("cannot create --out folder " + dir + ": " + ec.message());
  }
  writeText(p / kMarker, "written by sightline-cli study; the folder may be overwritten by it\n");
}

void writeStudyFolder(const std::string& dir, const std::vector<accuracy::StudyCase>& cases,
                      const accuracy::StudyResult& result) {
  const fs::path p(dir);
  QJsonObject all = studySummaryJson(cases, result);
  QJsonArray perCase;
  for (std::size_t i = 0; i < cases.size(); ++i) perCase.append(caseJson(cases[i], result.cases[i], result.methods));
  all["per_case"] = perCase;
  writeText(p / "study.json", QJsonDocument(all).toJson(QJsonDocument::Indented).toStdString());

  std::string table = "case,category,structure,front_mm,centre_mm,back_mm,tolerance_mm,method,hit,s_mm,error_mm,within\n";
  std::string errors = "method,case,category,hit,error_mm,tolerance_mm,error_tolerances\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const accuracy::StudyCase& c = cases[i];
    for (std::size_t m = 0; m < result.methods.size(); ++m) {
      const accuracy::Outcome& o = result.cases[i].outcomes[m];
      const std::string& key = result.methods[m].key;
      const std::string err = o.hit ? std::to_string(o.errorMm) : "";
      table += c.name + "," + c.category + ",\"" + c.truth.structure + "\"," + std::to_string(c.truth.sFrontMm) + "," +
               std::to_string(c.truth.sCentreMm()) + "," + std::to_string(c.truth.sBackMm) + "," +
               std::to_string(c.toleranceMm) + "," + key + "," + (o.hit ? "1" : "0") + "," +
               (o.hit ? std::to_string(o.sMm) : "") + "," + err + "," + (o.within ? "1" : "0") + "\n";
      errors += key + "," + c.name + "," + c.category + "," + (o.hit ? "1" : "0") + "," + err + "," +
                std::to_string(c.toleranceMm) + "," + (o.hit ? std::to_string(o.errorMm / c.toleranceMm) : "") + "\n";
    }
  }
  writeText(p / "cases.csv", table);
  writeText(p / "errors.csv", errors);
}

}  // namespace cli
