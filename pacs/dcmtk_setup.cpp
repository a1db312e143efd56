#include "pacs/dcmtk_setup.h"

#include <dcmtk/dcmdata/dcdict.h>
#include <dcmtk/oflog/oflog.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace pacs {

void prepareDcmtk() {
  static std::once_flag once;
  std::call_once(once, [] {
    ::setenv("TCP_NODELAY", "1", 0);  // a value the user set wins
    // Every failure reaches the caller as an exception with DCMTK's condition text, so its
    // own error lines would only repeat it: the CLI prints one error line.
    OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
  });
  if (!dcmDataDict.isDictionaryLoaded()) {
    throw std::runtime_error("DCMTK's data dictionary is not loaded (is the dcmtk data file installed? DCMDICTPATH overrides)");
  }
}

}  // namespace pacs
