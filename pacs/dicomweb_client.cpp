#include "pacs/dicomweb_client.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUrl>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "pacs/dicom_meta.h"
#include "pacs/multipart.h"
#include "pacs/qido_json.h"

namespace pacs {

namespace {

const char kDicomJson[] = "application/dicom+json";
// transfer-syntax=* asks for the images as stored (no transcoding on the server).
const char kMultipartDicom[] = "multipart/related; type=\"application/dicom\"; transfer-syntax=*";

// DICOM wildcards (* ?), the PN separator (^) and list commas stay literal: Orthanc does
// not decode them in query values. Everything else outside the unreserved set is encoded,
// so a value cannot add parameters (&, =) or end the URL (#).
std::string percentEncoded(const std::string& value) {
  return QUrl::toPercentEncoding(QString::fromStdString(value), "*?^,").toStdString();
}

void addParameter(std::string& params, const char* key, const std::string& value) {
  if (value.empty()) return;
  params += std::string(params.empty() ? "" : "&") + key + "=" + percentEncoded(value);
}

const std::string& checkedUid(const std::string& uid) {
  if (!RetrieveFolder::isValidUid(uid)) throw std::invalid_argument("'" + uid + "' is not a DICOM UID");
  return uid;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string httpError(const std::string& server, const HttpReply& r) {
  return "server '" + server + "' answered HTTP " + std::to_string(r.status);
}

}  // namespace

DicomWebClient::DicomWebClient(const Server& server, const std::string& password, const ClientOptions& options)
    : name_(server.name),
      root_(server.dicomweb),
      http_(server.name, server.user, password, options.timeoutS, server.caCertificates),
      limits_{options.deadlineS, options.minRateKBps, options.timeoutS, std::chrono::steady_clock::now()} {
  while (!root_.empty() && root_.back() == '/') root_.pop_back();
}

std::string DicomWebClient::query(const std::string& path, const std::string& parameters) {
  TransferGuard guard(name_, limits_);
  const HttpReply r = http_.get(root_ + path + (parameters.empty() ? "" : "?" + parameters), kDicomJson, {}, &guard);
  if (r.status == 204) return {};
  if (r.status != 200) throw std::runtime_error(httpError(name_, r) + " to a query");
  return r.body;
}

// Any web server answers HTTP 200 to something; a DICOMweb server answers a study query with
// QIDO-RS JSON (an array of datasets, or no body when it holds no study). The answer is read
// as studies, so a body that is not a QIDO-RS answer fails the echo.
void DicomWebClient::echo() {
  const std::string body = query("/studies", "limit=1");
  try {
    readQidoStudies(body);
  } catch (const MalformedQidoJson& e) {
    throw std::runtime_error("server '" + name_ + "' answered HTTP 200, but not as a DICOMweb server: " + e.what());
  }
}

std::vector<StudyRecord> DicomWebClient::findStudies(const StudyQuery& q) {
  checkStudyQuery(q);
  std::string params;
  addParameter(params, "PatientName", q.patientName);
  addParameter(params, "PatientID", q.patientId);
  addParameter(params, "StudyDate", q.date);
  addParameter(params, "ModalitiesInStudy", q.modality);
  addParameter(params, "AccessionNumber", q.accession);
  for (const char* tag : {"00081030", "00080061", "00201206", "00201208", "00080050"}) addParameter(params, "includefield", tag);
  return readQidoStudies(query("/studies", params));
}

std::vector<SeriesRecord> DicomWebClient::findSeries(const std::string& studyUid, const std::string& seriesUid) {
  std::string params;
  for (const char* tag : {"0008103E", "00200011", "00201209", "0020000D"}) addParameter(params, "includefield", tag);
  if (!seriesUid.empty()) addParameter(params, "SeriesInstanceUID", checkedUid(seriesUid));
  const std::string path = studyUid.empty() ? "/series" : "/studies/" + checkedUid(studyUid) + "/series";
  std::vector<SeriesRecord> series = readQidoSeries(query(path, params));
  for (SeriesRecord& s : series) {
    if (s.studyUid.empty()) s.studyUid = studyUid;
  }
  return series;
}

RetrieveOutcome DicomWebClient::retrieve(const std::string& studyUid, const std::string& seriesUid,
                                         RetrieveFolder& folder, const RetrieveProgress& progress) {
  std::string path = "/studies/" + checkedUid(studyUid);
  if (!seriesUid.empty()) path += "/series/" + checkedUid(seriesUid);
  RetrieveOutcome outcome;
  std::unique_ptr<MultipartParser> parser;
  bool keepGoing = true;
  auto onPart = [&](const std::string&, std::string&& bytes) {
    if (!keepGoing) return;  // cancelled: the rest of this chunk is not written
    const std::string uid = mediaStorageSopInstanceUid(bytes);
    if (uid.empty()) throw std::runtime_error("server '" + name_ + "' sent a part that is not a DICOM file");
    const bool added = folder.add(uid, [&](const std::string& temp) {
      std::ofstream out(temp, std::ios::binary);
      out.write(bytes.data(), std::streamsize(bytes.size()));
      out.close();
      if (!out) throw std::runtime_error("cannot write '" + temp + "'");
    });
    ++outcome.received;
    outcome.written += added ? 1 : 0;
    if (progress && !progress(outcome.received)) keepGoing = false;
  };
  TransferGuard guard(name_, limits_);
  const HttpReply r = http_.get(root_ + path, kMultipartDicom, [&](const HttpReply& head, const char* data, size_t n) {
    if (!parser) {
      const std::string boundary = multipartBoundary(head.contentType);
      if (boundary.empty()) throw std::runtime_error("server '" + name_ + "' answered a retrieve without a multipart body");
      parser = std::make_unique<MultipartParser>(boundary, onPart);
    }
    parser->feed(data, n);
    // Past the close delimiter nothing more is needed: stop without waiting for the server
    // (or a TLS proxy) to close the connection.
    return keepGoing && !parser->complete();
  }, &guard);
  if (parser && parser->complete()) return outcome;
  if (r.cancelled) {
    outcome.cancelled = true;
    return outcome;
  }
  if (r.status == 404) throw std::runtime_error("server '" + name_ + "' has no such " + (seriesUid.empty() ? "study" : "series"));
  if (r.status != 200) throw std::runtime_error(httpError(name_, r) + " to a retrieve");
  if (!parser) throw std::runtime_error("server '" + name_ + "' sent an empty retrieve answer");
  parser->finish();
  return outcome;
}

int DicomWebClient::store(const std::vector<std::string>& files) {
  std::mt19937_64 random(std::random_device{}());
  const std::string boundary = "sightline-" + std::to_string(random());
  std::string body;
  for (const std::string& f : files) {
    body += "--" + boundary + "\r\nContent-Type: application/dicom\r\n\r\n" + readFile(f) + "\r\n";
  }
  body += "--" + boundary + "--\r\n";
  const HttpReply r =
      http_.post(root_ + "/studies", "multipart/related; type=\"application/dicom\"; boundary=" + boundary, body, kDicomJson);
  // 200: all stored; 202: some failed (FailedSOPSequence, 0008,1198); 409: none stored.
  int failed = 0;
  if (!r.body.empty()) {
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(r.body));
    failed = doc.object().value("00081198").toObject().value("Value").toArray().size();
  }
  if (r.status != 200 && r.status != 202 && r.status != 409) throw std::runtime_error(httpError(name_, r) + " to a store");
  if (r.status != 200 || failed > 0) {
    throw std::runtime_error("server '" + name_ + "' refused " + std::to_string(failed ? failed : int(files.size())) + " of " +
                             std::to_string(files.size()) + " files (HTTP " + std::to_string(r.status) + ")");
  }
  return int(files.size());
}

}  // namespace pacs
