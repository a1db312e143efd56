#include "pacs/dcmtk_setup.h"

#include <dcmtk/dcmdata/dcdict.h>
#include <dcmtk/oflog/oflog.h>

#include <mutex>
#include <stdexcept>

namespace pacs {

void prepareDcmtk() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Nagle's algorithm is turned off on each association's socket (dimse_client.cpp,
    // noDelay), never by setting TCP_NODELAY here: this runs on a worker thread (the GUI's
    // PACS jobs) while other threads read the environment, and glibc's setenv may free the
    // array a concurrent getenv is walking.
    // Every failure reaches the caller as an exception with DCMTK's condition text, so its
    // own error lines would only repeat it: the CLI prints one error line.
    OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
  });
  if (!dcmDataDict.isDictionaryLoaded()) {
    throw std::runtime_error("DCMTK's data dictionary is not loaded (is the dcmtk data file installed? DCMDICTPATH overrides)");
  }
}

std::string oneLine(const char* text) {
  std::string out, line;
  auto flush = [&] {
    const size_t a = line.find_first_not_of(" \t"), b = line.find_last_not_of(" \t");
    if (a != std::string::npos) out += (out.empty() ? "" : "; ") + line.substr(a, b - a + 1);
    line.clear();
  };
  for (const char* p = text ? text : ""; *p; ++p) {
    if (*p == '\n' || *p == '\r') flush();
    else line += *p;
  }
  flush();
  return out;
}

}  // namespace pacs
