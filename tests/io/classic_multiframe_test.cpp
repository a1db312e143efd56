// Classic (non-enhanced) multi-frame files: frames SpacingBetweenSlices apart along the
// slice normal form a volume; without any spacing they are one position (cine) and load as
// a 4D series' first frame. The files are written here with GDCM, values known exactly.
#include <gtest/gtest.h>

#include <gdcmDataElement.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>

#include "core/dicom_tags.h"
#include "io/series.h"
#include "tests/io/data_paths.h"

namespace {

void put(gdcm::DataSet& ds, const core::DicomTag& t, gdcm::VR vr, std::string value) {
  if (value.size() % 2) value += vr == gdcm::VR::UI ? '\0' : ' ';
  gdcm::DataElement de(gdcm::Tag(t.group, t.element));
  de.SetVR(vr);
  de.SetByteValue(value.data(), uint32_t(value.size()));
  ds.Insert(de);
}

void putUs(gdcm::DataSet& ds, const core::DicomTag& t, uint16_t value) {
  gdcm::DataElement de(gdcm::Tag(t.group, t.element));
  de.SetVR(gdcm::VR::US);
  de.SetByteValue(reinterpret_cast<const char*>(&value), 2);
  ds.Insert(de);
}

// 8 x 6 pixels, `frames` frames, value = 1000 * frame + pixel index; the normal of the
// orientation below is (0, -0.6, 0.8).
std::string writeMultiFrame(const std::string& name, int frames, const std::string& spacingBetweenSlices) {
  const std::string dir = iotest::scratchFolder("multiframe-" + name);
  gdcm::Writer w;
  gdcm::DataSet& ds = w.GetFile().GetDataSet();
  gdcm::UIDGenerator uid;
  put(ds, core::tag::SOPClassUID, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.20");  // NM Image Storage
  put(ds, core::tag::SOPInstanceUID, gdcm::VR::UI, uid.Generate());
  put(ds, core::tag::Modality, gdcm::VR::CS, "NM");
  put(ds, core::tag::StudyInstanceUID, gdcm::VR::UI, uid.Generate());
  put(ds, core::tag::SeriesInstanceUID, gdcm::VR::UI, uid.Generate());
  put(ds, core::tag::ImagePositionPatient, gdcm::VR::DS, "10\\-20\\30");
  put(ds, core::tag::ImageOrientationPatient, gdcm::VR::DS, "1\\0\\0\\0\\0.8\\0.6");
  put(ds, core::tag::PixelSpacing, gdcm::VR::DS, "2\\1.5");
  if (!spacingBetweenSlices.empty()) put(ds, core::tag::SpacingBetweenSlices, gdcm::VR::DS, spacingBetweenSlices);
  put(ds, core::tag::PhotometricInterpretation, gdcm::VR::CS, "MONOCHROME2");
  put(ds, core::tag::NumberOfFrames, gdcm::VR::IS, std::to_string(frames));
  putUs(ds, core::tag::SamplesPerPixel, 1);
  putUs(ds, core::tag::Rows, 6);
  putUs(ds, core::tag::Columns, 8);
  putUs(ds, core::tag::BitsAllocated, 16);
  putUs(ds, core::tag::BitsStored, 12);
  putUs(ds, core::tag::HighBit, 11);
  putUs(ds, core::tag::PixelRepresentation, 0);
  std::vector<uint16_t> pixels;
  for (int f = 0; f < frames; ++f)
    for (int n = 0; n < 48; ++n) pixels.push_back(uint16_t(1000 * f + n));
  gdcm::DataElement pd(gdcm::Tag(core::tag::PixelData.group, core::tag::PixelData.element));
  pd.SetVR(gdcm::VR::OW);
  pd.SetByteValue(reinterpret_cast<const char*>(pixels.data()), uint32_t(pixels.size() * 2));
  ds.Insert(pd);
  w.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  w.SetFileName((dir + "/multiframe.dcm").c_str());
  EXPECT_TRUE(w.Write());
  return dir;
}

TEST(ClassicMultiFrame, FramesSpacingBetweenSlicesApartFormAVolume) {
  const auto series = io::scanFolder(writeMultiFrame("stack", 5, "2.5"));
  ASSERT_EQ(series.size(), 1u);
  const core::Grid& g = series[0].grid;
  EXPECT_EQ(g.dims, (std::array<int64_t, 3>{8, 6, 5}));
  EXPECT_NEAR(g.spacingMm[0], 1.5, 1e-12);  // PixelSpacing is rows\columns
  EXPECT_NEAR(g.spacingMm[1], 2.0, 1e-12);
  EXPECT_NEAR(g.spacingMm[2], 2.5, 1e-9);
  EXPECT_NEAR(g.direction[5], -0.6, 1e-9);  // k column = normal = row x column
  EXPECT_NEAR(g.direction[8], 0.8, 1e-9);
  EXPECT_TRUE(series[0].warnings.empty());
  const auto v = io::loadSeries(series[0]);
  ASSERT_EQ(v->type, core::VoxelType::Int16);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(v->int16Voxels[size_t(48 * k + 7)], 1000 * k + 7);
}

TEST(ClassicMultiFrame, FramesWithoutSpacingAreCineAtOnePosition) {
  const auto series = io::scanFolder(writeMultiFrame("cine", 4, ""));
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].grid.dims[2], 1);
  ASSERT_FALSE(series[0].warnings.empty());
  EXPECT_NE(series[0].warnings[0].find("4 volumes (4D)"), std::string::npos);
  const auto v = io::loadSeries(series[0]);
  ASSERT_EQ(v->type, core::VoxelType::Int16);
  EXPECT_EQ(v->int16Voxels[7], 7);
}

}  // namespace
