// The real `sightline` executable: the scripted start renders the demo, picks at a 3D-view
// pixel and writes the whole window; bad input ends with "error:" and a non-zero exit.
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <cstdlib>

#include <gtest/gtest.h>

namespace {

const QString kSightline = QString(SIGHTLINE_BINARY_DIR) + "/app/sightline";

struct ProcessResult {
  int exitCode = -1;
  QString out, err;
};

ProcessResult runSightline(const QStringList& args) {
  QProcess p;
  p.start(kSightline, args);
  ProcessResult r;
  if (!p.waitForFinished(240000)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
  r.err = QString::fromLocal8Bit(p.readAllStandardError());
  return r;
}

// Qt may print its own warnings (e.g. about XDG_RUNTIME_DIR); ours is the line "error: ...".
bool hasErrorLine(const QString& err) {
  for (const QString& line : err.split('\n'))
    if (line.startsWith("error: ")) return true;
  return false;
}

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

TEST(SightlineExecutable, ScreenshotOfTheDemoWithAPick) {
  if (!haveDisplay()) GTEST_SKIP() << "no X display (run under Xvfb: scripts/test does)";
  QTemporaryDir dir;
  const QString png = dir.path() + "/demo.png";
  const ProcessResult r = runSightline({"--screenshot", png, "--pick", "300", "220"});
  ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
  // The line bench_launch times the first image by: once, for the one series opened.
  EXPECT_EQ(r.err.count("sightline: series shown, first 3D image "), 1) << r.err.toStdString();
  EXPECT_TRUE(r.out.contains("pick:")) << r.out.toStdString();
  EXPECT_TRUE(r.out.contains("wysiwyp")) << r.out.toStdString();
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 800);
  EXPECT_GE(image.height(), 600);
  // Not a blank frame: many distinct greys.
  QSet<int> greys;
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 7) greys.insert(qGray(image.pixel(x, y)));
  EXPECT_GT(greys.size(), 64);
  image.save(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/cli_demo_pick.png");
}

TEST(SightlineExecutable, MissingFolderIsAnErrorAndWritesNothing) {
  if (!haveDisplay()) GTEST_SKIP() << "no X display (run under Xvfb: scripts/test does)";
  QTemporaryDir dir;
  const QString png = dir.path() + "/none.png";
  const ProcessResult r = runSightline({dir.path() + "/does-not-exist", "--screenshot", png});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_TRUE(hasErrorLine(r.err)) << r.err.toStdString();
  EXPECT_FALSE(QFile::exists(png));
}

TEST(SightlineExecutable, BadOptionsAreErrorsBeforeAnyWindow) {
  for (const QStringList& args : {QStringList{"--pick", "1", "2"}, QStringList{"--screenshot"},
                                  QStringList{"--screenshot", "x.png", "--pick", "a", "b"},
                                  QStringList{"--preset", "no-such-preset"}, QStringList{"--frobnicate"}}) {
    const ProcessResult r = runSightline(args);
    EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString();
    EXPECT_TRUE(hasErrorLine(r.err)) << args.join(' ').toStdString() << ": " << r.err.toStdString();
  }
}

}  // namespace
