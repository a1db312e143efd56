#include "render/cpu_ray_caster.h"

#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedShortArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkVolumeRayCastSpaceLeapingImageFilter.h>

#include <cstring>

namespace render {
namespace {

// VTK's space-leaping filter, told that its min-max volume is built: it then only sets the
// flags for the transfer function in place (its output must already hold a table of its
// extent and three components, or it would allocate a new, unset one).
class AdoptingSpaceLeapFilter : public vtkVolumeRayCastSpaceLeapingImageFilter {
 public:
  static AdoptingSpaceLeapFilter* New();
  vtkTypeMacro(AdoptingSpaceLeapFilter, vtkVolumeRayCastSpaceLeapingImageFilter)

  void adoptMinMax(vtkImageData& table) {
    GetOutput()->SetExtent(table.GetExtent());
    GetOutput()->GetPointData()->SetScalars(table.GetPointData()->GetScalars());
    LastMinMaxBuildTime.Modified();
    LastMinMaxFlagTime = vtkTimeStamp();  // never: the next update sets them
  }

 protected:
  AdoptingSpaceLeapFilter() = default;
};

vtkStandardNewMacro(AdoptingSpaceLeapFilter);

}  // namespace

vtkStandardNewMacro(CpuRayCaster);

CpuRayCaster::CpuRayCaster() {
  SpaceLeapFilter->Delete();
  SpaceLeapFilter = AdoptingSpaceLeapFilter::New();
}

bool CpuRayCaster::normalsCurrent(vtkImageData* input) const {
  return normalsFor_ == input && normalsTime_ == input->GetMTime();
}

bool CpuRayCaster::minMaxCurrent(vtkImageData* input) const {
  return SavedMinMaxInput == input && input->GetMTime() <= SpaceLeapFilter->GetLastMinMaxBuildTime();
}

bool CpuRayCaster::drawsWithOwnMinMax() const {
  return minMaxBuilt_ != 0 && MinMaxVolume && SpaceLeapFilter->GetLastMinMaxBuildTime() == minMaxBuilt_;
}

void CpuRayCaster::startJobs(vtkImageData* input, bool normals, bool minMax, int threads) {
  if (jobsFor_ != input || jobsTime_ != input->GetMTime()) {
    jobs_.clear();
    jobsFor_ = input;
    jobsTime_ = input->GetMTime();
  }
  for (const auto& job : jobs_) {
    normals = normals && !job->hasNormals();
    minMax = minMax && !job->hasMinMax();
  }
  const std::optional<RayCastVoxels> voxels = rayCastVoxels(*input);
  if ((normals || minMax) && voxels)
    jobs_.push_back(std::make_shared<RayCastTablesJob>(*voxels, normals, minMax, GetNumberOfThreads(), threads));
}

void CpuRayCaster::prepareTables(bool shaded) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (input) startJobs(input, shaded && !normalsCurrent(input), !minMaxCurrent(input), GetNumberOfThreads());
}

void CpuRayCaster::adoptTables(const std::shared_ptr<RayCastTablesJob>& job) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (!input || !job) return;
  const std::optional<RayCastVoxels> voxels = rayCastVoxels(*input);
  if (!voxels || !job->isFor(*voxels, GetNumberOfThreads())) return;
  startJobs(input, false, false, 0);  // drops jobs for other voxels
  jobs_.push_back(job);
}

// VTK 9.1's test in UpdateGradients: a gradient opacity other than the constant 1.
bool CpuRayCaster::ownTablesServe(vtkVolume* volume) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (!input || !rayCastVoxels(*input)) return false;
  vtkPiecewiseFunction* gradientOpacity = volume->GetProperty()->GetGradientOpacity(0);
  return !std::strcmp(gradientOpacity->GetType(), "Constant") && gradientOpacity->GetValue(0.0) == 1.0;
}

