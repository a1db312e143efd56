#include "ui/document/study_document.h"

#include <QUndoCommand>

namespace ui {

// One step: the state before and after. Snapshots instead of per-tool inverse operations, so
// every tool's undo is exact by construction and no tool can forget to write one.
class StateStep : public QUndoCommand {
 public:
  StateStep(StudyDocument* document, DocumentState before, DocumentState after, const QString& text)
      : QUndoCommand(text), document_(document), before_(std::move(before)), after_(std::move(after)) {}
  // Undo or redo in the middle of a drag ends the drag where it is: its start is history now.
  void undo() override {
    document_->gestureStart_.reset();
    document_->setState(before_);
  }
  void redo() override {
    document_->gestureStart_.reset();
    document_->setState(after_);
  }

 private:
  StudyDocument* document_;
  DocumentState before_, after_;
};

StudyDocument::StudyDocument(io::StudyIdentity identity, QString sourceLabel, QObject* parent)
    : QObject(parent), identity_(std::move(identity)), sourceLabel_(std::move(sourceLabel)) {}

void StudyDocument::setState(const DocumentState& state) {
  if (state == state_) return;
  state_ = state;
  emit changed();
}

void StudyDocument::initialise(const DocumentState& state) {
  if (stack_.count() == 0 && !inGesture()) setState(state);
}

void StudyDocument::change(const DocumentState& next, const QString& text) {
  if (inGesture()) endGesture(text);
  if (next == state_) return;
  stack_.push(new StateStep(this, state_, next, text));  // push() calls redo(): the state changes
}

void StudyDocument::beginGesture() {
  if (inGesture()) endGesture(QString());
  gestureStart_ = state_;
}

void StudyDocument::updateGesture(const DocumentState& live) {
  if (!inGesture()) beginGesture();
  setState(live);
}

void StudyDocument::endGesture(const QString& text) {
  if (!inGesture()) return;
  DocumentState before = std::move(*gestureStart_);
  gestureStart_.reset();
  if (before == state_) return;
  const DocumentState after = state_;
  state_ = before;  // the step's redo() puts `after` back (and emits nothing: it is what is shown)
  const QSignalBlocker quiet(this);
  stack_.push(new StateStep(this, std::move(before), after, text));
}

void StudyDocument::cancelGesture() {
  if (!inGesture()) return;
  DocumentState before = std::move(*gestureStart_);
  gestureStart_.reset();
  setState(before);
}

std::string StudyDocument::key() const { return documentKey(identity_, sourceLabel_); }

std::string documentKey(const io::StudyIdentity& identity, const QString& sourceLabel) {
  if (!identity.studyUid.empty()) return "study:" + identity.patientId + "\n" + identity.studyUid;
  return "source:" + sourceLabel.toStdString();
}

}  // namespace ui
