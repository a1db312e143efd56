// Strings from DICOM files and servers are untrusted: before the terminal shows them,
// control characters (ESC, CR, BEL, C1 controls, ...) and invalid UTF-8 become visible
// escapes (\x1b, \u009b), so a header cannot move the cursor, retitle the window or hide text.
#pragma once
#include <cstddef>
#include <string>

namespace cli {

std::string terminalSafe(const std::string& untrusted);

// A value that should be a DICOM UID, for a message: a valid UID as it is; anything else
// quoted, escaped, cut after 64 bytes (with its length) and marked, e.g.
// '1.2.\xff' (not a valid UID), so a corrupt header is seen as corrupt.
std::string shownUid(const std::string& untrusted);

// JSON text that Qt's QJsonDocument wrote, made safe for a terminal: C1 controls (U+0080 to
// U+009F, which Qt writes as raw UTF-8) and DEL become \u escapes, which JSON readers decode
// to the same string.
std::string jsonTerminalSafe(const std::string& json);


}  // namespace cli
