// QIDO-RS answers (the DICOM JSON model, PS3.18 F.2) read into query records. The input
// is untrusted: anything malformed throws MalformedQidoJson (fuzz/fuzz_qido_json.cpp), and
// so does a record that checkAnswer (query.h) refuses: a UID that is not a UID, oversized text.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "pacs/query.h"

namespace pacs {

struct MalformedQidoJson : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<StudyRecord> readQidoStudies(const std::string& json);
std::vector<SeriesRecord> readQidoSeries(const std::string& json);

}  // namespace pacs
