// sightline-cli reslice DIR --point X Y Z --normal NX NY NZ [--up UX UY UZ] [--size W H]
//   [--pixel MM] [--slab MM --slab-mode mip|minip|mean] [--series UID] --out FILE.nrrd
// Writes one oblique plane (or slab) of the series as NRRD in LPS, through the same
// render::PlaneReslice the workstation's panes use.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/terminal_text.h"
#include "cli/volume_loading.h"
#include "io/nrrd_writer.h"
#include "render/plane_reslice.h"

namespace {

namespace fs = std::filesystem;
using render::Vec3;

struct ResliceArgs {
  std::string dir, out, seriesUid;
  std::optional<Vec3> point, normal, up;
  int width = 256, height = 256;
  double pixelMm = 0;  // 0: the smallest voxel spacing
  render::Slab slab;
  bool haveSlabMode = false;
};

Vec3 parseVec3(const cli::Args& args, std::size_t& i, const std::string& flag, const char* names) {
  if (i + 3 >= args.size()) throw std::runtime_error(flag + " needs three numbers: " + names);
  Vec3 v;
  for (int c = 0; c < 3; ++c) v[c] = cli::parseNumber(flag, args[++i]);
  return v;
}

int parseSide(const std::string& flag, const std::string& word) {
  const long v = cli::parseCount(flag, word);
  if (v > render::kMaxSlicePixels)
    throw std::runtime_error(flag + " must be at most " + std::to_string(render::kMaxSlicePixels) + " pixels a side, got " + word);
  return static_cast<int>(v);
}

ResliceArgs parse(const cli::Args& args) {
  ResliceArgs r;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--point") {
      r.point = parseVec3(args, i, a, "X Y Z");
    } else if (a == "--normal") {
      r.normal = parseVec3(args, i, a, "NX NY NZ");
    } else if (a == "--up") {
      r.up = parseVec3(args, i, a, "UX UY UZ");
    } else if (a == "--size") {
      if (i + 2 >= args.size()) throw std::runtime_error("--size needs two numbers: W H");
      r.width = parseSide(a, args[++i]);
      r.height = parseSide(a, args[++i]);
    } else if (a == "--pixel") {
      r.pixelMm = cli::parseNumber(a, cli::flagValue(args, i));
      if (!(r.pixelMm >= 1e-3)) throw std::runtime_error("--pixel must be at least 0.001 mm");
    } else if (a == "--slab") {
      r.slab.thicknessMm = cli::parseNumber(a, cli::flagValue(args, i));
      if (!(r.slab.thicknessMm >= 0)) throw std::runtime_error("--slab must be zero (thin) or a positive thickness in mm");
    } else if (a == "--slab-mode") {
      const std::string& m = cli::flagValue(args, i);
      if (m == "mip") r.slab.mode = render::SlabMode::Mip;
      else if (m == "minip") r.slab.mode = render::SlabMode::MinIp;
      else if (m == "mean") r.slab.mode = render::SlabMode::Mean;
      else throw std::runtime_error("--slab-mode must be mip, minip or mean, got '" + m + "'");
      r.haveSlabMode = true;
    } else if (a == "--series") {
      r.seriesUid = cli::flagValue(args, i);
    } else if (a == "--out") {
      r.out = cli::flagValue(args, i);
    } else if (!a.empty() && a[0] == '-') {
      throw std::runtime_error("unknown option '" + a + "' for reslice");
    } else if (r.dir.empty()) {
      r.dir = a;
    } else {
      throw std::runtime_error("unexpected argument '" + a + "' (one DIR only)");
    }
  }
  if (r.dir.empty()) throw std::runtime_error("reslice needs a DIR");
  if (!r.point) throw std::runtime_error("reslice needs --point X Y Z");
  if (!r.normal) throw std::runtime_error("reslice needs --normal NX NY NZ");
  if (r.out.empty()) throw std::runtime_error("reslice needs --out FILE.nrrd");
  if (fs::path(r.out).extension() != ".nrrd") throw std::runtime_error("--out must name a .nrrd file, got '" + r.out + "'");
  if (r.haveSlabMode && !(r.slab.thicknessMm > 0)) throw std::runtime_error("--slab-mode needs --slab MM above zero");
  return r;
}

