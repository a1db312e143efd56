#include "pacs/dimse_client.h"

#include <dcmtk/config/osconfig.h>  // must come first
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/dcmtrans.h>
#include <dcmtk/dcmnet/scu.h>
#include <dcmtk/dcmtls/tlslayer.h>

#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "pacs/dcmtk_setup.h"
#include "pacs/dimse_tls.h"
#include "pacs/transfer_guard.h"

namespace pacs {

namespace {

std::string hex(Uint16 status) {
  char s[8];
  std::snprintf(s, sizeof s, "0x%04X", status);
  return s;
}

// A failure once the TCP connection stood: the TLS handshake, or the peer closing or resetting
// the connection right after it (not a rejection, a timeout or an unreachable host).
bool failedInsideTls(const OFCondition& c) {
  if (c.module() == OFM_dcmtls) return true;
  if (c.module() != OFM_dcmnet) return false;
  return c.code() == DULC_TLSERROR || c.code() == DULC_PEERABORTEDASSOCIATION || c.code() == DULC_NETWORKCLOSED ||
         c.code() == DULC_TCPIOERROR;
}

// A DcmSCU whose C-STORE sub-operations (during a C-GET) go into a RetrieveFolder.
class Scu : public DcmSCU {
 public:
  RetrieveFolder* folder = nullptr;
  const RetrieveProgress* progress = nullptr;
  RetrieveOutcome outcome;
  std::exception_ptr failure;

  using DcmSCU::useSecureConnection;  // protected: DCMTK's DcmTLSSCU would fix the layer's options itself

  OFCondition handleSTORERequest(const T_ASC_PresentationContextID, DcmDataset* incoming, OFBool& continueSession,
                                 Uint16& status) override {
    std::unique_ptr<DcmDataset> dataset(incoming);
    status = STATUS_STORE_Refused_OutOfResources;
    if (!folder || !dataset) return EC_IllegalParameter;
    try {
      OFString uid;
      dataset->findAndGetOFString(DCM_SOPInstanceUID, uid);
      E_TransferSyntax xfer = dataset->getOriginalXfer();
      if (xfer == EXS_Unknown) xfer = EXS_LittleEndianExplicit;
      const bool added = folder->add(uid.c_str(), [&](const std::string& temp) {
        DcmFileFormat file(dataset.get(), OFFalse);  // takes the dataset over
        dataset.release();
        const OFCondition c = file.saveFile(temp.c_str(), xfer);
        if (c.bad()) throw std::runtime_error("cannot write '" + temp + "': " + oneLine(c.text()));
      });
      status = STATUS_Success;
      ++outcome.received;
      outcome.written += added ? 1 : 0;
      if (*progress && !(*progress)(outcome.received)) {
        outcome.cancelled = true;
        continueSession = OFFalse;
      }
    } catch (...) {
      failure = std::current_exception();
      continueSession = OFFalse;
    }
    return EC_Normal;
  }
};

// Nagle's algorithm off on an association's socket, as DCMTK does when TCP_NODELAY=1 is in the
// environment (Debian's DCMTK leaves it on otherwise: C-GET 4-5x slower, docs/pacs.md); a
// TCP_NODELAY the user set wins, DCMTK applies it itself. On the socket, not through
// setenv: that ran on a worker thread while other threads read the environment, which glibc
// does not make safe (docs/reliability.md, "The cancel path").
void noDelay(int socket) {
  int on = 1;
  if (const char* v = std::getenv("TCP_NODELAY")) {
    if (std::sscanf(v, "%d", &on) != 1) on = 1;
  }
  if (on) ::setsockopt(socket, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
}

// The transport layer of one association: it hands the connection's socket to a watchdog
// thread that holds the association to the client's deadline and minimum rate
// (transfer_guard.h), from connecting to the end. DCMTK blocks in its reads, each bounded only
// by the timeout, so a server that trickles one byte every 2 s would hold it for ever: when a
// bound is crossed the watchdog shuts the socket down, which ends the blocked read at once, and
// the operation reports why (tripped()). The watchdog counts the socket's bytes (TCP_INFO), so
// TLS and plain TCP are watched alike; for a "tls" server the TLS layer makes the connection.
class WatchedLayer : public DcmTransportLayer {
 public:
  WatchedLayer(const std::string& server, const TransferLimits& limits, DcmTransportLayer* inner)
      : guard_(server, limits), inner_(inner), thread_([this] { watch(); }) {}
  ~WatchedLayer() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }

  DcmTransportConnection* createConnection(DcmNativeSocketType socket, OFBool secure) override {
    {
      // A copy of the descriptor: the watchdog never touches a number DCMTK has closed and the
      // process has given to another file.
      std::lock_guard<std::mutex> lock(mutex_);
      if (fd_ < 0) fd_ = ::fcntl(socket, F_DUPFD_CLOEXEC, 0);
    }
    noDelay(socket);  // before the association request goes out
    // DcmSCU asks for a "secure" connection from any layer it was given (see open()).
    return inner_ ? inner_->createConnection(socket, secure) : DcmTransportLayer::createConnection(socket, OFFalse);
  }

  // Why the watchdog cut the connection; "" when it did not.
  std::string tripped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return tripped_;
  }

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    uint64_t last = 0;
    bool counted = false;
    while (!stop_) {
      wake_.wait_for(lock, std::chrono::milliseconds(100));
      if (stop_) return;
      uint64_t moved = last;
      if (fd_ >= 0 && !socketBytesMoved(fd_, moved)) {
        guard_.dropMinRate();  // the kernel does not count: the deadline alone
        moved = last;
      }
      if (!counted && fd_ >= 0) last = 0, counted = true;
      try {
        guard_.add(moved - last);
        last = moved;
      } catch (const TransferTooSlow& e) {
        tripped_ = e.what();
        if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
        return;
      }
    }
  }

