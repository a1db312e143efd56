// sightline-cli pacs get (--series UID | --study UID) --out DIR
// Retrieves into DIR (pacs::RetrieveFolder: complete files only, under final names), with
// progress on stderr. Ctrl+C cancels: what arrived stays, and running it again completes
// the rest. Anything short of every image the server listed is an error.
#include <csignal>
#include <cstdio>
#include <stdexcept>

#include "cli/pacs_session.h"
#include "cli/terminal_text.h"

namespace {

volatile std::sig_atomic_t interrupted = 0;
void onInterrupt(int) { interrupted = 1; }

}  // namespace

int cli::runPacsGet(PacsSession& s) {
  std::string series, study, out;
  for (size_t i = 0; i < s.rest.size(); ++i) {
    const std::string& a = s.rest[i];
    std::string* field = a == "--series" ? &series : a == "--study" ? &study : a == "--out" ? &out : nullptr;
    if (!field || i + 1 >= s.rest.size()) {
      throw std::runtime_error("unknown option '" + a + "' for get (usage: get --series UID | --study UID, --out DIR)");
    }
    *field = s.rest[++i];
  }
  if (series.empty() == study.empty()) throw std::runtime_error("get needs one of --series UID and --study UID");
  if (out.empty()) throw std::runtime_error("get needs --out DIR");

  // How many images the server says there are: the measure of a complete retrieve.
  const auto listed = s.client->findSeries(study, series);
  if (listed.empty()) {
    throw std::runtime_error("server '" + s.server.name + "' has no " + (series.empty() ? "study " + study : "series " + series));
  }
  int expected = 0;
  for (const auto& se : listed) expected = se.images < 0 || expected < 0 ? -1 : expected + se.images;
  if (study.empty()) study = listed.front().studyUid;
  if (study.empty()) throw std::runtime_error("server '" + s.server.name + "' did not say which study the series is in");

  pacs::RetrieveFolder folder(out);
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  const std::string total = expected < 0 ? "?" : std::to_string(expected);
  const int step = expected > 0 ? std::max(1, expected / 10) : 10;
  pacs::RetrieveOutcome outcome;
  try {
    outcome = s.client->retrieve(study, series, folder, [&](int received) {
      if (received % step == 0 || received == expected) std::fprintf(stderr, "progress: %d/%s images\n", received, total.c_str());
      return interrupted == 0;
    });
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + "; the complete images are in " + out + " (" +
                             std::to_string(folder.count()) + " files); run get again to complete it");
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (outcome.cancelled) {
    std::fprintf(stderr, "error: cancelled after %d of %s images; run get again to complete it\n", outcome.received,
                 total.c_str());
    return 130;
  }
  if (expected >= 0 && outcome.received < expected) {
    std::fprintf(stderr, "error: incomplete: %d of %d images arrived; run get again to complete it\n", outcome.received,
                 expected);
    return 1;
  }
  std::printf("retrieved %d images into %s (%d new)\n", outcome.received, terminalSafe(out).c_str(), outcome.written);
  return 0;
}
