// fuzz_seed_corpus OUTDIR: seed inputs for the fuzz harnesses, written by the phantom
// generator: OUTDIR/file/ (one slice per transfer syntax and variant) and OUTDIR/series/
// (three slices joined in the fuzz::splitFiles format), plus Siemens mosaics (three slices
// tiled in one file, with both the private tile count and a CSA header).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_input.h"
#include "phantom/dicom_writer.h"

namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

phantom::Voxels smallVolume() {
  phantom::Voxels v;
  v.grid.dims = {8, 8, 3};
  v.grid.spacingMm = {0.75, 0.75, 2.5};
  v.grid.originLps = {-3, -3, 10};
  v.type = core::VoxelType::Int16;
  for (int i = 0; i < 8 * 8 * 3; ++i) v.int16Voxels.push_back(int16_t((i * 37) % 1400 - 1000));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seed_corpus OUTDIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  try {
    fs::create_directories(out / "file");
    fs::create_directories(out / "series");
    const fs::path work = out / "phantom-series";
    fs::remove_all(work);
    using TS = phantom::TransferSyntax;
    int n = 0;
    for (TS ts : {TS::ExplicitLittleEndian, TS::ImplicitLittleEndian, TS::ExplicitBigEndian, TS::RleLossless,
                  TS::JpegLossless, TS::JpegLsLossless, TS::Jpeg2000Lossless}) {
      for (int variant = 0; variant < 2; ++variant) {
        phantom::SeriesOptions o;
        o.transferSyntax = ts;
        if (variant == 1) {  // MR, unsigned 12-bit, rescaled, MONOCHROME1, tilted
          o.modality = phantom::Modality::MR;
          o.signedPixels = false;
          o.bitsStored = 12;
          o.rescaleSlope = 0.5;
          o.monochrome1 = true;
          o.gantryTiltDeg = 12;
        }
        phantom::Voxels v = smallVolume();
        if (variant == 1) {
          for (auto& x : v.int16Voxels) x = int16_t(x + 1000);
          v.grid = phantom::withGantryTilt(v.grid, 12);
        }
        const fs::path dir = work / std::to_string(n);
        const phantom::SeriesTruth t = phantom::writeSeries(v, o, dir.string());
        std::vector<std::string> files;
        for (const phantom::WrittenFile& f : t.files) files.push_back(readAll(f.path));
        std::ofstream(out / "file" / ("seed-" + std::to_string(n)), std::ios::binary) << files.front();
        std::ofstream(out / "series" / ("seed-" + std::to_string(n)), std::ios::binary) << fuzz::joinFiles(files);
        ++n;
      }
    }
    for (TS ts : {TS::ExplicitLittleEndian, TS::JpegLossless}) {
      phantom::SeriesOptions o;
      o.transferSyntax = ts;
      o.modality = phantom::Modality::MR;
      o.siemensMosaic = phantom::SiemensMosaic::Both;
      const fs::path dir = work / std::to_string(n);
      const phantom::SeriesTruth t = phantom::writeSeries(smallVolume(), o, dir.string());
      const std::string mosaic = readAll(t.files.front().path);
      std::ofstream(out / "file" / ("seed-" + std::to_string(n)), std::ios::binary) << mosaic;
      std::ofstream(out / "series" / ("seed-" + std::to_string(n)), std::ios::binary) << fuzz::joinFiles({mosaic});
      ++n;
    }
    // PACS answers: a WADO-RS body of two slices, QIDO-RS studies and series.
    fs::create_directories(out / "multipart");
    fs::create_directories(out / "qido");
    std::string wado = std::string(1, '\x07') + "multipart/related; type=\"application/dicom\"; boundary=sightline-seed\n";
    for (int s = 0; s < 2; ++s) {
      wado += "--sightline-seed\r\nContent-Type: application/dicom\r\n\r\n" +
              readAll((work / "0" / ("IM000" + std::to_string(s + 1) + ".dcm")).string()) + "\r\n";
    }
    std::ofstream(out / "multipart" / "seed-0", std::ios::binary) << wado + "--sightline-seed--\r\n";
    // The same body as HTTP answers: chunked (as Orthanc streams it) and with a length.
    fs::create_directories(out / "http");
    const std::string body = wado.substr(wado.find('\n') + 1) + "--sightline-seed--\r\n";
    const std::string head = std::string(1, '\x05') + "HTTP/1.1 200 OK\r\nContent-Type: " + wado.substr(1, wado.find('\n') - 1) + "\r\n";
    char size[32];
    std::snprintf(size, sizeof size, "%zx", body.size());
    std::ofstream(out / "http" / "seed-0", std::ios::binary)
        << head + "Transfer-Encoding: chunked\r\n\r\n" + size + "\r\n" + body + "\r\n0\r\n\r\n";
    std::ofstream(out / "http" / "seed-1", std::ios::binary)
        << head + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
    std::ofstream(out / "qido" / "seed-0") << R"([{"0020000D": {"vr": "UI", "Value": ["1.2.3"]}, )"
                                              R"("00100010": {"vr": "PN", "Value": [{"Alphabetic": "Doe^Jane"}]}, )"
                                              R"("00080061": {"vr": "CS", "Value": ["CT", "SR"]}, )"
                                              R"("00201206": {"vr": "IS", "Value": [2]}, "00201208": {"vr": "IS", "Value": ["18"]}}])";
    std::ofstream(out / "qido" / "seed-1") << R"([{"0020000E": {"vr": "UI", "Value": ["1.2.3.4"]}, )"
                                              R"("00200011": {"vr": "IS", "Value": [7]}, "0008103E": {"vr": "LO"}}])";
    fs::remove_all(work);
    std::printf("fuzz_seed_corpus: %d file seeds and %d series seeds, HTTP, multipart and QIDO seeds in %s\n", n, n, out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
