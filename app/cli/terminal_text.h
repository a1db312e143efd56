// Strings from DICOM files and servers are untrusted: before the terminal shows them,
// control characters (ESC, CR, BEL, C1 controls, ...) and invalid UTF-8 become visible
// escapes (\x1b, \u009b), so a header cannot move the cursor, retitle the window or hide text.
#pragma once
#include <string>

namespace cli {

std::string terminalSafe(const std::string& untrusted);

}  // namespace cli
