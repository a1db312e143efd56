// DICOMweb (PS3.18): QIDO-RS queries, WADO-RS retrieves (multipart/related, parsed as it
// streams), STOW-RS stores, all over HttpSession.
#pragma once
#include "pacs/client.h"
#include "pacs/http_session.h"

namespace pacs {

class DicomWebClient : public Client {
 public:
  DicomWebClient(const Server& server, const std::string& password, const ClientOptions& options);

  void echo() override;
  std::vector<StudyRecord> findStudies(const StudyQuery& query) override;
  std::vector<SeriesRecord> findSeries(const std::string& studyUid, const std::string& seriesUid) override;
  RetrieveOutcome retrieve(const std::string& studyUid, const std::string& seriesUid, RetrieveFolder& folder,
                           const RetrieveProgress& progress) override;
  int store(const std::vector<std::string>& files) override;

 private:
  std::string query(const std::string& path, const std::string& parameters);

  std::string name_, root_;
  HttpSession http_;
  TransferLimits limits_;  // a retrieve's deadline and minimum rate
};

}  // namespace pacs
