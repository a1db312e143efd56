// A session: the series (by its UIDs, and where it came from), the study's document, and the
// views, as one JSON file (File > Save Session / Open Session, `sightline --session`, and the
// autosave that brings work back after a crash). docs/ui.md, "Sessions", gives the form.
// Every number is written so that it reads back as the same double: a reopened session
// shows bit-equal points and the same picture.
#pragma once
#include <QByteArray>
#include <QJsonDocument>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/vec3.h"
#include "io/study_identity.h"
#include "render/slice_plane.h"
#include "ui/document/document_state.h"

namespace ui {

// Where the series was opened from: a folder (or volume file), the built-in demo, or a
// retrieve from a PACS server into the local cache (the folder is then the cache's copy).
struct SessionSource {
  std::string kind = "folder";  // "folder", "demo", "pacs"
  std::string path;             // the folder or file ("folder", "pacs")
  std::string server;           // the PACS server's name ("pacs")
};

struct SessionCamera {
  core::Vec3 position, focalPoint, viewUp{0, 0, 1};
  double viewAngleDeg = 30;
};

// What the reader looks at, not what they made (no undo steps): restored with the session.
struct SessionViews {
  double window = 400, level = 40;
  core::Vec3 crosshairLps;
  SessionCamera camera;
  std::optional<render::SlicePlane> slice;  // the 3D view's slice through the last pick
  bool volumeShown = true;
  bool pickedPlaneLayout = false;
  int maximisedPane = -1;  // 0: 3D view, 1-3: axial, coronal, sagittal; -1: none
  bool hidePatientDetails = false;
};

struct Session {
  io::StudyIdentity identity;  // patient, study, Frame of Reference of the series
  std::string seriesUid;
  SessionSource source;
  DocumentState document;
  SessionViews views;
};

class SessionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

QByteArray sessionJson(const Session& session);
// Throws SessionError naming what is wrong (not a session, a newer version, a bad value).
Session parseSession(const QByteArray& json);
Session parseSessionDocument(const QJsonDocument& json);

// Atomic: the file is replaced only once the new one is complete. Throws SessionError.
void writeSessionFile(const std::string& path, const Session& session);
Session readSessionFile(const std::string& path);  // SessionError names the file

}  // namespace ui
