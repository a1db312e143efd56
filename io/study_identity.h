// Whose images a series holds and where they sit: patient, study, series and Frame of
// Reference, as the series' DICOM headers say (all empty for NRRD and other volume files).
// The workstation binds everything it shows, exports and stores to these (ui/document), and
// refuses what belongs to another patient or Frame of Reference. Values are the headers'
// text, untrusted: escape before showing them.
#pragma once
#include <string>

namespace io {

struct StudyIdentity {
  std::string patientName, patientId, patientBirthDate, patientSex, patientAge;
  std::string studyUid, studyDate, studyTime, studyDescription, accessionNumber, institution;
  std::string seriesNumber, seriesDate, seriesTime;
  std::string frameOfReferenceUid;
};

}  // namespace io
