// Process-wide DCMTK settings, made once before the first association: TCP_NODELAY=1
// (Debian's DCMTK leaves Nagle's algorithm on unless this variable is set: a C-GET of 100
// images took 4.7 s instead of 0.2 s), its logger down to fatal errors (it prints INFO lines
// on stderr otherwise; its errors reach the caller as exceptions), and a check that its data dictionary is loaded.
#pragma once

namespace pacs {

// Throws std::runtime_error when DCMTK's data dictionary is not loaded.
void prepareDcmtk();

}  // namespace pacs
