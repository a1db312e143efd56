// Crash recovery (docs/ui.md, "Sessions and crash recovery"): every change of the open
// study's document is written, within kDelayMs, atomically to one session file per study
// under $XDG_STATE_HOME/sightline/autosave (~/.local/state when unset). A clean exit removes
// the files this process wrote; after a crash or kill -9 they stay, and opening the same
// study offers to restore (MainWindow). While an offer is open that study's file is not
// overwritten.
#pragma once
#include <QObject>
#include <QString>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "ui/document/session_file.h"

class QTimer;

namespace ui {

class Autosave : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDelayMs = 250;  // changes closer than this are written together

  // current(): the session to write now and its document key, none when nothing is open.
  using Current = std::function<std::optional<std::pair<std::string, Session>>()>;
  Autosave(Current current, QObject* parent);
  ~Autosave() override;  // a clean exit: removes what this process wrote

  static QString folder();
  static QString pathFor(const std::string& documentKey);

  void schedule();  // something changed
  void writeNow();
  // A crash's autosave of this study, if one is there (unreadable ones are removed).
  std::optional<Session> leftBehind(const std::string& documentKey) const;
  void discard(const std::string& documentKey);
  void hold(const std::string& documentKey);     // an offer to restore is open: do not overwrite
  void release(const std::string& documentKey);  // and write again
  QString lastError() const { return lastError_; }

 private:
  Current current_;
  QTimer* timer_;
  std::set<std::string> written_, held_;
  QString lastError_;
};

}  // namespace ui
