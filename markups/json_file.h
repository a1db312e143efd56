// The guarded read every Sightline JSON file gets (markups files, transfer functions, the
// CLI's rays files): an existing regular file no larger than the caller's cap, read whole and
// parsed as one JSON document. Qt Core only, like the markups file beside it.
#pragma once
#include <QByteArray>
#include <QJsonDocument>
#include <QtGlobal>
#include <functional>
#include <stdexcept>
#include <string>

namespace markups {

// The problem alone ("does not exist", "invalid JSON: ..."): each reader prefixes its kind
// of file and the path, so the user sees one line naming the file.
class JsonFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws JsonFileError when the path does not exist, is not a regular file (a folder, a
// FIFO: never opened, so never a hang), is larger than maxBytes (the text is the reader's
// own, tooLarge(size in bytes)), cannot be opened, or is not JSON (NaN is not JSON).
QJsonDocument readJsonFile(const std::string& path, qint64 maxBytes,
                           const std::function<std::string(qint64 bytes)>& tooLarge);

// The bytes as one JSON document; throws JsonFileError("invalid JSON: <Qt's reason>").
QJsonDocument parseJson(const QByteArray& bytes);

}  // namespace markups
