#include "ui/document/autosave.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QTimer>
#include <cstdio>

namespace ui {

Autosave::Autosave(Current current, QObject* parent)
    : QObject(parent), current_(std::move(current)), timer_(new QTimer(this)) {
  timer_->setSingleShot(true);
  timer_->setInterval(kDelayMs);
  connect(timer_, &QTimer::timeout, this, &Autosave::writeNow);
}

Autosave::~Autosave() {
  for (const std::string& key : written_) QFile::remove(pathFor(key));
}

QString Autosave::folder() {
  QString state = qEnvironmentVariable("XDG_STATE_HOME");
  if (state.isEmpty()) state = QDir::homePath() + "/.local/state";
  return state + "/sightline/autosave";
}

QString Autosave::pathFor(const std::string& documentKey) {
  // The key names the patient and study: the file is named by its hash, not by them.
  const QByteArray hash = QCryptographicHash::hash(QByteArray::fromStdString(documentKey), QCryptographicHash::Sha256);
  return folder() + "/" + QString::fromLatin1(hash.toHex().left(32)) + ".json";
}

void Autosave::schedule() {
  if (!timer_->isActive()) timer_->start();
}

void Autosave::writeNow() {
  timer_->stop();
  const auto now = current_();
  if (!now || held_.count(now->first)) return;
  const std::string& key = now->first;
  if (!QDir().mkpath(folder())) {
    lastError_ = "cannot make " + folder();
    return;
  }
  // A study opened and left untouched has nothing to recover.
  if (now->second.document.empty() && !written_.count(key)) return;
  try {
    writeSessionFile(pathFor(key).toStdString(), now->second);
    written_.insert(key);
    lastError_.clear();
  } catch (const SessionError& e) {
    lastError_ = QString::fromStdString(e.what());
    std::fprintf(stderr, "warning: autosave: %s\n", e.what());
  }
}

std::optional<Session> Autosave::leftBehind(const std::string& documentKey) const {
  const QString path = pathFor(documentKey);
  if (!QFile::exists(path)) return std::nullopt;
  try {
    return readSessionFile(path.toStdString());
  } catch (const SessionError& e) {
    std::fprintf(stderr, "warning: autosave not restorable, removed: %s\n", e.what());
    QFile::remove(path);
    return std::nullopt;
  }
}

void Autosave::discard(const std::string& documentKey) {
  QFile::remove(pathFor(documentKey));
  written_.erase(documentKey);
}

void Autosave::hold(const std::string& documentKey) { held_.insert(documentKey); }

void Autosave::release(const std::string& documentKey) {
  held_.erase(documentKey);
  schedule();
}

}  // namespace ui
