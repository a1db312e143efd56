// One PACS connection, whatever the protocol: DICOMweb (dicomweb_client.h) or DIMSE
// (dimse_client.h). Calls block; errors throw std::runtime_error with one line that says
// what the server did (refused credentials, rejected the AE title, no answer in time, ...).
// Each thread uses its own Client. DICOMweb needs a QCoreApplication in the process.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pacs/query.h"
#include "pacs/retrieve_folder.h"
#include "pacs/servers_file.h"
#include "pacs/transfer_guard.h"

namespace pacs {

struct ClientOptions {
  double timeoutS = 30;  // connecting, and any wait for the next bytes of an answer
  // Beyond each wait (docs/pacs.md, "Deadline and minimum rate"): everything a client does
  // (queries, retrieves; a CLI command, a GUI job) ends by deadlineS after the client was made,
  // and a transfer fails when in any timeoutS seconds fewer bytes than minRateKBps x timeoutS
  // moved (0 turns either off). The defaults let an honest slow link through: 2 h is a 2 GiB
  // study at 300 KB/s; 1 KB/s is far below any working network.
  double deadlineS = 7200;
  double minRateKBps = 1;
};

// Called after each image that arrived; `received` counts this retrieve's images. Return
// false to cancel: the transfer stops, complete images stay in the folder.
using RetrieveProgress = std::function<bool(int received)>;

struct RetrieveOutcome {
  int received = 0;  // images that arrived in this retrieve
  int written = 0;   // of those, the ones that were not in the folder already
  bool cancelled = false;
};

class Client {
 public:
  virtual ~Client() = default;
  virtual void echo() = 0;
  virtual std::vector<StudyRecord> findStudies(const StudyQuery& query) = 0;
  // The series of a study; with seriesUid, that series only (studyUid may then be "").
  virtual std::vector<SeriesRecord> findSeries(const std::string& studyUid, const std::string& seriesUid = "") = 0;
  // One series (seriesUid) or a whole study (seriesUid ""). Throws when the transfer fails;
  // what arrived complete before that stays in the folder.
  virtual RetrieveOutcome retrieve(const std::string& studyUid, const std::string& seriesUid, RetrieveFolder& folder,
                                   const RetrieveProgress& progress) = 0;
  // Sends DICOM files; returns how many the server accepted (throws when it refused any).
  virtual int store(const std::vector<std::string>& files) = 0;
};

// The client for the server's protocol. `password` is used only in the protocol's own
// authentication (an HTTP Authorization header), never in a URL.
std::unique_ptr<Client> makeClient(const Server& server, const std::string& password, const ClientOptions& options = {});

}  // namespace pacs
