// The document's cuts and surfaces (cuts_state.h) in a session or autosave file
// (ui/document/session_file.cpp), numbers written so that they read back bit-equal.
#pragma once
#include <QJsonObject>

#include "ui/cuts/cuts_state.h"

namespace ui {

QJsonObject cutsJson(const CutsState& cuts);
// Throws std::runtime_error with what is wrong ("cuts: ...").
CutsState cutsFromJson(const QJsonObject& o);

}  // namespace ui
