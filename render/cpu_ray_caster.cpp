#include "render/cpu_ray_caster.h"

#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstring>

namespace render {

vtkStandardNewMacro(CpuRayCaster);

bool CpuRayCaster::installedFor(vtkImageData* input) const {
  return installedFor_ == input && installedTime_ == input->GetMTime();
}

void CpuRayCaster::prepareNormals() {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (!input) return;
  const vtkMTimeType time = input->GetMTime();
  if (installedFor(input) || (job_ && jobFor_ == input && jobTime_ == time)) return;
  const std::optional<ShadingNormalsInput> voxels = shadingNormalsInput(*input);
  if (!voxels) return;
  job_ = std::make_shared<ShadingNormalsJob>(*voxels, GetNumberOfThreads());
  jobFor_ = input;
  jobTime_ = time;
}

void CpuRayCaster::adoptNormals(const std::shared_ptr<ShadingNormalsJob>& job) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (!input || !job) return;
  const std::optional<ShadingNormalsInput> voxels = shadingNormalsInput(*input);
  if (!voxels || !job->isFor(*voxels, GetNumberOfThreads())) return;
  job_ = job;
  jobFor_ = input;
  jobTime_ = input->GetMTime();
}

// VTK 9.1's test in UpdateGradients: a gradient opacity other than the constant 1.
bool CpuRayCaster::ownNormalsServe(vtkVolume* volume) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (!input || !shadingNormalsInput(*input)) return false;
  vtkPiecewiseFunction* gradientOpacity = volume->GetProperty()->GetGradientOpacity(0);
  return !std::strcmp(gradientOpacity->GetType(), "Constant") && gradientOpacity->GetValue(0.0) == 1.0;
}

void CpuRayCaster::Render(vtkRenderer* renderer, vtkVolume* volume) {
  vtkImageData* input = vtkImageData::SafeDownCast(GetInput());
  if (input && ownNormalsServe(volume)) {
    if (volume->GetProperty()->GetShade() && !installedFor(input)) {
      prepareNormals();
      std::unique_ptr<unsigned short[]> normals = job_->take();
      job_.reset();
      if (!normals)  // an adopted job another mapper took first
        normals = computeShadingNormals(*shadingNormalsInput(*input), GetNumberOfThreads(), *DirectionEncoder);
      installNormals(std::move(normals));
    }
    if (installedFor_ == input) {
      // PerVolumeInitialization moves CurrentScalars to PreviousScalars before it reads the
      // input's: with both the input's scalars, UpdateGradients sees its tables current.
      int cellScalars = 0;
      CurrentScalars = GetScalars(input, ScalarMode, ArrayAccessMode, ArrayId, ArrayName, cellScalars);
    }
  } else if (installedFor_) {
    // Gradient opacity reads real magnitudes: let VTK build its full tables.
    freeGradientTables();
    installedFor_ = nullptr;
    SavedGradientsInput = nullptr;
  }
  Superclass::Render(renderer, volume);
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
  installedFor_ = jobFor_;
  installedTime_ = jobTime_;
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
