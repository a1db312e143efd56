// What each program behind sightline-cli loads: the shared libraries the dynamic loader
// maps for it (ldd: the DT_NEEDED entries and theirs), so a start-up cost cannot come back
// through a stray link. The dispatcher loads the C++ runtime only; sightline-pacs no ITK,
// GDCM or VTK; sightline-info no Qt, DCMTK or VTK.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/process_runner.h"

namespace {

// The sonames ldd lists for `program` ("libQt5Core.so.5", ...).
std::set<std::string> loadedLibraries(const std::string& program) {
  const testsupport::ProcessResult r = testsupport::runProcess({"/usr/bin/ldd", program});
  EXPECT_EQ(r.exitCode, 0) << r.summary();
  std::set<std::string> libs;
  std::istringstream lines(r.out);
  std::string name;
  for (std::string line; std::getline(lines, line);) {
    if (std::istringstream(line) >> name) libs.insert(name.substr(name.rfind('/') + 1));
  }
  return libs;
}

bool startsWithAny(const std::string& lib, std::initializer_list<const char*> prefixes) {
  for (const char* p : prefixes) {
    if (lib.rfind(p, 0) == 0) return true;
  }
  return false;
}

TEST(ProgramLinks, DispatcherLoadsTheCxxRuntimeOnly) {
  const auto libs = loadedLibraries(SIGHTLINE_CLI_PROGRAM);
  EXPECT_TRUE(libs.count("libc.so.6")) << "ldd listed nothing useful";
  for (const std::string& lib : libs) {
    EXPECT_TRUE(startsWithAny(lib, {"linux-vdso", "ld-linux", "libc.so", "libm.so", "libstdc++", "libgcc_s",
                                    "libasan", "libubsan", "libtsan"}))
        << "sightline-cli loads " << lib;
  }
}

TEST(ProgramLinks, PacsProgramLoadsNoImagingLibraries) {
  const auto libs = loadedLibraries(SIGHTLINE_PACS_PROGRAM);
  EXPECT_TRUE(libs.count("libQt5Network.so.5"));
  EXPECT_TRUE(std::any_of(libs.begin(), libs.end(), [](const std::string& l) { return l.rfind("libdcmnet", 0) == 0; }));
  for (const std::string& lib : libs) {
    EXPECT_FALSE(startsWithAny(lib, {"libvtk", "libITK", "libitk", "libgdcm", "libQt5Gui", "libQt5Widgets"}))
        << "sightline-pacs loads " << lib;
  }
}

TEST(ProgramLinks, InfoProgramLoadsNoQtDcmtkOrVtk) {
  const auto libs = loadedLibraries(SIGHTLINE_INFO_PROGRAM);
  EXPECT_TRUE(std::any_of(libs.begin(), libs.end(), [](const std::string& l) { return l.rfind("libgdcmMSFF", 0) == 0; }));
  for (const std::string& lib : libs) {
    EXPECT_FALSE(startsWithAny(lib, {"libQt", "libdcm", "libofstd", "liboflog", "libvtk"})) << "sightline-info loads " << lib;
  }
}

TEST(ProgramLinks, ImagingProgramLoadsNoWidgets) {
  for (const std::string& lib : loadedLibraries(SIGHTLINE_IMAGING_PROGRAM)) {
    EXPECT_FALSE(startsWithAny(lib, {"libQt5Widgets", "libvtkGUISupportQt"})) << "sightline-imaging loads " << lib;
  }
}

}  // namespace
