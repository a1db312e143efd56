// The Rendering dock: transfer-function preset, TF file Open/Save, the opacity editor,
// shading, quality, blend mode and the renderer (Auto / GPU / CPU ray caster). It is the one writer of the open series' scene: every
// change updates the scene and emits sceneChanged, after which the window re-applies it to
// the DVR, so the renderer and the picker never drift apart (interactive: an opacity drag or a
// preset chosen in the box, drawn at the level of detail until the edits pause). The changes
// that make VTK rebuild its tables (preset, shading, gradient opacity, quality, blend,
// renderer) show the busy cursor while the window draws them. What the boxes show is held
// explicitly (the preset in use or none, the quality or none) rather than recovered by
// comparing sample distances or transfer functions. Each change by the reader is also reported
// as edited() (the study's document records it as an undoable step, an opacity drag as one);
// apply() sets a choice back without reporting it.
#pragma once
#include <QWidget>
#include <memory>
#include <optional>
#include <string>

#include "picking/transfer_function.h"
#include "render/renderer_choice.h"
#include "render/sample_quality.h"
#include "ui/document/document_state.h"

class QAction;
class QCheckBox;
class QComboBox;

namespace ui {

class TfEditor;
struct OpenSeries;

// The 3D view's ray caster for this process (issue 24): `sightline --renderer` sets the choice
// before the window opens, the dock's Renderer box changes it. Auto needs the OpenGL renderer
// string, probed once through a Qt OpenGL context (the kind QVTKOpenGLNativeWidget draws with).
// Each new decision is logged on stderr ("sightline: 3D renderer: ...").
void setRendererChoice(render::RendererChoice choice);
const render::RendererDecision& rendererDecision();

class RenderingPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RenderingPanel(QWidget* parent = nullptr);

  // The series' scene as it opens (its preset, Normal quality, composite); nullptr disables.
  void setSeries(std::shared_ptr<OpenSeries> series);

  void setPreset(const std::string& name);
  // Any transfer function: its own sample distance (if any) replaces the scene's, and its
  // gradient opacity (if any) is on, as in sightline-cli.
  void setTransferFunction(const picking::TransferFunction& tf);
  // As a file holds it: the scene's TF with the editor's and the shading box's changes, the
  // sample distance unless the quality is Normal (sightline-cli's default), gradient opacity
  // only when on.
  picking::TransferFunction transferFunctionInUse() const;

  // The scene's rendering as the dock sets it, and setting it back (undo, another series of
  // the study, a session): the boxes follow, sceneChanged but no edited.
  RenderingChoice choice() const;
  void apply(const RenderingChoice& choice);

  // A bad file opens the error dialog (objectName tfErrorDialog) and keeps the TF in use.
  bool openTransferFunction(const QString& path);
  bool saveTransferFunction(const QString& path, QString* error);

  // File > Open/Save Transfer Function (also the dock's Open.../Save... buttons).
  QAction* openAction() const { return openAction_; }
  QAction* saveAction() const { return saveAction_; }

 signals:
  void sceneChanged(bool interactive = false);
  void edited(const QString& what);  // the reader changed the scene (after sceneChanged)
  void editStarted();                // a drag in the TF editor begins: its edits make one change
  void editFinished(const QString& what);  // ... named `what`
  void message(const QString& text, int timeoutMs);

 private:
  void buildActions();
  void applyTransferFunction(const picking::TransferFunction& tf, bool interactive);
  void changeSceneAndWait(bool interactive = false);  // sceneChanged under the busy cursor
  void showPreset();   // the preset in use, or "Custom: NAME"
  void showQuality();  // the quality in use, or the TF's own sample distance
  void showError(const QString& message);
  void showChoice();  // the boxes and the editor for the scene as it is
  // Turns off what the scene's renderer cannot draw (picking::refusedEffects) and says so.
  void refuseWhatTheRendererCannotDraw();

  std::shared_ptr<OpenSeries> series_;
  std::optional<std::string> preset_;       // the preset in use, unedited; none = custom
  std::optional<render::Quality> quality_;  // none: a TF's own sample distance
  QAction* openAction_ = nullptr;
  QAction* saveAction_ = nullptr;
  QComboBox* presetBox_ = nullptr;
  TfEditor* tfEditor_ = nullptr;
  QCheckBox* shadeBox_ = nullptr;
  QCheckBox* gradientBox_ = nullptr;  // the scene's gradientOpacity
  QComboBox* qualityBox_ = nullptr;
  QComboBox* blendBox_ = nullptr;
  QComboBox* rendererBox_ = nullptr;  // Auto / GPU / CPU (objectName rendererBox)
};

}  // namespace ui