  TransferGuard guard_;
  DcmTransportLayer* inner_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  int fd_ = -1;
  std::string tripped_;
  std::thread thread_;  // last: starts once everything above is made
};

// A presentation context to offer: an abstract syntax, its transfer syntaxes, our role.
struct Offer {
  const char* abstractSyntax;
  std::vector<const char*> transferSyntaxes;
  T_ASC_SC_ROLE role = ASC_SC_ROLE_DEFAULT;
};

const std::vector<const char*> kUncompressedSyntaxes = {UID_LittleEndianExplicitTransferSyntax,
                                                        UID_LittleEndianImplicitTransferSyntax};

// One negotiated association, for every operation: the network with its timeouts, the AE
// titles, the offered presentation contexts and, for a "tls" server, the TLS layer. Open
// when constructed; aborted when destroyed unless released.
class Association {
 public:
  Association(const std::string& name, const DimseEndpoint& e, const ClientOptions& o, const TransferLimits& limits,
              const std::vector<Offer>& offers)
      : name_(name), endpoint_(e), timeoutS_(Uint32(o.timeoutS < 1 ? 1 : o.timeoutS)), limits_(limits) {
    prepareDcmtk();
    const Uint32 t = timeoutS_;
    scu.setAETitle(e.callingAet.c_str());
    scu.setPeerHostName(e.host.c_str());
    scu.setPeerPort(Uint16(e.port));
    scu.setPeerAETitle(e.calledAet.c_str());
    scu.setConnectionTimeout(Sint32(t));
    scu.setACSETimeout(t);
    scu.setDIMSETimeout(t);
    scu.setDIMSEBlockingMode(DIMSE_NONBLOCKING);
    // A server that stops in the middle of a message is caught by the socket timeouts, which
    // DCMTK keeps process-wide (60 s by default); the last association's timeout wins.
    dcmSocketReceiveTimeout.set(Sint32(t));
    dcmSocketSendTimeout.set(Sint32(t));
    scu.setMaxReceivePDULength(ASC_MAXIMUMPDUSIZE);
    for (const Offer& offer : offers) {
      OFList<OFString> ts;
      for (const char* s : offer.transferSyntaxes) ts.push_back(s);
      scu.addPresentationContext(offer.abstractSyntax, ts, offer.role);
    }
    if (e.tls) tls_ = makeTlsLayer(name_, *e.tls);
    open();
  }
  ~Association() {
    if (scu.isConnected()) scu.abortAssociation();
  }

