#include "accuracy/cases.h"

namespace accuracy {

std::vector<StudyCase> buildCases(const std::string& sharedDataDir) {
  std::vector<StudyCase> out = syntheticCases();
  for (std::vector<StudyCase> more : {anatomyCases(), realVolumeCases(sharedDataDir)})
    for (StudyCase& c : more) out.push_back(std::move(c));
  return out;
}

}  // namespace accuracy
