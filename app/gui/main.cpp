// sightline: the workstation. Without a folder it opens the built-in demo series.
//   sightline [DIR] [--preset NAME | --tf FILE.json] [--session FILE] [--renderer auto|gpu|cpu]
//             [--screenshot FILE.png [--pick X Y [--layout picked-plane] [--slab-from-pick]]]
// --screenshot renders, optionally picks at 3D-view pixel (X, Y) (logical pixels from the
// view's top-left, like a mouse click), writes the whole window and exits.
#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QFileInfo>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "picking/transfer_function.h"
#include "render/renderer_choice.h"
#include "ui/document/session_file.h"
#include "ui/loading/folder_prefetch.h"
#include "ui/loading/open_series.h"
#include "ui/main_window.h"
#include "ui/rendering/rendering_panel.h"
#include "ui/rendering/tf_file.h"
#include "ui/views/dvr_view.h"

namespace {

struct Options {
  QString folder;
  QString screenshot;
  std::optional<QPointF> pick;
  bool pickedLayout = false;  // --layout picked-plane
  bool slabFromPick = false;
  std::string preset;
  std::optional<picking::TransferFunction> tf;  // --tf, read before any window opens
  QString session;                               // --session, checked before any window opens
  render::RendererChoice renderer = render::RendererChoice::Auto;
};

const char* kUsage =
    "usage: sightline [DIR] [--preset NAME | --tf FILE.json] [--session FILE] [--renderer auto|gpu|cpu]\n"
    "                 [--screenshot FILE.png [--pick X Y [--layout picked-plane] [--slab-from-pick]]]\n"
    "\n"
    "  DIR                 a DICOM folder (or one volume file) to open; without it the demo study\n"
    "  --preset NAME       the 3D view's transfer function (ct-bone, ct-soft-tissue, ct-angio,\n"
    "                      ct-foggy, mr-default, ...)\n"
    "  --tf FILE.json      the 3D view's transfer function from a file (as File > Save Transfer\n"
    "                      Function writes it and sightline-cli pick --tf reads it)\n"
    "  --session FILE      open a saved session (File > Save Session): its series (from DIR when\n"
    "                      given, else from where it was opened), what was made, the views\n"
    "  --renderer NAME     the 3D view's ray caster: auto (the default: VTK's CPU ray caster where\n"
    "                      OpenGL is software, llvmpipe / softpipe / SwiftShader, else the GPU one),\n"
    "                      gpu or cpu; the choice and its reason go to stderr and Help > About\n"
    "  --screenshot FILE   render, write the whole window to FILE (PNG) and exit\n"
    "  --pick X Y          before the screenshot, click-to-slice at pixel (X, Y) of the 3D view\n"
    "                      (logical pixels from its top-left corner, like a mouse click)\n"
    "  --layout NAME       grid (the default: 3D view and three MPR panes) or picked-plane\n"
    "                      (after --pick: the 3D view beside the picked plane in 2D)\n"
    "  --slab-from-pick    after --pick: the picked plane as a MIP slab over the pick's interval\n"
    "  --help, --version\n";

int fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return code;
}

// Returns an exit code when the process should end right away (help, version, bad usage).
std::optional<int> parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (arg == "--version") {
      std::printf("sightline %s\n", SIGHTLINE_VERSION);
      return 0;
    }
    if (arg == "--screenshot") {
      if (i + 1 >= argc) return fail("--screenshot needs a file name");
      options.screenshot = QString::fromLocal8Bit(argv[++i]);
    } else if (arg == "--preset") {
      if (i + 1 >= argc) return fail("--preset needs a name");
      options.preset = argv[++i];
      try {
        picking::preset(options.preset);
      } catch (const std::exception& e) {
        return fail(e.what());
      }
    } else if (arg == "--tf") {
      if (i + 1 >= argc) return fail("--tf needs a file name");
      try {
        options.tf = ui::readTransferFunctionFile(argv[++i]);
      } catch (const std::exception& e) {
        return fail(e.what(), 1);  // like a failed load
      }
    } else if (arg == "--session") {
      if (i + 1 >= argc) return fail("--session needs a file name");
      options.session = QString::fromLocal8Bit(argv[++i]);
      try {
        ui::readSessionFile(options.session.toStdString());
      } catch (const std::exception& e) {
        return fail(e.what(), 1);  // like a failed load
      }
    } else if (arg == "--renderer") {
      if (i + 1 >= argc) return fail("--renderer needs a name: auto, gpu or cpu");
      const auto choice = render::parseRendererChoice(argv[++i]);
      if (!choice) return fail(std::string("unknown renderer ") + argv[i] + ": auto, gpu or cpu");
      options.renderer = *choice;
    } else if (arg == "--pick") {
      if (i + 2 >= argc) return fail("--pick needs two numbers: X Y");
      bool okX = false, okY = false;
      const double x = QString(argv[i + 1]).toDouble(&okX), y = QString(argv[i + 2]).toDouble(&okY);
      if (!okX || !okY || x < 0 || y < 0) return fail("--pick needs two non-negative numbers: X Y");
      options.pick = QPointF(x, y);
      i += 2;
    } else if (arg == "--layout") {
      if (i + 1 >= argc) return fail("--layout needs a name: grid or picked-plane");
      const std::string name = argv[++i];
      if (name != "grid" && name != "picked-plane") return fail("unknown layout " + name + ": grid or picked-plane");
      options.pickedLayout = name == "picked-plane";
    } else if (arg == "--slab-from-pick") {
      options.slabFromPick = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return fail("unknown option " + arg + " (see --help)");
    } else if (options.folder.isEmpty()) {
      options.folder = QString::fromLocal8Bit(argv[i]);
    } else {
      return fail("more than one folder given (see --help)");
    }
  }
  if (options.pick && options.screenshot.isEmpty()) return fail("--pick only works with --screenshot");
  if ((options.pickedLayout || options.slabFromPick) && !options.pick)
    return fail("--layout picked-plane and --slab-from-pick need --pick");
  if (options.tf && !options.preset.empty()) return fail("give --preset or --tf, not both");
  if (!options.session.isEmpty() && (options.tf || !options.preset.empty()))
    return fail("--session holds its transfer function: give no --preset or --tf with it");
  return std::nullopt;
}