  T_ASC_PresentationContextID context(const char* abstractSyntax, const char* what) {
    const T_ASC_PresentationContextID id = scu.findAnyPresentationContextID(abstractSyntax, "");
    if (id == 0) throw std::runtime_error("server '" + name_ + "' does not accept " + what);
    return id;
  }

  // A failed operation: the watchdog's reason first (it cut the connection), then what DCMTK
  // says. `images`: how many had arrived in a retrieve (-1: not a retrieve). Once images
  // arrived the server knew us: a connection that ends then was lost, not refused.
  [[noreturn]] void lost(const std::string& during, const OFCondition& c, int images = -1) {
    const std::string why = watched_ ? watched_->tripped() : std::string();
    if (!why.empty()) {
      throw TransferTooSlow(why + (images >= 0 ? " (" + std::to_string(images) + " images had arrived)" : std::string()));
    }
    if (c == DIMSE_NODATAAVAILABLE || c == DIMSE_READPDVFAILED) {
      throw std::runtime_error("server '" + name_ + "' did not answer within " + std::to_string(timeoutS_) +
                               " s (or the connection broke) during " + during);
    }
    if (images > 0) {
      throw std::runtime_error("the connection to server '" + name_ + "' was lost after " + std::to_string(images) +
                               " images (" + oneLine(c.text()) + ")");
    }
    if (c == DUL_PEERABORTEDASSOCIATION) {
      throw std::runtime_error("server '" + name_ + "' aborted the association during " + during +
                               " (does it know calling AE '" + endpoint_.callingAet + "'?)");
    }
    throw std::runtime_error("server '" + name_ + "': " + during + " failed: " + oneLine(c.text()));
  }

  void release() { scu.releaseAssociation(); }

 private:
  void open() {
    OFCondition c = scu.initNetwork();
    if (c.bad()) throw std::runtime_error("DICOM network setup failed: " + oneLine(c.text()));
    // After initNetwork: the layer is set on its network. DcmSCU sets a layer only as its
    // "secure" one, so the watched layer is always set so and asks the TLS layer for a TLS
    // connection, else makes DCMTK's plain TCP one (whose client handshake does nothing).
    watched_ = std::make_unique<WatchedLayer>(name_, limits_, tls_.get());
    c = scu.useSecureConnection(watched_.get());
    if (c.bad()) throw std::runtime_error("server '" + name_ + "': network layer set-up failed: " + oneLine(c.text()));
    c = scu.negotiateAssociation();
    const std::string why = watched_->tripped();
    if (c.bad() && !why.empty()) throw TransferTooSlow(why + " (while opening the association)");
    if (c == DUL_ASSOCIATIONREJECTED) {
      throw std::runtime_error("server '" + name_ + "' rejected the association (called AE '" + endpoint_.calledAet +
                               "', calling AE '" + endpoint_.callingAet + "')");
    }
    const std::string where = endpoint_.host + ":" + std::to_string(endpoint_.port);
    if (endpoint_.tls && failedInsideTls(c)) {
      // Which side refused is a matter of timing: a server that rejects our certificate does so
      // after our half of the handshake (TLS 1.3), so its refusal reaches us as a TLS error, a
      // closed connection or a reset, whichever comes first. One message names both checks.
      const DimseTls& t = *endpoint_.tls;
      throw std::runtime_error(
          "TLS connection with server '" + name_ + "' at " + where + " failed (" + oneLine(c.text()) + "): " +
          (t.verify ? "is \"ca\" '" + t.ca + "' the certificate that signed the server's, " : std::string()) +
          (t.cert.empty() ? std::string("does the server accept clients without a certificate")
                          : "does the server trust \"cert\" '" + t.cert + "'") +
          ", and does it speak TLS on this port?");
    }
    if (c.bad()) {
      // A TLS server answers plain DIMSE by closing the connection (or not at all: the timeout).
      throw std::runtime_error("cannot reach server '" + name_ + "' at " + where + ": " + oneLine(c.text()) +
                               (endpoint_.tls ? "" : " (if the server wants DICOM TLS, add \"tls\" to its \"dimse\" entry)"));
    }
  }

