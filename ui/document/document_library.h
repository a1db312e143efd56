// The documents of the studies opened while the workstation runs, one per study
// (documentKey: patient and study), and the Edit menu's undo and redo, which act on the open
// study's history only. Opening another study makes its document the open one; nothing of
// the previous one is shown, listed or exported with it, and reopening that study gives its
// document back as it was left, history included.
#pragma once
#include <QObject>
#include <QString>
#include <map>
#include <string>

#include "io/study_identity.h"

class QAction;
class QUndoGroup;

namespace ui {

class StudyDocument;

class DocumentLibrary : public QObject {
  Q_OBJECT
 public:
  explicit DocumentLibrary(QObject* parent);

  // The study's document (made on its first opening), now the open one.
  StudyDocument* open(const io::StudyIdentity& identity, const QString& sourceLabel);
  StudyDocument* current() const { return current_; }

  QAction* undoAction() const { return undo_; }  // Ctrl+Z
  QAction* redoAction() const { return redo_; }  // Ctrl+Shift+Z, Ctrl+Y

 private:
  std::map<std::string, StudyDocument*> documents_;
  StudyDocument* current_ = nullptr;
  QUndoGroup* group_;
  QAction* undo_;
  QAction* redo_;
};

}  // namespace ui
