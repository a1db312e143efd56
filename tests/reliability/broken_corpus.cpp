#include "tests/reliability/broken_corpus.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tests/reliability/dicom_edit.h"

namespace reliability {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> filesOf(const phantom::SeriesTruth& t) {
  std::vector<std::string> paths;
  for (const phantom::WrittenFile& f : t.files) paths.push_back(f.path);
  return paths;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

void truncateTo(const std::string& path, uint64_t bytes) { fs::resize_file(path, bytes); }

// Applies edit to every file of a fresh small series in dir; returns dir.
template <class Edit>
std::string editedSeries(const std::string& dir, Edit edit) {
  for (const std::string& f : filesOf(writeSmallSeries(dir))) edit(f);
  return dir;
}

std::vector<BrokenCase> makeCases() {
  std::vector<BrokenCase> c;
  c.push_back({"missing_path", [](const std::string& d) { return d + "/does-not-exist"; }, Expect::Error,
               "no such file or folder"});
  c.push_back({"empty_folder", [](const std::string& d) { return d; }, Expect::Error, "no files"});
  c.push_back({"text_files_only",
               [](const std::string& d) {
                 writeText(d + "/README.txt", "not an image\n");
                 writeText(d + "/DICOMDIR.bak", std::string(200, 'x'));
                 return d;
               },
               Expect::Error, "no DICOM files"});
  c.push_back({"zero_byte_files",
               [](const std::string& d) {
                 for (const char* n : {"IM0001.dcm", "IM0002.dcm", "IM0003"}) writeText(d + "/" + n, "");
                 return d;
               },
               Expect::Error, "no DICOM files"});
  c.push_back({"truncated_header_one_file",
               [](const std::string& d) {
                 const auto t = writeSmallSeries(d);
                 truncateTo(t.files[3].path, 300);  // inside the data set, before any image tag
                 return d;
               },
               Expect::Warning, "gap|missing|uneven|spacing"});
  c.push_back({"truncated_pixels_one_slice",
               [](const std::string& d) {
                 const auto t = writeSmallSeries(d);
                 truncateTo(t.files[4].path, fs::file_size(t.files[4].path) - 100);
                 return d;
               },
               Expect::Error, "truncated pixel data|inconsistent pixel data"});
  c.push_back({"truncated_pixels_all_slices",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { truncateTo(f, pixelDataOffset(f) + 10); });
               },
               Expect::Error, "truncated pixel data|inconsistent pixel data"});
  // Found by fuzz_dicom_file: GDCM allocates and zeroes a declared length before reading it,
  // so each such file cost seconds and gigabytes when decoded.
  c.push_back({"big_endian_pixel_length_4gb",
               [](const std::string& d) {
                 phantom::SeriesOptions o;
                 o.transferSyntax = phantom::TransferSyntax::ExplicitBigEndian;
                 for (const std::string& f : filesOf(writeSmallSeries(d, o))) setPixelDataLength(f, 0xfffffff0u);
                 return d;
               },
               Expect::Error, "damaged pixel data"});
  // Found by fuzz_dicom_series: GDCM's JPEG16 codec asserts on this stream. The codec runs in
  // a decoder child (io/isolated_decode.h), so its abort becomes an error naming the file.
  c.push_back({"corrupt_jpeg_stream_codec_abort",
               [](const std::string& d) {
                 phantom::SeriesOptions o;
                 o.transferSyntax = phantom::TransferSyntax::JpegLossless;
                 const auto files = filesOf(writeSmallSeries(d, o));
                 insertStrayBytesBeforeJpegScan(files[2]);
                 return d;
               },
               Expect::Error, "cannot decode .*SIGABRT"});
  // Found by fuzz_dicom_file: masking by BitsAllocated - BitsStored shifted by 32 or more.
  for (const char* bits : {"0", "40"}) {
    c.push_back({std::string("bits_stored_") + bits,
                 [bits](const std::string& d) {
                   return editedSeries(d, [bits](const std::string& f) { setElement(f, core::tag::BitsStored, "US", bits); });
                 },
                 Expect::Error, "unsupported pixel format .*BitsStored"});
  }
  c.push_back({"wrong_vr_rows_as_text",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { setElement(f, core::tag::Rows, "DS", "16"); });
               },
               Expect::Loads, ""});
  c.push_back({"wrong_vr_position_binary",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { setElement(f, core::tag::ImagePositionPatient, "FD", "1\\2\\3"); });
               },
               Expect::Warning, "ImagePositionPatient"});
  c.push_back({"no_image_position",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { removeElement(f, core::tag::ImagePositionPatient); });
               },
               Expect::Warning, "ImagePositionPatient"});
  c.push_back({"no_pixel_data",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { removeElement(f, core::tag::PixelData); });
               },
               Expect::Error, "no image series"});
  c.push_back({"absurd_rows_columns",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) {
                   setElement(f, core::tag::Rows, "US", "65535");
                   setElement(f, core::tag::Columns, "US", "65535");
                 });
               },
               Expect::Error, "does not fit|inconsistent|pixel data"});
  c.push_back({"absurd_number_of_frames",
               [](const std::string& d) {
                 const auto t = writeSmallSeries(d);
                 for (size_t i = 1; i < t.files.size(); ++i) fs::remove(t.files[i].path);
                 setElement(t.files[0].path, core::tag::NumberOfFrames, "IS", "2147483647");
                 return d;
               },
               Expect::Error, "does not fit|inconsistent|pixel data|frames"});
  c.push_back({"nan_geometry",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { setElement(f, core::tag::ImagePositionPatient, "DS", "nan\\nan\\nan"); });
               },
               Expect::Warning, "ImagePositionPatient"});
  c.push_back({"garbage_geometry",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) {
                   setElement(f, core::tag::ImagePositionPatient, "DS", "abc\\def\\ghi");
                   setElement(f, core::tag::ImageOrientationPatient, "DS", "1\\0\\0\\1\\0\\0");  // parallel axes
                 });
               },
               Expect::Warning, "ImagePositionPatient"});
  c.push_back({"huge_geometry",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { setElement(f, core::tag::ImagePositionPatient, "DS", "1e300\\-1e300\\1e300"); });
               },
               Expect::Warning, "ImagePositionPatient"});
  c.push_back({"one_slice_a_kilometre_away",
               [](const std::string& d) {
                 const auto t = writeSmallSeries(d);
                 setElement(t.files.back().path, core::tag::ImagePositionPatient, "DS", "-11.25\\-11.25\\1000000");
                 return d;
               },
               Expect::Warning, "too uneven to resample"});
  c.push_back({"zero_pixel_spacing",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { setElement(f, core::tag::PixelSpacing, "DS", "0\\0"); });
               },
               Expect::Warning, "PixelSpacing"});
  c.push_back({"all_slices_at_one_position",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) { setElement(f, core::tag::ImagePositionPatient, "DS", "0\\0\\0"); });
               },
               Expect::Warning, "volumes \\(4D\\)"});
  c.push_back({"duplicate_slices",
               [](const std::string& d) {
                 const auto t = writeSmallSeries(d);
                 fs::copy_file(t.files[2].path, d + "/copy-of-slice-2.dcm");
                 fs::copy_file(t.files[5].path, d + "/copy-of-slice-5");
                 return d;
               },
               Expect::Warning, "share a slice position"});
  c.push_back({"missing_slices",
               [](const std::string& d) {
                 phantom::SeriesOptions o;
                 o.missingSlices = {3, 4};
                 writeSmallSeries(d, o);
                 return d;
               },
               Expect::Warning, "gap|missing|uneven"});
  c.push_back({"interleaved_series",
               [](const std::string& d) {
                 phantom::SeriesOptions a, b;
                 a.fileNaming = b.fileNaming = phantom::FileNaming::ByUid;
                 b.seriesNumber = 2;
                 b.seriesDescription = "second";
                 b.rescaleIntercept = -24;
                 const auto first = writeSmallSeries(d, a);
                 b.studyUid = first.studyUid;
                 writeSmallSeries(d, b);
                 return d;
               },
               Expect::Loads, ""});
  c.push_back({"non_image_objects_only",
               [](const std::string& d) {
                 return editedSeries(d, [](const std::string& f) {
                   setElement(f, core::tag::SOPClassUID, "UI", "1.2.840.10008.5.1.4.1.1.88.11");  // Basic Text SR
                   for (DicomTag t : {core::tag::Rows, core::tag::Columns, core::tag::PixelData}) removeElement(f, t);
                 });
               },
               Expect::Error, "no image series"});
  c.push_back({"symlink_loop_beside_series",
               [](const std::string& d) {
                 writeSmallSeries(d + "/series");
                 fs::create_directory_symlink("..", d + "/series/up");
                 fs::create_directory_symlink(".", d + "/here");
                 fs::create_symlink("self", d + "/self");  // ELOOP when followed
                 return d;
               },
               Expect::Loads, ""});
  c.push_back({"symlink_loop_only",
               [](const std::string& d) {
                 fs::create_directory(d + "/a");
                 fs::create_directory_symlink("../a", d + "/a/loop");
                 fs::create_symlink("self", d + "/self");
                 return d;
               },
               Expect::Error, "no files"});
  return c;
}

}  // namespace

const std::vector<BrokenCase>& brokenCases() {
  static const std::vector<BrokenCase> cases = makeCases();
  return cases;
}

phantom::SeriesTruth writeSmallSeries(const std::string& dir, phantom::SeriesOptions options) {
  phantom::Voxels v;
  v.grid.dims = {16, 16, 8};
  v.grid.spacingMm = {1.5, 1.5, 2};
  v.grid.originLps = {-11.25, -11.25, -7};
  v.type = core::VoxelType::Int16;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        const phantom::Vec3 p = v.grid.indexToLps(i, j, k);
        v.int16Voxels.push_back(p.x * p.x + p.y * p.y + p.z * p.z < 36 ? 1200 : -1000);
      }
  return phantom::writeSeries(v, options, dir);
}

std::vector<std::string> rayThroughSmallSeries() { return {"--ray", "0", "0", "-100", "0", "0", "1"}; }

}  // namespace reliability
