// What the reader has made while reading one study, as one plain value: picks, rulers,
// angles and curves (positions in LPS mm, each in the Frame of Reference it was placed in),
// and the rendering, slabs and oblique planes chosen for it.
// The document's undo steps are snapshots of this value (before, after), so an undo gives
// back exactly what was there (bit-equal points, identical exports), and autosave and
// sessions write this one value.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "markups/markups.h"
#include "picking/polyline.h"
#include "picking/scene.h"
#include "render/oblique_frame.h"
#include "render/plane_reslice.h"
#include "ui/cuts/cuts_state.h"
#include "ui/segment/segment_state.h"

namespace ui {

// How a pick was made, as the DICOM SR records it: method "wysiwyp", "first-hit", ...;
// position "front" or "centre"; picks opened from a file are "imported" / "file".
struct PickHow {
  std::string method, position;
  bool operator==(const PickHow& o) const { return method == o.method && position == o.position; }
};

// What the Rendering dock sets on the scene: the transfer function and the sampling and blend.
struct RenderingChoice {
  picking::TransferFunction tf;
  bool gradientOpacity = false;
  double sampleDistanceMm = 0;
  picking::BlendMode blend = picking::BlendMode::Composite;
  bool operator==(const RenderingChoice& o) const;
  bool operator!=(const RenderingChoice& o) const { return !(*this == o); }
};

// The panes a slab is kept for, in the Slab dock's order.
enum class SlabPane { Axial, Coronal, Sagittal, Picked };

struct DocumentState {
  std::vector<markups::Point> picks;
  std::vector<PickHow> picksHow;  // one per pick
  std::vector<markups::Line> lines;
  std::vector<markups::Angle> angles;
  picking::Polyline curve;                 // the curve shown and edited (fewer than 2 points: none)
  std::string curveFrameOfReference;       // where the curve's points are
  std::vector<markups::Curve> otherCurves;  // curves opened from files beyond the first, kept for export
  std::optional<RenderingChoice> rendering;  // set when the study's first series opens
  std::array<render::Slab, 4> slabs{};       // per SlabPane
  render::ObliqueFrame oblique;              // the double-oblique planes
  std::vector<Segment> segments;             // ui/segment: masks shared between snapshots
  CutsState cuts;                            // crop box, clip plane, scissors, surfaces (ui/cuts)

  bool operator==(const DocumentState& o) const;
  bool operator!=(const DocumentState& o) const { return !(*this == o); }
  bool empty() const {
    return picks.empty() && lines.empty() && angles.empty() && curve.size() < 2 && otherCurves.empty() &&
           segments.empty();
  }
};

// The same points, bit for bit (as the document's steps compare them).
bool samePoints(const picking::Polyline& a, const picking::Polyline& b);

// What of the state lies in one Frame of Reference (or in an unknown one): what a series in
// it shows and exports. The edited curve comes first, named "Trace". No provenance is set.
markups::Document markupsIn(const DocumentState& state, const std::string& frameOfReferenceUid);

}  // namespace ui
