// What a PACS is asked and what it answers, the same for DICOMweb and DIMSE. Strings come
// from the server as they are: untrusted, to be escaped before a terminal shows them.
#pragma once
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

}  // namespace pacs