// Sightline never writes into the folder it reads.
void refuseOutputInsideInput(const std::string& input, const std::string& out) {
  std::error_code ec;
  fs::path in = fs::canonical(input, ec);
  if (ec) return;  // the load reports a missing input
  if (!fs::is_directory(in)) in = in.parent_path();
  const fs::path target = fs::weakly_canonical(fs::absolute(out)).parent_path();
  for (fs::path p = target; !p.empty(); p = p.parent_path()) {
    if (p == in) throw std::runtime_error("--out " + out + " is inside the input folder " + input + "; choose another folder");
    if (p == p.root_path()) break;
  }
  if (!fs::is_directory(target)) throw std::runtime_error("the folder of --out " + out + " does not exist");
}

double smallestSpacingMm(const core::Grid& g) { return std::min({g.spacingMm.x, g.spacingMm.y, g.spacingMm.z}); }

double diagonalMm(const core::Grid& g) {
  const auto corners = g.cornersLps();
  return std::max(norm(corners[7] - corners[0]), smallestSpacingMm(g));
}

std::string xyz(const Vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
  return text;
}

}  // namespace

int cli::runReslice(const Args& args) {
  ResliceArgs a = parse(args);
  // The geometry's own checks (zero or parallel normal/up) before the slower load.
  render::makeSlicePlane(*a.point, *a.normal, a.up, a.width, a.height, 1.0);
  refuseOutputInsideInput(a.dir, a.out);
  const auto volume = loadPickVolume(a.dir, a.seriesUid);
  const core::Grid& g = volume->grid;

  // A point up to one voxel beyond the outermost voxel centres is still on the volume.
  const Vec3 ijk = g.lpsToIndex(*a.point);  // NaN for a singular direction: refused below
  for (int axis = 0; axis < 3; ++axis)
    if (!(ijk[axis] >= -1 && ijk[axis] <= g.dims[axis]))
      throw std::runtime_error("--point " + xyz(*a.point) + " is outside the volume (its first voxel is at " +
                               xyz(g.originLps) + "; see sightline-cli info)");
  const double diagonal = diagonalMm(g);
  if (a.slab.thicknessMm > diagonal) {
    char text[160];
    std::snprintf(text, sizeof text, "--slab %.6g mm is thicker than the volume (%.1f mm corner to corner)", a.slab.thicknessMm, diagonal);
    throw std::runtime_error(text);
  }
  const double smallest = smallestSpacingMm(g);
  const double pixel = a.pixelMm > 0 ? a.pixelMm : smallest;
  if (pixel > diagonal) throw std::runtime_error("--pixel is larger than the whole volume");
  const render::SlicePlane plane = render::makeSlicePlane(*a.point, *a.normal, a.up, a.width, a.height, pixel);

  render::PlaneReslice reslice;
  reslice.setVolume(render::wrapVolume(volume));
  reslice.setPlane(plane, a.slab);
  render::SliceImage image = reslice.image();

  io::NrrdImage nrrd;
  nrrd.sizes = {image.width, image.height, 1};
  const Vec3 origin = plane.pixelToLps(0, 0);
  const Vec3 down = -pixel * plane.upLps;
  const double depth = a.slab.thicknessMm > 0 ? a.slab.thicknessMm : pixel;
  nrrd.originLps = {origin.x, origin.y, origin.z};
  nrrd.axesLps = {std::array<double, 3>{pixel * plane.rightLps.x, pixel * plane.rightLps.y, pixel * plane.rightLps.z},
                  {down.x, down.y, down.z},
                  {depth * plane.normalLps.x, depth * plane.normalLps.y, depth * plane.normalLps.z}};
  nrrd.values = std::move(image.values);
  static const char* kModes[] = {"mip", "minip", "mean"};
  nrrd.comments = {"sightline-cli reslice of series " + cli::terminalSafe(volume->seriesUid),
                   a.slab.thicknessMm > 0 ? std::string("slab ") + kModes[static_cast<int>(a.slab.mode)] + " " +
                                                std::to_string(a.slab.thicknessMm) + " mm (third axis: the slab)"
                                          : std::string("thin plane")};
  io::writeNrrd(a.out, nrrd);
  std::printf("wrote %s: %d x %d pixels of %.4g mm, centre %s, normal %s\n", cli::terminalSafe(a.out).c_str(), plane.width, plane.height,
              pixel, xyz(plane.centreLps).c_str(), xyz(plane.normalLps).c_str());
  return 0;
}
