// sightline-cli pacs studies [--patient-name P] [--patient-id ID] [--date YYYYMMDD[-YYYYMMDD]]
//   [--modality M] [--accession A] [--json]   and   pacs series --study UID [--json]
// Server strings are escaped for the terminal; the JSON form escapes them by construction.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <stdexcept>

#include "cli/pacs_session.h"
#include "cli/terminal_text.h"

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

void printJson(const QJsonObject& o) {
  std::fputs(cli::jsonTerminalSafe(QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString()).c_str(), stdout);
}

std::string count(int n) { return n < 0 ? "?" : std::to_string(n); }

}  // namespace

int cli::runPacsStudies(PacsSession& s) {
  pacs::StudyQuery query;
  bool json = false;
  for (size_t i = 0; i < s.rest.size(); ++i) {
    const std::string& a = s.rest[i];
    if (a == "--json") {
      json = true;
      continue;
    }
    std::string* field = a == "--patient-name" ? &query.patientName
                         : a == "--patient-id" ? &query.patientId
                         : a == "--date"       ? &query.date
                         : a == "--modality"   ? &query.modality
                         : a == "--accession"  ? &query.accession
                                               : nullptr;
    if (!field) throw std::runtime_error("unknown option '" + a + "' for studies");
    if (i + 1 >= s.rest.size()) throw std::runtime_error(a + " needs a value");
    *field = s.rest[++i];
  }
  const auto studies = s.client->findStudies(query);
  if (json) {
    QJsonArray list;
    for (const auto& st : studies) {
      QJsonArray modalities;
      for (const auto& m : st.modalities) modalities.append(q(m));
      list.append(QJsonObject{{"uid", q(st.uid)}, {"patient_name", q(st.patientName)}, {"patient_id", q(st.patientId)},
                              {"date", q(st.date)}, {"description", q(st.description)}, {"modalities", modalities},
                              {"series", st.series}, {"images", st.images}});
    }
    printJson({{"studies", list}});
    return 0;
  }
  for (const auto& st : studies) {
    std::string modalities;
    for (const auto& m : st.modalities) modalities += (modalities.empty() ? "" : ",") + m;
    std::printf("study %s\n  patient:     %s (%s)\n  date:        %s\n  description: %s\n  modalities:  %s\n"
                "  series:      %s\n  images:      %s\n",
                shownUid(st.uid).c_str(), terminalSafe(st.patientName).c_str(), terminalSafe(st.patientId).c_str(),
                terminalSafe(st.date).c_str(), terminalSafe(st.description).c_str(), terminalSafe(modalities).c_str(),
                count(st.series).c_str(), count(st.images).c_str());
  }
  return 0;
}

int cli::runPacsSeries(PacsSession& s) {
  std::string study;
  bool json = false;
  for (size_t i = 0; i < s.rest.size(); ++i) {
    const std::string& a = s.rest[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--study" && i + 1 < s.rest.size()) {
      study = s.rest[++i];
    } else {
      throw std::runtime_error("unknown option '" + a + "' for series (usage: series --study UID [--json])");
    }
  }
  if (study.empty()) throw std::runtime_error("series needs --study UID");
  const auto series = s.client->findSeries(study);
  if (json) {
    QJsonArray list;
    for (const auto& se : series) {
      list.append(QJsonObject{{"uid", q(se.uid)}, {"number", se.number}, {"modality", q(se.modality)},
                              {"description", q(se.description)}, {"images", se.images}});
    }
    printJson({{"series", list}});
    return 0;
  }
  for (const auto& se : series) {
    std::printf("series %s\n  number:      %s\n  modality:    %s\n  description: %s\n  images:      %s\n",
                shownUid(se.uid).c_str(), count(se.number).c_str(), terminalSafe(se.modality).c_str(),
                terminalSafe(se.description).c_str(), count(se.images).c_str());
  }
  return 0;
}
