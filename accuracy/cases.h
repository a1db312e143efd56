// The study's cases, in families after the source paper's user study and the picking
// spec's hard cases. docs/accuracy.md lists every case and why it is there.
#pragma once
#include <string>
#include <vector>

#include "accuracy/study_case.h"

namespace accuracy {

// Analytic phantoms: transparent shells, foggy TFs, faint vessels, capillaries, a vortex
// tube, noisy MR-like data, oblique and anisotropic volumes.
std::vector<StudyCase> syntheticCases();
// Presets of the workstation on the demo abdomen (phantom/anatomy.h).
std::vector<StudyCase> anatomyCases();
// The classic volumes in sharedDataDir/volumes (nucleon, hydrogen atom), truth from their
// own trilinear field; empty when the folder is absent.
std::vector<StudyCase> realVolumeCases(const std::string& sharedDataDir);

// All of the above, in that order.
std::vector<StudyCase> buildCases(const std::string& sharedDataDir);

}  // namespace accuracy
