// Process-wide DCMTK settings, made once before the first association: TCP_NODELAY=1
// (Debian's DCMTK leaves Nagle's algorithm on unless this variable is set: a C-GET of 100
// images took 4.7 s instead of 0.2 s), its logger down to fatal errors (it prints INFO lines
// on stderr otherwise; its errors reach the caller as exceptions), and a check that its data dictionary is loaded.
#pragma once
#include <string>

namespace pacs {

// Throws std::runtime_error when DCMTK's data dictionary is not loaded.
void prepareDcmtk();

// DCMTK's condition text (OFCondition::text()) on one line: its lines ("Failed to establish
// association\n0006:0317 Peer aborted Association ...") trimmed and joined with "; ", so an
// error line never carries a line break (which the terminal's printer would show as \x0a).
std::string oneLine(const char* dcmtkText);

}  // namespace pacs
