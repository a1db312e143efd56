#include "meshio/mesh_file.h"
#include "meshio/ply_reader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace meshio {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// VTK reports parse errors as events, not exceptions: collect the first one.
struct ErrorCatcher {
  std::string message;
  vtkNew<vtkCallbackCommand> command;
  ErrorCatcher() {
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* me = static_cast<ErrorCatcher*>(self);
      if (me->message.empty() && data) {
        std::string m = static_cast<const char*>(data);
        // VTK's text is "ERROR: In file, line N\nvtkClass (0x...): message"; keep the message.
        const auto colon = m.find("): ");
        if (colon != std::string::npos) m = m.substr(colon + 3);
        while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
        std::replace(m.begin(), m.end(), '\n', ' ');
        me->message = m;
      }
    });
  }
  void watch(vtkObject* o) {
    o->AddObserver(vtkCommand::ErrorEvent, command);
    o->AddObserver(vtkCommand::WarningEvent, command);
  }
};

// Everything else VTK says while reading (the pipeline's executive, the XML parser) goes to
// the output window: captured while a file is read, so a bad file is one error line and
// nothing on stderr. Not thread-safe (one global window): read meshes on one thread.
class CapturingOutputWindow : public vtkOutputWindow {
 public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow)
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* t) override { keep(t); }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::string first;

 private:
  void keep(const char* t) {
    if (!first.empty() || !t) return;
    std::string m = t;
    const auto colon = m.find("): ");
    if (colon != std::string::npos) m = m.substr(colon + 3);
    while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
    std::replace(m.begin(), m.end(), '\n', ' ');
    first = m;
  }
};
vtkStandardNewMacro(CapturingOutputWindow);

struct OutputCapture {
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkNew<CapturingOutputWindow> window;
  // VTK also logs each error to stderr through vtkLogger before the window sees it.
  vtkLogger::Verbosity stderrVerbosity = vtkLogger::GetCurrentVerbosityCutoff();
  OutputCapture() {
    vtkOutputWindow::SetInstance(window);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~OutputCapture() {
    vtkLogger::SetStderrVerbosity(stderrVerbosity);
    vtkOutputWindow::SetInstance(previous);
  }
};

// An OBJ face may name a vertex the file does not have (VTK passes it on).
template <class Fail>
void checkIndices(const picking::TriangleMesh& m, Fail fail) {
  const int n = static_cast<int>(m.verticesLps.size());
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (int k : m.triangles[i])
      if (k < 0 || k >= n)
        throw fail("triangle " + std::to_string(i) + " names vertex " + std::to_string(k) + " of " + std::to_string(n));
}

}  // namespace

bool stlHeaderSaysRas(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[80] = {};
  in.read(header, sizeof header);
  std::string h(header, static_cast<std::size_t>(in.gcount()));
  // An ascii STL's first line holds the name; a binary STL's 80 bytes are free text.
  if (lower(h.substr(0, 5)) == "solid") h = h.substr(0, h.find('\n'));
  const std::string u = lower(h);
  const auto at = u.find("space=");
  return at != std::string::npos && u.compare(at + 6, 3, "ras") == 0;
}

MeshFile readMesh(const std::string& path) {
  auto fail = [&](const std::string& problem) { return std::runtime_error("mesh " + path + ": " + problem); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw fail("not a readable file");
  if (std::filesystem::file_size(path, ec) == 0) throw fail("the file is empty");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw fail("cannot be opened");
  }
  MeshFile out;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  OutputCapture captured;
  ErrorCatcher errors;
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".stl") {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    r->ScalarTagsOff();
    reader = r;
    out.format = "stl";
    out.flippedFromRas = stlHeaderSaysRas(path);
  } else if (ext == ".obj") {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    out.format = "obj";
  } else if (ext == ".ply") {  // ply_reader.h: VTK's reader crashes on malformed files
    out.format = "ply";
    try {
      out.mesh = readPly(path);
    } catch (const std::runtime_error& e) {
      throw fail(e.what());
    }
    checkIndices(out.mesh, fail);
    return out;
  } else if (ext == ".vtp") {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    out.format = "vtp";
  } else {
    throw fail("unknown mesh format '" + ext + "' (STL, OBJ, PLY or VTP)");
  }
  errors.watch(reader);
  vtkNew<vtkTriangleFilter> triangles;
  errors.watch(triangles);
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  if (!errors.message.empty()) throw fail(errors.message);
  if (!captured.window->first.empty()) throw fail(captured.window->first);
  vtkPolyData* poly = triangles->GetOutput();
  if (!poly || !poly->GetPoints() || poly->GetNumberOfPolys() == 0) throw fail("no triangles in the file");
  vtkPoints* points = poly->GetPoints();
  const vtkIdType np = points->GetNumberOfPoints();
  out.mesh.verticesLps.resize(static_cast<std::size_t>(np));
  const double sign = out.flippedFromRas ? -1.0 : 1.0;
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw fail("point " + std::to_string(i) + " is not a finite number");
    out.mesh.verticesLps[static_cast<std::size_t>(i)] = {sign * p[0], sign * p[1], p[2]};
  }
  vtkCellArray* polys = poly->GetPolys();
  out.mesh.triangles.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);) {
    if (ids->GetNumberOfIds() != 3) continue;
    out.mesh.triangles.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                                  static_cast<int>(ids->GetId(2))});
  }
  if (out.mesh.triangles.empty()) throw fail("no triangles in the file");
  checkIndices(out.mesh, fail);
  return out;
}

}  // namespace meshio
