#include "pacs/query.h"

#include <cctype>
#include <stdexcept>

#include "core/dicom_uid.h"

namespace pacs {

namespace {
void checkUid(const char* what, const std::string& uid) {
  if (!core::isValidDicomUid(uid)) throw InvalidAnswer(std::string(what) + " " + shortValue(uid) + " is not a valid UID");
}

void checkText(const char* what, const std::string& value) {
  if (value.size() > kMaxAnswerText) {
    throw InvalidAnswer(std::string(what) + " is longer than " + std::to_string(kMaxAnswerText) + " bytes (" + shortValue(value) + ")");
  }
}

bool isDate(const std::string& s) {
  if (s.size() != 8) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  const int month = std::stoi(s.substr(4, 2)), day = std::stoi(s.substr(6, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}
}  // namespace

void checkStudyQuery(const StudyQuery& q) {
  if (q.date.empty()) return;
  const size_t dash = q.date.find('-');
  const bool ok = dash == std::string::npos
                      ? isDate(q.date)
                      : (dash == 0 || isDate(q.date.substr(0, dash))) &&
                            (dash + 1 == q.date.size() || isDate(q.date.substr(dash + 1))) && q.date.size() > 1;
  if (!ok) throw std::invalid_argument("date '" + q.date + "' is not YYYYMMDD or YYYYMMDD-YYYYMMDD");
}

std::string shortValue(const std::string& value) {
  if (value.size() <= 64) return "'" + value + "'";
  return "'" + value.substr(0, 64) + "...' (" + std::to_string(value.size()) + " bytes)";
}

void checkAnswer(const StudyRecord& s) {
  checkUid("Study Instance UID", s.uid);
  checkText("Patient's Name", s.patientName);
  checkText("Patient ID", s.patientId);
  checkText("Study Date", s.date);
  checkText("Study Description", s.description);
  checkText("Accession Number", s.accession);
  if (s.modalities.size() > 64) throw InvalidAnswer("Modalities in Study lists more than 64 values");
  for (const std::string& m : s.modalities) checkText("Modalities in Study", m);
}

void checkAnswer(const SeriesRecord& s) {
  if (!s.studyUid.empty()) checkUid("Study Instance UID", s.studyUid);
  checkUid("Series Instance UID", s.uid);
  checkText("Modality", s.modality);
  checkText("Series Description", s.description);
}

}  // namespace pacs
