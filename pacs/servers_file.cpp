#include "pacs/servers_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdlib>
#include <initializer_list>
#include <set>
#include <stdexcept>

namespace pacs {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("servers file '" + path + "': " + what);
}

std::string text(const QJsonObject& o, const char* key, const std::string& path, const std::string& where) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) return {};
  if (!v.isString()) fail(path, where + ": \"" + key + "\" must be a string");
  return v.toString().toStdString();
}

// A misspelt key ("verfy") must not silently turn a check off.
void onlyKnownKeys(const QJsonObject& o, std::initializer_list<const char*> known, const char* object,
                   const std::string& path, const std::string& where) {
  for (const QString& key : o.keys()) {
    bool ok = false;
    std::string list;
    for (const char* k : known) {
      ok = ok || key == k;
      list += std::string(list.empty() ? "" : ", ") + "\"" + k + "\"";
    }
    if (!ok) fail(path, where + ": unknown key \"" + key.toStdString() + "\" in \"" + object + "\" (known: " + list + ")");
  }
}

// Relative certificate paths are read from the servers file's folder, wherever the program runs.
std::string besideFile(const std::string& file, const std::string& path) {
  if (file.empty() || file.front() == '/') return file;
  const QFileInfo servers(QString::fromStdString(path));
  return QDir(servers.absolutePath()).filePath(QString::fromStdString(file)).toStdString();
}

DimseTls readTls(const QJsonValue& v, const std::string& path, const std::string& where) {
  if (!v.isObject()) fail(path, where + ": \"tls\" must be an object");
  const QJsonObject o = v.toObject();
  onlyKnownKeys(o, {"ca", "cert", "key", "verify"}, "tls", path, where);
  DimseTls t;
  t.ca = besideFile(text(o, "ca", path, where), path);
  t.cert = besideFile(text(o, "cert", path, where), path);
  t.key = besideFile(text(o, "key", path, where), path);
  if (o.contains("verify")) {
    if (!o.value("verify").isBool()) fail(path, where + ": \"verify\" must be true or false");
    t.verify = o.value("verify").toBool();
  }
  if (t.cert.empty() != t.key.empty()) fail(path, where + ": \"tls\" needs both \"cert\" and \"key\", or neither");
  if (t.verify && t.ca.empty()) fail(path, where + ": \"tls\" needs \"ca\" (the certificate that signed the server's) unless \"verify\" is false");
  return t;
}

DimseEndpoint readDimse(const QJsonValue& v, const std::string& path, const std::string& where) {
  if (!v.isObject()) fail(path, where + ": \"dimse\" must be an object");
  const QJsonObject o = v.toObject();
  onlyKnownKeys(o, {"host", "port", "called-aet", "calling-aet", "tls"}, "dimse", path, where);
  DimseEndpoint d;
  d.host = text(o, "host", path, where);
  d.calledAet = text(o, "called-aet", path, where);
  if (o.contains("calling-aet")) d.callingAet = text(o, "calling-aet", path, where);
  if (o.contains("port")) {
    const double port = o.value("port").toDouble(-1);
    if (port < 1 || port > 65535 || port != int(port)) fail(path, where + ": \"port\" must be 1..65535");
    d.port = int(port);
  }
  if (o.contains("tls")) d.tls = readTls(o.value("tls"), path, where);
  if (d.host.empty() || d.calledAet.empty()) fail(path, where + ": \"dimse\" needs \"host\" and \"called-aet\"");
  for (const std::string* aet : {&d.calledAet, &d.callingAet}) {
    if (aet->size() > 16) fail(path, where + ": AE title '" + *aet + "' is longer than 16 characters");
  }
  return d;
}

}  // namespace

std::string defaultServersPath() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::string(xdg) + "/sightline/servers.json";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.config/sightline/servers.json";
}

std::vector<Server> readServersFile(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) fail(path, file.errorString().toStdString());
  QJsonParseError err{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &err);
  if (err.error != QJsonParseError::NoError) fail(path, "not JSON: " + err.errorString().toStdString());
  if (!doc.isObject() || !doc.object().value("servers").isArray()) fail(path, "needs {\"servers\": [...]}");
  std::vector<Server> servers;
  std::set<std::string> names;
  int n = 0;
  for (const QJsonValue& v : doc.object().value("servers").toArray()) {
    const std::string where = "server " + std::to_string(++n);
    if (!v.isObject()) fail(path, where + " is not an object");
    const QJsonObject o = v.toObject();
    Server s;
    s.name = text(o, "name", path, where);
    if (s.name.empty()) fail(path, where + " has no \"name\"");
    if (!names.insert(s.name).second) fail(path, "server name '" + s.name + "' appears twice");
    if (o.contains("password")) fail(path, "server '" + s.name + "': passwords do not go in this file; use \"password-env\"");
    s.dicomweb = text(o, "dicomweb", path, where);
    s.user = text(o, "user", path, where);
    s.passwordEnv = text(o, "password-env", path, where);
    s.caCertificates = text(o, "ca-certificates", path, where);
    if (o.contains("dimse")) s.dimse = readDimse(o.value("dimse"), path, "server '" + s.name + "'");
    if (s.dicomweb.empty() == !s.dimse) fail(path, "server '" + s.name + "' needs exactly one of \"dicomweb\" and \"dimse\"");
    if (!s.dicomweb.empty() && s.dicomweb.rfind("http://", 0) != 0 && s.dicomweb.rfind("https://", 0) != 0) {
      fail(path, "server '" + s.name + "': \"dicomweb\" must be an http:// or https:// URL");
    }
    if (s.dicomweb.find('@') != std::string::npos) {
      fail(path, "server '" + s.name + "': no credentials in the URL; use \"user\" and \"password-env\"");
    }
    servers.push_back(std::move(s));
  }
  return servers;
}

const Server& findServer(const std::vector<Server>& servers, const std::string& name) {
  std::string known;
  for (const Server& s : servers) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw std::runtime_error("no server named '" + name + "' in the servers file (known: " +
                           (known.empty() ? "none" : known) + ")");
}

}  // namespace pacs
