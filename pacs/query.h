// What a PACS is asked and what it answers, the same for DICOMweb and DIMSE. Strings come
// from the server as they are: untrusted, to be escaped before a terminal shows them.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace pacs {

// Empty fields match anything. patientName may hold DICOM wildcards (* and ?);
// date is YYYYMMDD or YYYYMMDD-YYYYMMDD (either end may be left open).
struct StudyQuery {
  std::string patientName, patientId, date, modality, accession;
};

struct StudyRecord {
  std::string uid, patientName, patientId, date, description, accession;
  std::vector<std::string> modalities;
  int series = -1, images = -1;  // -1 when the server did not say
};

struct SeriesRecord {
  std::string studyUid, uid, modality, description;
  int number = -1, images = -1;
};

// Throws std::invalid_argument when a date is not YYYYMMDD[-YYYYMMDD].
void checkStudyQuery(const StudyQuery& query);

// An answer, checked before anything uses or shows it (QIDO-RS JSON and C-FIND alike): values
// that must be UIDs are valid DICOM UIDs (at most 64 digits and dots, no empty component;
// a series record's study UID may be absent), every text value is at most kMaxAnswerText
// bytes, a study lists at most 64 modalities. Throws InvalidAnswer naming the attribute, its
// value cut by shortValue.
struct InvalidAnswer : std::runtime_error {
  using std::runtime_error::runtime_error;
};
constexpr size_t kMaxAnswerText = 1024;  // DICOM's longest of these (PN) is 3 x 64 characters
void checkAnswer(const StudyRecord& study);
void checkAnswer(const SeriesRecord& series);

// A value for a message, quoted: at most 64 bytes of it, and its length when it is longer,
// e.g. '1234...' (50000000 bytes). Not escaped (the terminal's printer escapes).
std::string shortValue(const std::string& value);

}  // namespace pacs