void CpuRayCaster::Render(vtkRenderer* renderer, vtkVolume* volume) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (input && ownTablesServe(volume)) {
    const bool normals = volume->GetProperty()->GetShade() && !normalsCurrent(input);
    const bool minMax = !minMaxCurrent(input);
    if (normals || minMax) installTables(input, normals, minMax);
    // PerVolumeInitialization moves CurrentScalars to PreviousScalars before it reads the
    // input's: with both the input's scalars, VTK sees the tables made from them current.
    int cellScalars = 0;
    CurrentScalars = GetScalars(input, ScalarMode, ArrayAccessMode, ArrayId, ArrayName, cellScalars);
  } else if (normalsFor_) {
    // Gradient opacity reads real magnitudes: let VTK build its full tables.
    freeGradientTables();
    normalsFor_ = nullptr;
    SavedGradientsInput = nullptr;
  }
  Superclass::Render(renderer, volume);
}

void CpuRayCaster::installTables(vtkImageData* input, bool normals, bool minMax) {
  RayCastTables tables;
  // Twice at most: the second time for what an adopted job another mapper took first held.
  while ((normals && !tables.normals) || (minMax && !tables.minMax)) {
    // The calling thread is one of the mapper's threads: it takes the work left.
    startJobs(input, normals && !tables.normals, minMax && !tables.minMax, GetNumberOfThreads() - 1);
    for (const auto& job : jobs_) {
      std::optional<RayCastTables> taken = job->take();
      if (taken && taken->normals) tables.normals = std::move(taken->normals);
      if (taken && taken->minMax) tables.minMax = std::move(taken->minMax);
    }
    jobs_.clear();
  }
  if (normals) {
    installNormals(std::move(tables.normals));
    normalsFor_ = input;
    normalsTime_ = input->GetMTime();
  }
  if (minMax) {
    installMinMax(std::move(*tables.minMax));
    SavedMinMaxInput = input;
  }
}

void CpuRayCaster::installNormals(std::unique_ptr<unsigned short[]> normals) {
  freeGradientTables();
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  int dim[3];
  input->GetDimensions(dim);
  const vtkIdType sliceSize = static_cast<vtkIdType>(dim[0]) * dim[1];
  NumberOfGradientSlices = dim[2];
  // Owned as VTK owns its own (its destructor and ComputeGradients free them alike).
  ContiguousGradientNormal = normals.release();
  GradientNormal = new unsigned short*[dim[2]];
  for (int z = 0; z < dim[2]; ++z) GradientNormal[z] = ContiguousGradientNormal + z * sliceSize;
  ContiguousGradientMagnitude = new unsigned char[sliceSize]();
  GradientMagnitude = new unsigned char*[dim[2]];
  for (int z = 0; z < dim[2]; ++z) GradientMagnitude[z] = ContiguousGradientMagnitude;
  SavedGradientsInput = input;
  SavedGradientsMTime.Modified();
}

void CpuRayCaster::installMinMax(SpaceLeapTable table) {
  const int* d = table.dims;
  auto values = vtkSmartPointer<vtkUnsignedShortArray>::New();
  values->SetNumberOfComponents(3);
  values->SetArray(table.values.release(), 3 * static_cast<vtkIdType>(d[0]) * d[1] * d[2], 0,
                   vtkAbstractArray::VTK_DATA_ARRAY_DELETE);
  // Where VTK keeps the table between frames, and its filter's output, which it updates.
  MinMaxVolumeCache->Initialize();
  MinMaxVolumeCache->SetExtent(0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1);
  MinMaxVolumeCache->GetPointData()->SetScalars(values);
  static_cast<AdoptingSpaceLeapFilter*>(SpaceLeapFilter)->adoptMinMax(*MinMaxVolumeCache);
  minMaxBuilt_ = SpaceLeapFilter->GetLastMinMaxBuildTime();
}

namespace {

// As vtkFixedPointVolumeRayCastMapper::ComputeGradients frees a previous table: one block, or
// one allocation per slice where it could not get one block.
template <class T>
void freeTable(T**& slices, T*& contiguous, int sliceCount) {
  if (!slices) return;
  if (contiguous) {
    delete[] contiguous;
    contiguous = nullptr;
  } else {
    for (int z = 0; z < sliceCount; ++z) delete[] slices[z];
  }
  delete[] slices;
  slices = nullptr;
}

}  // namespace

void CpuRayCaster::freeGradientTables() {
  freeTable(GradientNormal, ContiguousGradientNormal, NumberOfGradientSlices);
  freeTable(GradientMagnitude, ContiguousGradientMagnitude, NumberOfGradientSlices);
}

}  // namespace render
