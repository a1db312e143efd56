# The Qt widgets (ui/) under Xvfb (label gui); each binary's QApplication comes from
# tests/support/gui_app (sightline_test_gui), and without a display its tests skip.

# The load and PACS workers' job runner alone (no window).
sightline_add_test(NAME job_runner_test LABELS unit TIMEOUT 60
  SOURCES job_runner_test.cpp
  LIBS Sightline::ui)

# A closed window's freed heap handed back (ui/freed_heap.h, docs/reliability.md "Soak").
sightline_add_test(NAME freed_heap_test LABELS unit TIMEOUT 60
  SOURCES freed_heap_test.cpp
  LIBS Sightline::ui)

# MPR panes (issue 5): the real widget driven by synthetic events.
sightline_add_test(NAME mpr_view_test LABELS gui TIMEOUT 300
  SOURCES mpr_view_test.cpp mpr_orientation_test.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom_model sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(mpr_view_test)

# Double-oblique MPR and slabs in the panes (issue 14): rotation handles, orthogonality,
# scrolling along each pane's normal, slabs against PlaneReslice and the analytic field.
sightline_add_test(NAME oblique_mpr_test LABELS gui TIMEOUT 300
  SOURCES oblique_mpr_test.cpp mpr_test_support.cpp
  LIBS Sightline::ui sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(oblique_mpr_test)

# The picked plane as a 2D pane and slab from pick (issue 14), in the workstation.
sightline_add_test(NAME picked_plane_test LABELS gui TIMEOUT 300
  SOURCES picked_plane_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(picked_plane_test)

# The workstation (issue 5): click-to-slice and the window's wiring on a generated DICOM
# series; the same tests again at device pixel ratio 2 (HiDPI).
sightline_add_test(NAME workstation_pick_test LABELS gui TIMEOUT 300
  SOURCES workstation_pick_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(workstation_pick_test)
sightline_discover_tests(workstation_pick_test LABELS gui TIMEOUT 300 SUFFIX .hidpi
  FILTER *RequestedDevicePixelRatio*:*ClickPlacesViewAlignedSlice*:*OffCentreClick*
  ENVIRONMENT QT_SCALE_FACTOR=2)

# MPR scrolling speed (figures in docs/performance.md); the smoke test only checks it runs.
add_executable(mpr_bench mpr_bench.cpp)
target_link_libraries(mpr_bench PRIVATE Sightline::ui Qt5::Test benchmark::benchmark)
sightline_warnings(mpr_bench)
sightline_vtk_autoinit(mpr_bench)
add_test(NAME mpr_bench_smoke COMMAND mpr_bench
  --benchmark_filter=BM_StepFrame/256/0 --benchmark_min_time=0.01)
set_tests_properties(mpr_bench_smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)
add_test(NAME mpr_bench_oblique_smoke COMMAND mpr_bench
  --benchmark_filter=BM_RotateFrame/256|BM_SlabStepFrame/256/10 --benchmark_min_time=0.01)
set_tests_properties(mpr_bench_oblique_smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)

# HiDPI: clicks and the cursor report must land where the user pointed at device pixel ratio 2.
sightline_discover_tests(mpr_view_test LABELS gui TIMEOUT 120 SUFFIX .hidpi FILTER *Click*:*Cursor*
  ENVIRONMENT QT_SCALE_FACTOR=2)
sightline_add_test(NAME workstation_load_test LABELS gui TIMEOUT 300
  SOURCES workstation_load_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(workstation_load_test)
# Rulers and angles (issue 14 part 4): DVR and MPR placement against an analytic sphere on an
# oblique grid, the dock, markups export/import and bad files.
sightline_add_test(NAME measure_tool_test LABELS gui TIMEOUT 300
  SOURCES measure_tool_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(measure_tool_test)
sightline_discover_tests(measure_tool_test LABELS gui TIMEOUT 300 SUFFIX .hidpi FILTER *AxialSlice*
  ENVIRONMENT QT_SCALE_FACTOR=2)
# Editing placed rulers and angles: drags in an MPR pane against the pane's own widgetToLps and
# slice plane, 3D re-picks against the analytic sphere, export/import of the edited points.
sightline_add_test(NAME measure_edit_test LABELS gui TIMEOUT 300
  SOURCES measure_edit_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(measure_edit_test)
sightline_discover_tests(measure_edit_test LABELS gui TIMEOUT 300 SUFFIX .hidpi FILTER *RulerEnd*
  ENVIRONMENT QT_SCALE_FACTOR=2)
# The study is the document: nothing of one patient on another, undo/redo of every edit
# (bit-equal states, identical exports), refusals naming both patients, corner annotations.
sightline_add_test(NAME document_test LABELS gui TIMEOUT 300
  SOURCES document_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom Sightline::markups sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(document_test)
# Sessions and crash recovery: a session reopened in a new window (same pixels, same
# document), the real sightline killed with SIGKILL and its autosave offered back, refusals.
sightline_add_test(NAME session_test LABELS gui TIMEOUT 400
  SOURCES session_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(session_test)
add_dependencies(session_test sightline)
# The Series dock: every series of a folder once with a preview, a report marked, a click
# switching series without a rescan (document, preset, W/L kept), a double-click opening the report.
sightline_add_test(NAME series_browser_test LABELS gui TIMEOUT 300
  SOURCES series_browser_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(series_browser_test)
# Transfer-function files in the window (menu/dock code path) and sightline --tf; compares
# picks with picking::pick and sightline-cli pick --tf.
sightline_add_test(NAME workstation_tf_file_test LABELS gui TIMEOUT 600
  SOURCES workstation_tf_file_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_support sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(workstation_tf_file_test)
add_dependencies(workstation_tf_file_test sightline)
# The executable itself: --screenshot/--pick smoke test and error exits.
sightline_add_test(NAME workstation_cli_test LABELS gui TIMEOUT 600
  SOURCES workstation_cli_test.cpp
  LIBS Qt5::Core Qt5::Gui)
add_dependencies(workstation_cli_test sightline)
add_test(NAME sightline_help COMMAND sightline --help)
add_test(NAME sightline_version COMMAND sightline --version)
set_tests_properties(sightline_help PROPERTIES LABELS gui PASS_REGULAR_EXPRESSION "--screenshot FILE")
set_tests_properties(sightline_version PROPERTIES LABELS gui PASS_REGULAR_EXPRESSION "^sightline ${PROJECT_VERSION}")

# MPR panes on real scanner data (the tilted GE head CT); skips without ../shared/data.
sightline_add_test(NAME mpr_data_test LABELS gui data TIMEOUT 120
  SOURCES mpr_data_test.cpp mpr_test_support.cpp
  LIBS Sightline::ui sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(mpr_data_test)
# GUI stress (issue 8): 5,000 seeded random interactions with the workstation under Xvfb.
sightline_add_test(NAME gui_stress_test LABELS gui TIMEOUT 420
  SOURCES gui_stress_test.cpp ../reliability/broken_corpus.cpp ../reliability/dicom_edit.cpp
  LIBS Sightline::ui Sightline::phantom gdcmMSFF sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(gui_stress_test)
# Trace mode, the curve in 3D and MPR, the curved-MPR dock (issue 15); runs sightline-cli trace.
sightline_add_test(NAME trace_gui_test LABELS gui TIMEOUT 300
  SOURCES trace_gui_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_support sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(trace_gui_test)
# Trace and curved-MPR speed (figures in docs/performance.md); the smoke test only checks it runs.
add_executable(trace_bench trace_bench.cpp)
target_link_libraries(trace_bench PRIVATE Sightline::ui Qt5::Test benchmark::benchmark)
sightline_warnings(trace_bench)
sightline_vtk_autoinit(trace_bench)
add_test(NAME trace_bench_smoke COMMAND trace_bench
  --benchmark_filter=BM_TraceStroke|BM_CrossSectionStep --benchmark_min_time=0.01)
set_tests_properties(trace_bench_smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)
# Segment mode (ui/segment): grown from a 3D click within 3 % of the analytic sphere, brush
# paint/erase by the ball's volume, every edit one exact undo step, NRRD/STL/SEG read back,
# another patient's SEG refused, segments in autosave and sessions.
# glibc fills freed memory with 0xa5: a window's teardown that reaches a deleted pane (a grown
# segment's surface removed from a deleted 3D view) crashes here instead of passing unseen.
sightline_add_test(NAME segment_gui_test LABELS gui TIMEOUT 300
  SOURCES segment_gui_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom Sightline::segment_dicom sightline_test_gui Qt5::Test
  ENVIRONMENT MALLOC_PERTURB_=165)
sightline_vtk_autoinit(segment_gui_test)
# Cuts and surfaces (ui/cuts, issue 23): scissors and the crop box's handle driven by mouse
# events, Clip in Front of the Slice, meshes picked through (faint) and picked (strong).
sightline_add_test(NAME cuts_test LABELS gui TIMEOUT 300
  SOURCES cuts_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(cuts_test)
# Interaction at full speed (issue 24): the 3D view's level of detail during TF and W/L edits
# against a fresh still render, and the busy cursor during waits (and after errors).
sightline_add_test(NAME interactive_quality_test LABELS gui TIMEOUT 300
  SOURCES interactive_quality_test.cpp workstation_fixture.cpp mpr_test_support.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(interactive_quality_test)
# The start-up prefetch (issue 24): the window takes what ui/loading/folder_prefetch read at
# process start; the same volume as the normal path, the files opened once (inotify counts),
# Cancel, the same errors, another folder ignoring it, closing while it reads.
sightline_add_test(NAME folder_prefetch_test LABELS gui TIMEOUT 300
  SOURCES folder_prefetch_test.cpp workstation_fixture.cpp
  LIBS Sightline::ui Sightline::phantom sightline_test_gui Qt5::Test)
sightline_vtk_autoinit(folder_prefetch_test)
