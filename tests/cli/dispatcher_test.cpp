// The sightline-cli dispatcher (app/cli/main.cpp): the usage table is its own, every command
// runs its lean program in the same process (execv), so the program's output, exit code and
// signals are what the caller sees, and a missing program is one error line.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "phantom/dicom_writer.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;
using testsupport::exitedInTime;
using testsupport::ProcessResult;
using testsupport::runCli;
using testsupport::runProcess;

// The commands README's "Command line" documents.
std::vector<std::string> documentedCommands() {
  std::vector<std::string> c{"info", "pick", "bench-pick", "trace", "cpr", "demo", "study", "pacs", "sr", "segment"};
  if (SIGHTLINE_RENDER) c.push_back("reslice");
  return c;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(SIGHTLINE_BINARY_DIR) / "cli-test-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A stand-in program: says its parent's pid and its arguments, writes to both streams and
// exits with 42, or kills itself with SIGTERM when its first argument is "signal".
void writeFakeProgram(const fs::path& path, const std::string& tag) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << "#!/bin/sh\n"
                         "[ \"$2\" = signal ] && kill -TERM $$\n"
                         "echo \"" << tag << " ppid=$PPID args=$*\"\n"
                         "echo \"to stderr\" >&2\n"
                         "exit 42\n";
  fs::permissions(path, fs::perms::owner_all);
}

TEST(Dispatcher, HelpListsEveryCommandAndEachReachesItsProgram) {
  const ProcessResult help = runCli({"--help"});
  ASSERT_TRUE(exitedInTime(help));
  EXPECT_EQ(help.exitCode, 0);
  for (const std::string& c : documentedCommands()) {
    EXPECT_NE(help.out.find("\n  sightline-cli " + c + " "), std::string::npos) << c << " missing from\n" << help.out;
    // An option no command has: the command's own program rejects it, so the dispatcher
    // found and ran that program (not "unknown command", not a missing or wrong program).
    const ProcessResult r = runCli({c, "--no-such-option"});
    ASSERT_TRUE(exitedInTime(r)) << c;
    EXPECT_NE(r.exitCode, 0) << c;
    EXPECT_EQ(r.out, "") << c;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c << ": " << r.err;
    EXPECT_EQ(r.err.find("unknown command"), std::string::npos) << c << ": " << r.err;
    EXPECT_EQ(r.err.find("does not run the command"), std::string::npos) << c << ": " << r.err;
    EXPECT_EQ(r.err.find("is missing"), std::string::npos) << c << ": " << r.err;
  }
}

TEST(Dispatcher, UnknownOrNoCommandExitsTwo) {
  const ProcessResult unknown = runCli({"frobnicate", "x"});
  ASSERT_TRUE(exitedInTime(unknown));
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(unknown.out, "");
  EXPECT_EQ(unknown.err, "error: unknown command 'frobnicate' (try --help)\n");
  const ProcessResult none = runCli({});
  ASSERT_TRUE(exitedInTime(none));
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_EQ(none.out.rfind("usage: sightline-cli COMMAND", 0), 0u) << none.out;
}

