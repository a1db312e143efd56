// What a terminal may be shown (issue 25): no control byte but \n and \t (DEL included), no C1
// control (U+0080..U+009F), and valid UTF-8 only. Tests check sightline-cli's stdout and stderr.
#pragma once
#include <string>

namespace testsupport {

// Where `text` first breaks the rule (what, the byte, its offset, the line around it), or ""
// when all of it is safe.
std::string firstUnsafe(const std::string& text);

}  // namespace testsupport
