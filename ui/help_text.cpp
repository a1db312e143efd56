#include "ui/help_text.h"

namespace ui {

QString helpHtml() {
  return R"(<h2>Sightline</h2>
<p>The 3D view (top left) shows a volume rendering; the axial, coronal and sagittal panes show
patient planes through the linked crosshair, in radiological convention (patient right on the
screen's left). Double-click a pane to maximise it; double-click again to return to 2x2.</p>

<h3>Click-to-slice (3D view)</h3>
<ul>
<li><b>Click</b> (without dragging) on what you see: Sightline finds the structure that dominates
that pixel (WYSIWYP: the largest jump of accumulated opacity along the ray), moves every MPR
crosshair there and shows a slice through it, facing you (perpendicular to the viewing direction).</li>
<li>By default the slice goes through the <b>centre</b> of the structure; <b>Pick Front Surface</b>
(F) places it on the front surface instead.</li>
<li><b>Click the same spot again</b>, or press <b>H</b>, to hide the volume rendering and see the
slice unobstructed; click again (or H) to bring it back.</li>
<li>With a slice shown: <b>wheel</b>, <b>PageUp/PageDown</b> or <b>Up/Down</b> move it along its
normal (one step = the smallest voxel spacing; Shift+PageUp/PageDown = 10 steps; forward/PageUp moves it away
from you), <b>Shift+left-drag</b> drags it (up = away). The MPR panes follow.</li>
<li>Nothing visible under the click: the status bar says so and nothing moves.</li>
<li><b>Pick</b> menu / toolbar: choose WYSIWYP or a baseline (first hit, accumulated threshold 0.5,
per-sample isovalue 0.05, maximum value, maximum contribution). The <b>Ray Profile</b> dock plots
accumulated opacity A and its derivatives along the last ray, the candidate intervals (the chosen
one highlighted) and where every method would have picked.</li>
</ul>

<h3>Trace and curved MPR</h3>
<ul>
<li><b>T</b> (Trace in the toolbar or the Trace menu) turns the trace tool on: a <b>left-drag</b> in
the 3D view along a vessel you see traces its centreline (every mouse move picks along its ray and
keeps to the vessel it started on). <b>Ctrl+left-drag</b> traces without the tool. The status bar
counts the moves on the vessel and the gaps bridged, or says the trace ended. Trace &gt; Recentre
moves the curve onto the vessel's axis (on by default).</li>
<li>The curve is drawn in the 3D view and, near the slice, in each MPR pane (a ring where it
crosses the slice); <b>drag a control point</b> in an MPR pane to move it in that slice.
<b>Shift+click on the curve</b> inserts a point there (keep the button down to drag it on),
<b>Shift+click beyond an end</b> extends the curve to the click, and <b>right-click a point</b>
removes it (a curve keeps at least two; Trace &gt; Clear Curve removes the whole curve).</li>
<li>The <b>Curved MPR</b> dock shows the straightened (or stretched) CPR, rotatable about the
curve, and the cross-section at the marked position with the lumen's minimum and maximum
diameter and area; the wheel or a drag on the CPR moves the cross-section.</li>
<li>File &gt; Save Curve / Open Curve: Slicer Curve markups (.mrk.json, LPS).</li>
</ul>

<h3>3D view navigation</h3>
<ul>
<li>Left-drag: rotate. Right-drag: zoom. Middle-drag or Shift+left-drag (no slice shown): pan.
Wheel (no slice shown): zoom. <b>R</b>: reset the camera (patient seen from the front, head up).</li>
<li>The cube in the corner names the patient directions (L/R, A/P, S/I).</li>
</ul>

<h3>MPR panes</h3>
<ul>
<li>Wheel, PageUp/PageDown, Up/Down: next/previous slice.</li>
<li>Left-drag: window/level (horizontal = window, vertical = level). Keys 1-4: CT presets brain, bone,
lung, abdomen; 0: the data's default. View &gt; Window/Level applies a preset to every pane.</li>
<li>Left click or Shift+move: set the crosshair (all panes follow).</li>
<li>Right-drag: zoom. Middle-drag: pan. R: reset the pane.</li>
<li><b>Double-oblique</b>: drag a small square handle on a crosshair line to rotate the other two
planes about the crosshair; each pane then scrolls along its own normal. <b>Ctrl+Shift+R</b> returns
to axial, coronal and sagittal; <b>O</b> outlines the three planes in the 3D view.</li>
<li><b>Slabs</b>: S cycles MIP, MinIP and mean; ] and [ make the slab 2 mm thicker or thinner
(0 = a thin plane); or use the Slab dock. A slab thicker than the volume is clamped (the pane says so).</li>
</ul>

<h3>The picked plane</h3>
<ul>
<li>After a pick, <b>P</b> (or the toolbar's Show Picked Plane) shows the plane through the pick,
facing you, as a 2D pane beside the 3D view: window/level, zoom, scrolling along its normal (the
3D slice and the crosshairs follow), oblique orientation letters. P again returns to the 2x2 grid.</li>
<li><b>B</b> (Slab from Pick) widens the picked plane into a slab over everything the pick saw, from
the front to the back of the WYSIWYP interval.</li>
</ul>

<h3>Measurements</h3>
<ul>
<li><b>G</b> (Segment &gt; Grow): a click in the 3D view grows what the pick saw, a click in an MPR pane grows
from that point; <b>D</b> / <b>E</b>: drag in an MPR pane to paint / erase a ball of the brush radius. The Segments
dock lists volume, surface, values and diameter, and grows, shrinks, smooths, keeps the largest island.</li>
<li><b>M</b> (Measure &gt; Ruler, toolbar): each left click places a ruler's end, two make a ruler.
<b>A</b> (Angle): three clicks, the second is the vertex. Press the key again to stop; <b>Escape</b> drops
the points placed so far.</li>
<li>In an MPR pane a point is where you click on the slice; in the 3D view it is a pick along the click's
ray with the Pick menu's method, at the <b>front surface</b> of what is seen (Measure &gt; Measure at Pick
Centre for its centre). Dragging still rotates, zooms and pans.</li>
<li>Every view shows the rulers and angles it contains or crosses, with the length (mm) or angle (degrees).
The <b>Measurements</b> dock lists them: select one to move the crosshairs to it, <b>Delete</b> removes it.</li>
<li>To correct a point: <b>left-drag</b> it in an MPR pane (tool on or off; it moves in that slice).
In the 3D view, <b>Shift+click</b> moves the selected measurement's point nearest to the click to the pick there.</li>
</ul>

<h3>Rendering dock</h3>
<p>Transfer-function preset; the opacity editor over the histogram (drag a point, double-click to add,
right-click to remove); shading; quality (sample distance 2x, 1x or 0.5x the smallest voxel spacing);
composite or maximum-intensity blending. The picker always uses exactly these settings. While a
point is dragged (or presets are scrubbed, or W/L dragged) the 3D view draws coarsely and sharpens
as soon as you pause; a pick always uses the full-quality scene.</p>

<h3>Files</h3>
<ul>
<li>File &gt; Open DICOM Folder (Ctrl+O), drag a folder onto the window, or File &gt; Open Recent.
A folder with several series asks which one. Loading runs in the background (Cancel in the status
bar); if it fails the study already open stays open.</li>
<li>File &gt; Save Screenshot (Ctrl+Shift+S) writes the whole window as PNG.</li>
<li>File &gt; Export Picks (Ctrl+E) writes every pick, ruler and angle as a 3D Slicer markups file (.mrk.json, LPS)
or its picks and rulers as a DICOM SR (.dcm); File &gt; Store Picks to PACS sends that SR to a server;
File &gt; Open Markups (Ctrl+Shift+O) reads one back (points, rulers, angles, curves; LPS or RAS).</li>
<li>File &gt; Export Segment writes the selected segment as a label NRRD, an STL (LPS) or a DICOM SEG;
File &gt; Open Segmentation reads a DICOM SEG of this study (another patient's is refused).</li>
<li>File &gt; Open from PACS queries a PACS and retrieves a series into the local cache (progress and
Cancel); a series already complete there opens without the network.</li>
</ul>

<h3>Conventions</h3>
<p>All positions (status bar, exports, command line) are DICOM patient coordinates <b>LPS</b> in
millimetres: +x towards the patient's left, +y posterior, +z superior. Voxel indices (i, j, k) count
from 0 along the stored columns, rows and slices. Values are stored rescaled values (HU for CT).</p>
)";
}

}  // namespace ui
