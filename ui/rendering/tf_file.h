// The transfer-function file (JSON, docs/picking.md "Transfer-function file"): one reader and
// one writer for sightline-cli and the workstation. Qt Core only, so the CLI links it without
// the GUI libraries.
#pragma once
#include <QJsonObject>
#include <string>

#include "picking/transfer_function.h"

namespace ui {

// Throws std::runtime_error with one line naming the file and the problem: unreadable, not
// JSON, an unknown key, no or malformed points, values not increasing, non-finite numbers.
picking::TransferFunction readTransferFunctionFile(const std::string& path);

// Writes what readTransferFunctionFile reads back exactly (every number, the name, the
// optional keys). Refuses a TF the reader would reject. Throws std::runtime_error naming
// the file; an existing file is only replaced once the new one is complete.
void writeTransferFunctionFile(const std::string& path, const picking::TransferFunction& tf);

// The same content as a JSON object, for files that hold a transfer function among other
// things (a session): what the file holds, and its reader (std::runtime_error on what the
// file reader refuses).
QJsonObject transferFunctionJson(const picking::TransferFunction& tf);
picking::TransferFunction transferFunctionFromJson(const QJsonObject& object);

// Every field equal, name included.
bool sameTransferFunction(const picking::TransferFunction& a, const picking::TransferFunction& b);

}  // namespace ui
