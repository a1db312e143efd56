// The open study as the reader's document (docs/ui.md, "The study is the document"): whose
// images they are (patient, study, Frame of Reference) and what the reader has made
// (DocumentState). Every tool changes it only through change() or a gesture, each one
// undoable step on the document's own QUndoStack; a drag is one gesture, so one step.
// Camera, zoom and scrolling are views, not steps, and never reach the document.
#pragma once
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <optional>
#include <string>

#include "io/study_identity.h"
#include "ui/document/document_state.h"

namespace ui {

class StudyDocument : public QObject {
  Q_OBJECT
 public:
  StudyDocument(io::StudyIdentity identity, QString sourceLabel, QObject* parent = nullptr);

  const io::StudyIdentity& identity() const { return identity_; }
  const QString& sourceLabel() const { return sourceLabel_; }  // the folder, file or "Demo study"
  const DocumentState& state() const { return state_; }
  QUndoStack* undoStack() { return &stack_; }
  const QUndoStack* undoStack() const { return &stack_; }

  // The state a study opens with (its rendering, say), before any step: no step, and only
  // while the history is empty (so every step's snapshots hold it).
  void initialise(const DocumentState& state);

  // One undoable step from state() to `next`; nothing when they are equal. Ends a gesture
  // left open (as if its last update had been committed).
  void change(const DocumentState& next, const QString& text);

  // A gesture (a drag): the live updates are shown at once (changed() each time) but make
  // one step, from the state at beginGesture to the one at endGesture; a gesture that
  // changed nothing makes none. cancelGesture puts the state back.
  void beginGesture();
  void updateGesture(const DocumentState& live);
  void endGesture(const QString& text);
  void cancelGesture();
  bool inGesture() const { return gestureStart_.has_value(); }

  // The key under which a study's document is kept while the workstation runs
  // (documentKey()): the same patient and study give the same key.
  std::string key() const;

 signals:
  void changed();  // state() is different (a step done, undone or redone, or a live update)

 private:
  friend class StateStep;
  void setState(const DocumentState& state);  // from the undo stack

  io::StudyIdentity identity_;
  QString sourceLabel_;
  DocumentState state_;
  std::optional<DocumentState> gestureStart_;
  QUndoStack stack_;
};

// The same patient and study: patient ID and Study Instance UID when the series has them,
// else the place it was opened from (a volume file, the demo).
std::string documentKey(const io::StudyIdentity& identity, const QString& sourceLabel);

}  // namespace ui
