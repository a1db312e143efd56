// DIMSE (PS3.7) over DCMTK's DcmSCU: C-ECHO, C-FIND (study root), C-GET (storage SOP
// classes offered with the SCP role, so the images come back on the same association;
// no C-MOVE destination to configure on the server) and C-STORE. One association per call.
#pragma once
#include "pacs/client.h"

namespace pacs {

class DimseClient : public Client {
 public:
  DimseClient(const Server& server, const ClientOptions& options);

  void echo() override;
  std::vector<StudyRecord> findStudies(const StudyQuery& query) override;
  std::vector<SeriesRecord> findSeries(const std::string& studyUid, const std::string& seriesUid) override;
  RetrieveOutcome retrieve(const std::string& studyUid, const std::string& seriesUid, RetrieveFolder& folder,
                           const RetrieveProgress& progress) override;
  int store(const std::vector<std::string>& files) override;

 private:
  std::string name_;
  DimseEndpoint endpoint_;
  ClientOptions options_;
  TransferLimits limits_;  // the deadline counts from this client's creation
};

}  // namespace pacs