// `info --json` through the dispatcher describes a series written with a known geometry, and
// is byte for byte what sightline-info prints when run directly; so are an error's line and code.
TEST(Dispatcher, InfoOutputAndExitCodePassThrough) {
  const fs::path dir = scratch("info-series");
  phantom::Voxels v;
  v.grid.dims = {6, 5, 3};
  v.grid.spacingMm = {0.75, 0.5, 2.5};
  v.grid.originLps = {4, -8, 12};
  v.int16Voxels.assign(90, 7);
  const auto truth = phantom::writeSeries(v, phantom::SeriesOptions{}, dir.string());

  const ProcessResult r = runCli({"info", dir.string(), "--json"});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject s =
      QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object()["series"].toArray()[0].toObject();
  EXPECT_EQ(s["uid"].toString().toStdString(), truth.seriesUid);
  EXPECT_EQ(s["dimensions"].toArray(), (QJsonArray{6, 5, 3}));
  EXPECT_EQ(s["spacing"].toArray(), (QJsonArray{0.75, 0.5, 2.5}));
  EXPECT_EQ(s["origin"].toArray(), (QJsonArray{4, -8, 12}));

  const ProcessResult direct = runProcess({SIGHTLINE_INFO_PROGRAM, "info", dir.string(), "--json"});
  EXPECT_EQ(direct.exitCode, r.exitCode);
  EXPECT_EQ(direct.out, r.out);
  EXPECT_EQ(direct.err, r.err);

  const ProcessResult bad = runCli({"info", "/nonexistent/folder"});
  const ProcessResult badDirect = runProcess({SIGHTLINE_INFO_PROGRAM, "info", "/nonexistent/folder"});
  ASSERT_TRUE(exitedInTime(bad));
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_EQ(bad.err, "error: no such file or folder: '/nonexistent/folder'\n");
  EXPECT_EQ(badDirect.exitCode, bad.exitCode);
  EXPECT_EQ(badDirect.err, bad.err);
}

// A copy of the dispatcher with stand-in programs: the install layout (bin/ ->
// libexec/sightline/) wins over the build layout (beside it); the program replaces the
// dispatcher's process (its parent is this test, not a forked dispatcher) and gets the
// argv unchanged; its streams, exit code and signal come through; with neither program
// there, one error line names both paths.
TEST(Dispatcher, ExecsTheInstalledOrBuiltProgramInPlace) {
  const fs::path root = fs::canonical(scratch("layouts"));  // as /proc/self/exe names it
  const fs::path bin = root / "bin";
  fs::create_directories(bin);
  const fs::path cli = bin / "sightline-cli";
  fs::copy_file(testsupport::cliPath(), cli);
  const fs::path installed = bin / SIGHTLINE_PROGRAMS_FROM_BIN / "sightline-info";
  const fs::path built = bin / "sightline-info";
  writeFakeProgram(installed, "installed");
  writeFakeProgram(built, "built");
  const std::string me = std::to_string(getpid());

  ProcessResult r = runProcess({cli.string(), "info", "a b", "c"});
  ASSERT_TRUE(exitedInTime(r));
  EXPECT_EQ(r.exitCode, 42);
  EXPECT_EQ(r.out, "installed ppid=" + me + " args=info a b c\n");
  EXPECT_EQ(r.err, "to stderr\n");

  r = runProcess({cli.string(), "info", "signal"});
  EXPECT_FALSE(r.exited);
  EXPECT_EQ(r.signal, SIGTERM);

  fs::remove(installed);
  r = runProcess({cli.string(), "info", "x"});
  EXPECT_EQ(r.exitCode, 42);
  EXPECT_EQ(r.out, "built ppid=" + me + " args=info x\n");

  fs::remove(built);
  r = runProcess({cli.string(), "info", "x"});
  ASSERT_TRUE(exitedInTime(r));
  EXPECT_EQ(r.exitCode, 127);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(testsupport::linesStartingWith(r.err, "error: ").size(), 1u) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(installed.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(built.string()), std::string::npos) << r.err;

  // The dispatcher alone still answers what needs no program.
  r = runProcess({cli.string(), "--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.rfind("sightline-cli ", 0), 0u);
}

// A symbolic link to the dispatcher (as a user puts one on PATH) finds the programs of the
// executable it points to: the real sightline-info answers.
TEST(Dispatcher, ALinkToTheDispatcherFindsItsPrograms) {
  const fs::path link = scratch("link") / "sightline-cli";
  fs::create_symlink(testsupport::cliPath(), link);
  const ProcessResult r = runProcess({link.string(), "info", "/nonexistent/folder"});
  ASSERT_TRUE(exitedInTime(r));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, "error: no such file or folder: '/nonexistent/folder'\n");
}

}  // namespace