  std::string name_;
  DimseEndpoint endpoint_;
  Uint32 timeoutS_;
  TransferLimits limits_;
  std::unique_ptr<DcmTLSTransportLayer> tls_;  // outlives scu's connection (declared before scu)
  std::unique_ptr<WatchedLayer> watched_;      // after tls_ (it uses it), before scu

 public:
  Scu scu;
};

std::string get(DcmDataset* ds, const DcmTagKey& tag) {
  OFString v;
  if (ds) ds->findAndGetOFStringArray(tag, v);
  return v.c_str();
}

int number(DcmDataset* ds, const DcmTagKey& tag) {
  const std::string s = get(ds, tag);
  try {
    return s.empty() ? -1 : std::stoi(s);
  } catch (const std::exception&) {
    return -1;
  }
}

std::vector<std::string> split(const std::string& multi) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= multi.size() && !multi.empty()) {
    const size_t end = multi.find('\\', start);
    out.push_back(multi.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// Runs a C-FIND and returns the matches' datasets; throws on a refusal.
template <class Record, class Read>
std::vector<Record> find(Association& a, const std::string& name, DcmDataset& keys, Read read) {
  OFList<QRResponse*> responses;
  const OFCondition c = a.scu.sendFINDRequest(a.context(UID_FINDStudyRootQueryRetrieveInformationModel, "queries (C-FIND)"),
                                              &keys, &responses);
  std::vector<Record> out;
  Uint16 final = 0;
  std::string invalid;
  for (QRResponse* r : responses) {
    if (r->m_dataset && DICOM_PENDING_STATUS(r->m_status) && invalid.empty()) {
      Record record = read(r->m_dataset);
      try {
        checkAnswer(record);  // UIDs are UIDs, no oversized text
        out.push_back(std::move(record));
      } catch (const InvalidAnswer& e) {
        invalid = e.what();
      }
    }
    final = r->m_status;
    delete r;
  }
  if (c.bad()) a.lost("a query", c);
  if (!invalid.empty()) throw std::runtime_error("server '" + name + "' answered the query (C-FIND) with a " + invalid);
  if (final != STATUS_Success) {
    throw std::runtime_error("server '" + name + "' refused the query (C-FIND status " + hex(final) + ")");
  }
  a.release();
  return out;
}

}  // namespace

DimseClient::DimseClient(const Server& server, const ClientOptions& options)
    : name_(server.name),
      endpoint_(*server.dimse),
      options_(options),
      limits_{options.deadlineS, options.minRateKBps, options.timeoutS, std::chrono::steady_clock::now()} {}

void DimseClient::echo() {
  Association a(name_, endpoint_, options_, limits_, {{UID_VerificationSOPClass, kUncompressedSyntaxes}});
  const OFCondition c = a.scu.sendECHORequest(0);
  if (c.bad()) a.lost("C-ECHO", c);
  a.release();
}

std::vector<StudyRecord> DimseClient::findStudies(const StudyQuery& q) {
  checkStudyQuery(q);
  Association a(name_, endpoint_, options_, limits_, {{UID_FINDStudyRootQueryRetrieveInformationModel, kUncompressedSyntaxes}});
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "STUDY");
  keys.putAndInsertString(DCM_StudyInstanceUID, "");
  keys.putAndInsertString(DCM_PatientName, q.patientName.c_str());
  keys.putAndInsertString(DCM_PatientID, q.patientId.c_str());
  keys.putAndInsertString(DCM_StudyDate, q.date.c_str());
  keys.putAndInsertString(DCM_StudyDescription, "");
  keys.putAndInsertString(DCM_AccessionNumber, q.accession.c_str());
  keys.putAndInsertString(DCM_ModalitiesInStudy, q.modality.c_str());
  keys.putAndInsertString(DCM_NumberOfStudyRelatedSeries, "");
  keys.putAndInsertString(DCM_NumberOfStudyRelatedInstances, "");
  return find<StudyRecord>(a, name_, keys, [](DcmDataset* ds) {
    StudyRecord s;
    s.uid = get(ds, DCM_StudyInstanceUID);
    s.patientName = get(ds, DCM_PatientName);
    s.patientId = get(ds, DCM_PatientID);
    s.date = get(ds, DCM_StudyDate);
    s.description = get(ds, DCM_StudyDescription);
    s.accession = get(ds, DCM_AccessionNumber);
    s.modalities = split(get(ds, DCM_ModalitiesInStudy));
    s.series = number(ds, DCM_NumberOfStudyRelatedSeries);
    s.images = number(ds, DCM_NumberOfStudyRelatedInstances);
    return s;
  });
}

