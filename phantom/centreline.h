// Vessels with analytic centrelines: a curve c(t), t in [0, 1], in LPS mm, and the tube of
// a given radius around it (a chain of capsules whose chords stay within a few micrometres
// of the curve). The trace and curved-reformation tests compare against c(t) itself.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "phantom/model.h"

namespace phantom {

struct Centreline {
  std::function<Vec3(double)> at;  // t in [0, 1]
  double lengthMm = 0;             // analytic arc length
};

// A helix about axisLps through centreLps: radius, rise per turn, number of turns; t = 0
// at the bottom turn's start (the point centre + radius * u - half the height along axis).
Centreline helix(Vec3 centreLps, Vec3 axisLps, double radiusMm, double pitchMm, double turns);
// A tortuous vessel from start to end: the straight line plus sinusoidal swings of the
// given amplitudes along two directions perpendicular to it (waves1, waves2 half-waves
// each, so the ends stay put). Its arc length is integrated numerically (1e5 steps).
Centreline tortuous(Vec3 startLps, Vec3 endLps, double amplitude1Mm, double waves1, double amplitude2Mm,
                    double waves2);
// The polyline through the given vertices (the demo's aorta and iliacs).
Centreline polylineCentreline(std::vector<Vec3> vertices);

// The tube of radiusMm around c(t) for t in [t0, t1], as `segments` capsules.
void addTube(Phantom& phantom, const Centreline& centreline, double radiusMm, double value, const std::string& name,
             double t0 = 0, double t1 = 1, int segments = 400);

// Distance from p to the curve (dense sampling, then a golden-section refinement), and the
// parameter of the nearest point.
double distanceToCentreline(const Centreline& centreline, Vec3 pLps, double* tNearest = nullptr);

}  // namespace phantom
