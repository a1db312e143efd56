// meshio::readMesh: every format gives back the triangles written (an icosphere), a SPACE=RAS
// STL is flipped to LPS, bad files are one clear error; and sightline-cli pick --mesh end to end.
#include <gtest/gtest.h>

#include <unistd.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "meshio/mesh_file.h"
#include "picking/pick.h"
#include "tests/meshio/mesh_files.h"
#include "tests/picking/icosphere.h"
#include "tests/picking/picking_fixture.h"
#include "tests/support/cli_run.h"

namespace fs = std::filesystem;
using core::Vec3;

namespace {

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(SIGHTLINE_BINARY_DIR) / "tests" / ("meshio_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    mesh_ = picking_test::icosphere({5, -7, 12}, 10, 2);  // 320 triangles
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  void writeVtp(const std::string& p) const {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const Vec3& v : mesh_.verticesLps) points->InsertNextPoint(v.x, v.y, v.z);
    vtkNew<vtkCellArray> polys;
    for (const auto& t : mesh_.triangles) {
      const vtkIdType ids[3] = {t[0], t[1], t[2]};
      polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetPolys(polys);
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(p.c_str());
    w->SetInputData(poly);
    ASSERT_EQ(w->Write(), 1);
  }

  // The same set of triangles (as sets of rounded corner coordinates) as mesh_, to tol.
  void expectSameTriangles(const picking::TriangleMesh& got, double tolMm) const {
    ASSERT_EQ(got.triangles.size(), mesh_.triangles.size());
    auto key = [&](const picking::TriangleMesh& m, const std::array<int, 3>& t) {
      Vec3 c = (1.0 / 3) * (m.verticesLps[t[0]] + m.verticesLps[t[1]] + m.verticesLps[t[2]]);
      return std::array<long, 3>{std::lround(c.x * 100), std::lround(c.y * 100), std::lround(c.z * 100)};
    };
    std::set<std::array<long, 3>> want;
    for (const auto& t : mesh_.triangles) want.insert(key(mesh_, t));
    int matched = 0;
    for (const auto& t : got.triangles) matched += want.count(key(got, t)) ? 1 : 0;
    EXPECT_GE(matched, static_cast<int>(mesh_.triangles.size()) * 95 / 100);  // rounding at .005 boundaries
    // Every vertex on the sphere (centre (5,-7,12), r 10) to tol: no flip, no shift.
    for (const Vec3& v : got.verticesLps) EXPECT_NEAR(core::norm(v - Vec3{5, -7, 12}), 10.0, tolMm);
  }

  fs::path dir_;
  picking::TriangleMesh mesh_;
};

TEST_F(MeshFiles, EveryFormatReadsBackInLps) {
  meshio_test::writeAsciiStl(mesh_, path("a.stl"), "icosphere");
  meshio_test::writeBinaryStl(mesh_, path("b.stl"), "binary STL, no space tag");
  meshio_test::writeBinaryStl(mesh_, path("lps.stl"), "SPACE=LPS");
  meshio_test::writeObj(mesh_, path("c.OBJ"));
  meshio_test::writePly(mesh_, path("d.ply"));
  writeVtp(path("e.vtp"));
  // float32 in every reader (VTK reads PLY and VTP points as float too)
  for (const auto& [name, format, tol] : {std::tuple{"a.stl", "stl", 1e-5}, {"b.stl", "stl", 1e-5},
                                          {"lps.stl", "stl", 1e-5}, {"c.OBJ", "obj", 1e-5},
                                          {"d.ply", "ply", 1e-5}, {"e.vtp", "vtp", 1e-5}}) {
    SCOPED_TRACE(name);
    const meshio::MeshFile m = meshio::readMesh(path(name));
    EXPECT_EQ(m.format, format);
    EXPECT_FALSE(m.flippedFromRas);
    expectSameTriangles(m.mesh, tol);
  }
}

// 3D Slicer writes STL in RAS with "SPACE=RAS" in the header: x and y come back negated.
TEST_F(MeshFiles, RasStlIsFlippedToLps) {
  meshio_test::writeBinaryStl(mesh_, path("ras.stl"), "SPACE=RAS", -1);
  picking::TriangleMesh rasAscii = mesh_;
  for (Vec3& v : rasAscii.verticesLps) v = {-v.x, -v.y, v.z};
  meshio_test::writeAsciiStl(rasAscii, path("ras_ascii.stl"), "SPACE=RAS");
  EXPECT_TRUE(meshio::stlHeaderSaysRas(path("ras.stl")));
  EXPECT_TRUE(meshio::stlHeaderSaysRas(path("ras_ascii.stl")));
  for (const char* name : {"ras.stl", "ras_ascii.stl"}) {
    SCOPED_TRACE(name);
    const meshio::MeshFile m = meshio::readMesh(path(name));
    EXPECT_TRUE(m.flippedFromRas);
    expectSameTriangles(m.mesh, 1e-5);
  }
  // Read without the flip, the RAS file's sphere is centred at (-5, 7, 12).
  meshio_test::writeBinaryStl(mesh_, path("ras_untagged.stl"), "no tag", -1);
  const meshio::MeshFile raw = meshio::readMesh(path("ras_untagged.stl"));
  EXPECT_NEAR(core::norm(raw.mesh.verticesLps[0] - Vec3{-5, 7, 12}), 10.0, 1e-5);
}

TEST_F(MeshFiles, BadFilesGiveOneClearError) {
  std::ofstream(path("empty.stl")).flush();
  std::ofstream(path("garbage.ply")) << "this is not a ply file\n";
  std::ofstream(path("garbage.vtp")) << "<VTKFile type=\"PolyData\"><broken";
  std::ofstream(path("lines.obj")) << "v 0 0 0\nv 1 0 0\nl 1 2\n";
  std::ofstream(path("mesh.xyz")) << "1 2 3\n";
  // These three crash vtkPLYReader 9.1 (segfault, double free): meshio reads PLY itself.
  const std::string plyHead = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::ofstream(path("noprops.ply")) << "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n";
  std::ofstream(path("cut.ply")) << plyHead << "0 0 0\n1 0 0\n";
  std::ofstream(path("cutbin.ply")) << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                       "property float y\nproperty float z\nend_header\n\x01\x02";
  std::ofstream(path("index.ply")) << plyHead << "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  std::ofstream(path("index.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
  for (const auto& [name, needle] :
       {std::pair{"missing.stl", "not a readable file"}, {"empty.stl", "empty"}, {"garbage.ply", ""},
        {"garbage.vtp", ""}, {"lines.obj", "no triangles"}, {"mesh.xyz", "unknown mesh format"},
        {"noprops.ply", "no x, y, z"}, {"cut.ply", "ends early"}, {"cutbin.ply", "ends early"},
        {"index.ply", "names vertex 7 of 3"}, {"index.obj", "of 3"}}) {
    SCOPED_TRACE(name);
    try {
      meshio::readMesh(path(name));
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("mesh " + path(name) + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

// The real executable: a bright sphere in an NRRD volume and a shell STL around it. A
// faint shell picks the sphere (kind volume), a strong one the shell (kind surface, mesh 1
// when it is the second --mesh), within 0.05 mm of the exact crossing.
TEST_F(MeshFiles, CliPickWithMeshes) {
  phantom::Phantom p;
  p.backgroundValue = -1000;
  p.add(phantom::Sphere{{0, 0, 0}, 8}, 1000, "sphere");
  const auto v = picking_test::voxelize(p, picking_test::cubeGrid(48, 1.0));
  fs::create_directories(dir_ / "series");
  {
    const core::Grid& g = v.grid;
    std::ofstream f(dir_ / "series" / "volume.nrrd", std::ios::binary);
    f.precision(17);
    f << "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: " << g.dims[0] << " "
      << g.dims[1] << " " << g.dims[2] << "\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: ("
      << g.originLps.x << "," << g.originLps.y << "," << g.originLps.z << ")\nendian: little\nencoding: raw\n\n";
    f.write(reinterpret_cast<const char*>(v.int16Voxels.data()), std::streamsize(v.int16Voxels.size() * 2));
  }
  const auto shell = picking_test::icosphere({0, 0, 0}, 18, 4);
  meshio_test::writeBinaryStl(shell, path("shell.stl"), "SPACE=RAS", -1);  // Slicer-style
  const auto aside = picking_test::icosphere({100, 100, 100}, 3, 1);
  meshio_test::writeObj(aside, path("aside.obj"));
  std::ofstream(path("garbage.ply")) << "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n";
  const std::string series = (dir_ / "series").string();
  std::vector<std::string> base{"pick", series, "--ray", "1.3", "0.7", "-60", "0", "0", "1",
                                "--preset", "ct-bone", "--json", "--position", "front"};
  auto run = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), base.begin(), base.end());
    return testsupport::runCli(extra);
  };
  const auto faint = run({"--mesh", path("aside.obj"), "--mesh-opacity", "0.5", "--mesh", path("shell.stl"),
                          "--mesh-opacity", "0.05"});
  ASSERT_TRUE(testsupport::exitedInTime(faint));
  ASSERT_EQ(faint.exitCode, 0) << faint.err;
  EXPECT_NE(faint.out.find("\"kind\":\"volume\""), std::string::npos) << faint.out;
  EXPECT_NE(faint.out.find("\"mesh\":null"), std::string::npos) << faint.out;

  const auto strong = run({"--mesh", path("aside.obj"), "--mesh-opacity", "0.5", "--mesh", path("shell.stl"),
                           "--mesh-opacity", "0.9"});
  ASSERT_TRUE(testsupport::exitedInTime(strong));
  ASSERT_EQ(strong.exitCode, 0) << strong.err;
  EXPECT_NE(strong.out.find("\"kind\":\"surface\""), std::string::npos) << strong.out;
  EXPECT_NE(strong.out.find("\"mesh\":1"), std::string::npos) << strong.out;
  // The exact crossing of the float32 STL's triangles (flipped back to LPS).
  const meshio::MeshFile lps = meshio::readMesh(path("shell.stl"));
  const double truth = picking_test::bruteForceCrossings(lps.mesh, {1.3, 0.7, -60}, {0, 0, 1}).front();
  const auto at = strong.out.find("\"s\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::strtod(strong.out.c_str() + at + 4, nullptr), truth, 0.05) << strong.out;

  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"--mesh", path("shell.stl")},
           {"--mesh", path("shell.stl"), "--mesh-opacity", "1.5"},
           {"--mesh", path("nothing.stl"), "--mesh-opacity", "0.5"},
           {"--mesh", path("garbage.ply"), "--mesh-opacity", "0.5"},
           {"--mesh-opacity", "0.5"}}) {
    const auto r = run(bad);
    ASSERT_TRUE(testsupport::exitedInTime(r));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // VTK's own output captured
  }
}

}  // namespace