std::vector<SeriesRecord> DimseClient::findSeries(const std::string& studyUid, const std::string& seriesUid) {
  Association a(name_, endpoint_, options_, limits_, {{UID_FINDStudyRootQueryRetrieveInformationModel, kUncompressedSyntaxes}});
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "SERIES");
  keys.putAndInsertString(DCM_StudyInstanceUID, studyUid.c_str());
  keys.putAndInsertString(DCM_SeriesInstanceUID, seriesUid.c_str());
  keys.putAndInsertString(DCM_Modality, "");
  keys.putAndInsertString(DCM_SeriesDescription, "");
  keys.putAndInsertString(DCM_SeriesNumber, "");
  keys.putAndInsertString(DCM_NumberOfSeriesRelatedInstances, "");
  return find<SeriesRecord>(a, name_, keys, [](DcmDataset* ds) {
    SeriesRecord s;
    s.studyUid = get(ds, DCM_StudyInstanceUID);
    s.uid = get(ds, DCM_SeriesInstanceUID);
    s.modality = get(ds, DCM_Modality);
    s.description = get(ds, DCM_SeriesDescription);
    s.number = number(ds, DCM_SeriesNumber);
    s.images = number(ds, DCM_NumberOfSeriesRelatedInstances);
    return s;
  });
}