// The scripted start: waits for the series, picks, writes the window and quits.
void runScripted(QApplication& app, ui::MainWindow& window, const Options& options) {
  const auto finish = [&app, &window, options] {
    window.renderAll();
    if (options.pick) {
      window.clickDvr(*options.pick);
      QApplication::processEvents();
      window.renderAll();
      const auto& pick = window.lastPick();
      // For scripts: the pick in the method's own terms (ui::pickDetails), not the status bar's words.
      std::printf("pick: %s\n", (pick ? ui::pickDetails(*pick) : window.pickStatusText()).toLocal8Bit().constData());
      if (!pick || !pick->result.hit) std::fprintf(stderr, "warning: the pick found nothing\n");
      if (pick && pick->result.hit && options.pickedLayout) window.setPickedPlaneLayout(true);
      QString why;
      if (options.slabFromPick && !window.slabFromPick(&why))
        std::fprintf(stderr, "warning: %s\n", why.toLocal8Bit().constData());
      QApplication::processEvents();
      window.renderAll();
    }
    QString error;
    if (!window.saveScreenshot(options.screenshot, &error)) {
      std::fprintf(stderr, "error: %s\n", error.toLocal8Bit().constData());
      app.exit(1);
      return;
    }
    app.exit(0);
  };
  // Let the window map and lay out before the first render.
  const auto whenShown = [finish] { QTimer::singleShot(300, finish); };
  QObject::connect(&window, &ui::MainWindow::seriesOpened, &app, whenShown);
  QObject::connect(&window, &ui::MainWindow::loadFailed, &app, [&app](const QString& message) {
    std::fprintf(stderr, "error: %s\n", message.toLocal8Bit().constData());
    app.exit(1);
  });
  QObject::connect(&window, &ui::MainWindow::loadCancelled, &app, [&app] { app.exit(1); });
  QObject::connect(&window, &ui::MainWindow::refused, &app, [&app](const QString& message) {
    std::fprintf(stderr, "error: %s\n", message.toLocal8Bit().constData());
    app.exit(1);
  });
}

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer sinceStart;
  sinceStart.start();
  Options options;
  if (const auto code = parse(argc, argv, options)) return *code;
  const bool scripted = !options.screenshot.isEmpty();
  // The folder is read on a worker while Qt, the GL probe and the window start (issue 24).
  std::unique_ptr<ui::FolderPrefetch> prefetch;
  if (!options.folder.isEmpty() && options.session.isEmpty())
    prefetch = std::make_unique<ui::FolderPrefetch>(options.folder, scripted);

  // Must precede QApplication so every QVTKOpenGLNativeWidget gets a matching GL context.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Sightline");
  QApplication::setApplicationName("Sightline");
  QApplication::setApplicationVersion(SIGHTLINE_VERSION);

  ui::setRendererChoice(options.renderer);
  ui::rendererDecision();  // decided (and logged) before the first series opens
  ui::MainWindow window;
  // On the CPU ray caster the first frame's tables start as soon as the folder is read.
  if (prefetch && ui::rendererDecision().renderer == picking::Renderer::Cpu)
    prefetch->startRayCastTables([](const io::Volume& v) { return picking::preset(ui::defaultPresetName(v)).shade; });
  window.setFolderPrefetch(std::move(prefetch));
  if (scripted) {
    window.setChooseSeriesAutomatically(true);
    runScripted(app, window, options);
  }
  // openSeries draws every pane (the 3D view at full quality) before seriesOpened: one line
  // per series, for scripts and bench_launch (time from launch to the first image).
  QObject::connect(&window, &ui::MainWindow::seriesOpened, &window, [&window, sinceStart] {
    std::fprintf(stderr, "sightline: series shown, first 3D image %.3f s after start (the frame %.3f s)\n",
                 double(sinceStart.nsecsElapsed()) * 1e-9, window.dvrView()->lastRenderSeconds());
  });
  if (!options.preset.empty()) {
    QObject::connect(&window, &ui::MainWindow::seriesOpened, &window,
                     [&window, options] { window.setPreset(options.preset); });
  }
  if (options.tf) {
    QObject::connect(&window, &ui::MainWindow::seriesOpened, &window,
                     [&window, options] { window.setTransferFunction(*options.tf); });
  }
  window.show();
  // A folder that is there starts opening at once: its listing and volume (the prefetch's) then
  // reach the window through the event loop ahead of the window's first paint, which draws the
  // series instead of empty panes (0.13 s sooner to the first image of a 300-slice CT, measured
  // against the open below in the same run). The loader answers through queued signals, so a
  // scripted run still sees seriesOpened/loadFailed. The rest opens once the event loop runs, so
  // that an error (a folder that is not there) is reported from the loop too.
  const bool openNow = !options.folder.isEmpty() && options.session.isEmpty() && QFileInfo::exists(options.folder);
  if (openNow) {
    window.openFolder(options.folder);
  } else {
    QTimer::singleShot(0, &window, [&window, options] {
      if (!options.session.isEmpty()) window.openSession(options.session, options.folder);
      else if (options.folder.isEmpty()) window.openDemo();
      else window.openFolder(options.folder);
    });
  }
  return app.exec();
}
