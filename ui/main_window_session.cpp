// MainWindow's sessions and crash recovery: the views gathered into a Session and set back
// from one, kept apart from the window's wiring (ui/main_window.cpp).
#include <QAction>
#include <QDir>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "render/view_slice.h"
#include "ui/busy_cursor.h"
#include "ui/document/autosave.h"
#include "ui/document/identity_text.h"
#include "ui/document/session_file.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/main_window.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pick/click_to_slice.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"
#include "ui/views/picked_plane.h"

namespace ui {

std::optional<Session> MainWindow::currentSession() const {
  if (!series_ || !document_) return std::nullopt;
  Session s;
  const io::Volume& volume = *series_->data.volume;
  s.identity = volume.identity;
  s.seriesUid = volume.seriesUid;
  const QString label = series_->label;
  const QString cache = QDir::cleanPath(PacsCache::defaultRoot());
  if (label == "Demo study") s.source = {"demo", "", ""};
  else if (QDir::cleanPath(label).startsWith(cache + "/")) s.source = {"pacs", label.toStdString(), ""};
  else s.source = {"folder", label.toStdString(), ""};
  s.document = document_->state();
  SessionViews& v = s.views;
  const render::WindowLevel wl = mpr_[0]->windowLevel();
  v.window = wl.window;
  v.level = wl.level;
  v.crosshairLps = mpr_[0]->crosshair();
  vtkCamera* camera = dvr_->renderer()->GetActiveCamera();
  double p[3], f[3], u[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  camera->GetViewUp(u);
  v.camera = {{p[0], p[1], p[2]}, {f[0], f[1], f[2]}, {u[0], u[1], u[2]}, camera->GetViewAngle()};
  if (dvr_->slice().shown()) v.slice = dvr_->slice().plane();
  v.volumeShown = dvr_->volumeShown();
  v.pickedPlaneLayout = pickedLayout_;
  for (int i = 0; i < 4; ++i)
    if (maximised_ == panes_[size_t(i)]) v.maximisedPane = i;
  v.hidePatientDetails = hidePatientAction_->isChecked();
  return s;
}

void MainWindow::applySession(const Session& s, const QString& stepText) {
  // The document: the study's start when nothing was done in it yet, else one undoable step.
  if (document_->undoStack()->count() == 0) document_->initialise(s.document);
  else document_->change(s.document, stepText);
  const SessionViews& v = s.views;
  hidePatientAction_->setChecked(v.hidePatientDetails);
  if (s.seriesUid != series_->data.volume->seriesUid) return;  // the views belong to the series saved
  if (maximised_) toggleMaximise(maximised_);
  applyWindowLevel(v.window, v.level, nullptr);
  moveCrosshairs(v.crosshairLps, nullptr);
  vtkCamera* camera = dvr_->renderer()->GetActiveCamera();
  camera->SetPosition(v.camera.position.x, v.camera.position.y, v.camera.position.z);
  camera->SetFocalPoint(v.camera.focalPoint.x, v.camera.focalPoint.y, v.camera.focalPoint.z);
  camera->SetViewUp(v.camera.viewUp.x, v.camera.viewUp.y, v.camera.viewUp.z);
  camera->SetViewAngle(v.camera.viewAngleDeg);
  dvr_->renderer()->ResetCameraClippingRange();
  if (v.slice) {
    dvr_->showSlice(*v.slice);
    pickedPlane_->follow();
    pickedLayoutAction_->setEnabled(true);
  } else {
    dvr_->hideSlice();
  }
  setDvrShown(v.volumeShown);
  if (v.pickedPlaneLayout != pickedLayout_ && (v.slice || !v.pickedPlaneLayout)) setPickedPlaneLayout(v.pickedPlaneLayout);
  if (v.maximisedPane >= 0) toggleMaximise(panes_[size_t(v.maximisedPane)]);
  renderAll();
}

bool MainWindow::saveSession(const QString& path, QString* error) {
  const std::optional<Session> s = currentSession();
  try {
    if (!s) throw SessionError("no study is open: there is no session to save");
    writeSessionFile(path.toStdString(), *s);
  } catch (const SessionError& e) {
    if (error) *error = untrustedText(e.what());
    return false;
  }
  statusBar()->showMessage(QString("Session saved to %1").arg(path), 6000);
  return true;
}

bool MainWindow::openSession(const QString& path, const QString& folder) {
  const BusyCursor busy;  // reading it, and opening its series when it is the one open
  Session s;
  try {
    s = readSessionFile(path.toStdString());
  } catch (const SessionError& e) {
    refuse("sessionErrorDialog", "Could Not Open Session", untrustedText(e.what()), "The open study is unchanged.");
    return false;
  }
  if (series_ && series_->data.volume->seriesUid == s.seriesUid &&
      series_->data.volume->identity.studyUid == s.identity.studyUid && folder.isEmpty()) {
    pendingSession_ = std::make_unique<Session>(s);
    openSeries(series_->data.volume, series_->label);  // the same series: checked and applied as on opening
    return true;
  }
  if (s.source.kind == "demo" && folder.isEmpty()) {
    pendingSession_ = std::make_unique<Session>(s);
    openDemo();
    return true;
  }
  const QString from = folder.isEmpty() ? QString::fromStdString(s.source.path) : folder;
  pendingSession_ = std::make_unique<Session>(s);
  pendingSeriesUid_ = QString::fromStdString(s.seriesUid);
  openFolder(from);
  return true;
}

void MainWindow::offerRestore() {
  const std::string key = document_->key();
  if (restoreOffered_.count(key)) return;
  restoreOffered_.insert(key);
  const std::optional<Session> left = autosave_->leftBehind(key);
  if (!left || left->document.empty() || left->document == document_->state()) return;
  autosave_->hold(key);  // the crash's work must not be overwritten while the reader decides
  const DocumentState& d = left->document;
  auto* box = new QMessageBox(QMessageBox::Question, "Restore Unsaved Work?",
                              QString("Sightline stopped without closing while %1's study was open. Restore the work "
                                      "it had not saved: %2 picks, %3 rulers, %4 angles%5?")
                                  .arg(patientNamed(left->identity.patientName, left->identity.patientId))
                                  .arg(d.picks.size())
                                  .arg(d.lines.size())
                                  .arg(d.angles.size())
                                  .arg(d.curve.size() >= 2 ? QString(", a curve") : QString()),
                              QMessageBox::NoButton, this);
  box->setObjectName("restoreDialog");
  box->setTextFormat(Qt::PlainText);
  QPushButton* restore = box->addButton("Restore", QMessageBox::AcceptRole);
  restore->setObjectName("restoreButton");
  box->addButton("Discard", QMessageBox::DestructiveRole)->setObjectName("discardButton");
  box->setDefaultButton(restore);
  box->setAttribute(Qt::WA_DeleteOnClose);
  StudyDocument* document = document_;
  const Session session = *left;
  connect(box, &QMessageBox::buttonClicked, this, [this, box, restore, document, key, session](QAbstractButton* b) {
    if (b == restore && document == document_) {
      applySession(session, "Restore Unsaved Work");
      statusBar()->showMessage("Unsaved work restored", 6000);
    } else if (b != restore) {
      autosave_->discard(key);
    }
    autosave_->release(key);
    box->close();
  });
  box->open();
}

}  // namespace ui
