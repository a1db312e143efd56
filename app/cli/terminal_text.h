// Strings from DICOM files and servers are untrusted: before the terminal shows them,
// control characters (ESC, CR, BEL, C1 controls, ...) and invalid UTF-8 become visible
// escapes (\x1b, \u009b), so a header cannot move the cursor, retitle the window or hide text.
#pragma once
#include <cstddef>
#include <string>

namespace cli {

std::string terminalSafe(const std::string& untrusted);

// Length of the valid UTF-8 sequence at s[i] (0 when invalid: overlong, surrogate, beyond
// U+10FFFF, truncated) and its code point.
size_t utf8At(const std::string& s, size_t i, unsigned& cp);

}  // namespace cli
