#include "ui/document/document_library.h"

#include <QAction>
#include <QUndoGroup>

#include "ui/document/study_document.h"

namespace ui {

DocumentLibrary::DocumentLibrary(QObject* parent) : QObject(parent), group_(new QUndoGroup(this)) {
  undo_ = group_->createUndoAction(this, "&Undo");
  undo_->setObjectName("undoAction");
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = group_->createRedoAction(this, "&Redo");
  redo_->setObjectName("redoAction");
  redo_->setShortcuts({QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")});
}

StudyDocument* DocumentLibrary::open(const io::StudyIdentity& identity, const QString& sourceLabel) {
  const std::string key = documentKey(identity, sourceLabel);
  auto it = documents_.find(key);
  if (it == documents_.end()) {
    auto* document = new StudyDocument(identity, sourceLabel, this);
    group_->addStack(document->undoStack());
    it = documents_.emplace(key, document).first;
  }
  current_ = it->second;
  group_->setActiveStack(current_->undoStack());
  return current_;
}

}  // namespace ui