RetrieveOutcome DimseClient::retrieve(const std::string& studyUid, const std::string& seriesUid, RetrieveFolder& folder,
                                      const RetrieveProgress& progress) {
  // Every storage class with the SCP role: the server sends the images back on this
  // association as C-STORE sub-operations. Offering compressed syntaxes too keeps images
  // as stored (no transcoding on the server).
  const std::vector<const char*> syntaxes = {UID_LittleEndianExplicitTransferSyntax,
                                             UID_LittleEndianImplicitTransferSyntax,
                                             UID_JPEGProcess14SV1TransferSyntax,
                                             UID_JPEGLSLosslessTransferSyntax,
                                             UID_JPEG2000LosslessOnlyTransferSyntax,
                                             UID_RLELosslessTransferSyntax,
                                             UID_BigEndianExplicitTransferSyntax};
  std::vector<Offer> offers = {{UID_GETStudyRootQueryRetrieveInformationModel, kUncompressedSyntaxes}};
  for (int i = 0; i < numberOfDcmLongSCUStorageSOPClassUIDs; ++i) {
    offers.push_back({dcmLongSCUStorageSOPClassUIDs[i], syntaxes, ASC_SC_ROLE_SCP});
  }
  Association a(name_, endpoint_, options_, limits_, offers);
  a.scu.folder = &folder;
  a.scu.progress = &progress;
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, seriesUid.empty() ? "STUDY" : "SERIES");
  keys.putAndInsertString(DCM_StudyInstanceUID, studyUid.c_str());
  if (!seriesUid.empty()) keys.putAndInsertString(DCM_SeriesInstanceUID, seriesUid.c_str());
  OFList<RetrieveResponse*> responses;
  const OFCondition c =
      a.scu.sendCGETRequest(a.context(UID_GETStudyRootQueryRetrieveInformationModel, "retrieves (C-GET)"), &keys, &responses);
  Uint16 final = STATUS_Success;
  int failedSubOperations = 0;
  for (RetrieveResponse* r : responses) {
    final = r->m_status;
    failedSubOperations = r->m_numberOfFailedSubops;
    delete r;
  }
  if (a.scu.failure) std::rethrow_exception(a.scu.failure);
  if (a.scu.outcome.cancelled) return a.scu.outcome;  // ~Association aborts it
  if (c.bad()) a.lost("the retrieve (after " + std::to_string(a.scu.outcome.received) + " images)", c, a.scu.outcome.received);
  if (DICOM_PENDING_STATUS(final)) {  // the answers stopped before the final one
    throw std::runtime_error("server '" + name_ + "' stopped the retrieve without a final C-GET status after " +
                             std::to_string(a.scu.outcome.received) + " images (the last answer said " + hex(final) +
                             ", pending)");
  }
  if (final != STATUS_Success) {
    throw std::runtime_error("server '" + name_ + "' ended the retrieve with C-GET status " + hex(final) + " (" +
                             std::to_string(failedSubOperations) + " images failed)");
  }
  a.release();
  return a.scu.outcome;
}

int DimseClient::store(const std::vector<std::string>& files) {
  // One presentation context per SOP class and transfer syntax among the files.
  std::vector<std::pair<std::string, std::string>> classes(files.size());
  std::set<std::pair<std::string, std::string>> contexts;
  for (size_t i = 0; i < files.size(); ++i) {
    DcmFileFormat f;
    const OFCondition c = f.loadFile(files[i].c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_metaOnly);
    OFString sopClass, ts;
    f.getMetaInfo()->findAndGetOFString(DCM_MediaStorageSOPClassUID, sopClass);
    f.getMetaInfo()->findAndGetOFString(DCM_TransferSyntaxUID, ts);
    if (c.bad() || sopClass.empty() || ts.empty()) throw std::runtime_error("'" + files[i] + "' is not a DICOM file");
    classes[i] = {sopClass.c_str(), ts.c_str()};
    contexts.insert(classes[i]);
  }
  if (contexts.size() > 127) throw std::runtime_error("more than 127 kinds of DICOM file to store at once");
  std::vector<Offer> offers;
  for (const auto& [sopClass, ts] : contexts) offers.push_back({sopClass.c_str(), {ts.c_str()}});
  Association a(name_, endpoint_, options_, limits_, offers);
  int stored = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const T_ASC_PresentationContextID id = a.scu.findPresentationContextID(classes[i].first.c_str(), classes[i].second.c_str());
    if (id == 0) {
      throw std::runtime_error("server '" + name_ + "' does not accept '" + files[i] + "' (SOP class " + classes[i].first + ")");
    }
    Uint16 status = 0;
    const OFCondition c = a.scu.sendSTORERequest(id, files[i].c_str(), nullptr, status);
    if (c.bad()) a.lost("storing '" + files[i] + "'", c);
    if (status != STATUS_Success) {
      throw std::runtime_error("server '" + name_ + "' refused '" + files[i] + "' (C-STORE status " + hex(status) + ")");
    }
    ++stored;
  }
  a.release();
  return stored;
}

}  // namespace pacs
