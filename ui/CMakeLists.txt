# The transfer-function file: Qt Core only (its guarded read is markups/json_file), so
# sightline-cli links it in a build without the GUI.
sightline_library(NAME tf_file SOURCES rendering/tf_file.cpp)
target_link_libraries(sightline_tf_file PUBLIC Sightline::picking Qt5::Core PRIVATE Sightline::markups)
# The workers' job runner and the PACS worker with its cache: Qt Core only, so the GUI's
# retrieve and cancel path is built (and stress-tested, tests/pacs/pacs_cancel_stress_test)
# without widgets, in the ThreadSanitizer build too.
sightline_library(NAME workers SOURCES
  loading/job_runner.cpp       # one job at a time on a QThread (load_worker, pacs_worker)
  pacs/pacs_worker.cpp      # PACS jobs on a worker thread
  pacs/pacs_cache.cpp)      # the local cache of retrieved series
set_target_properties(sightline_workers PROPERTIES AUTOMOC ON)
target_link_libraries(sightline_workers PUBLIC Sightline::pacs Qt5::Core)
if(NOT SIGHTLINE_GUI)
  return()
endif()

# The Qt widgets on top of render/: panes, docks and the main window that wires them.
set(CMAKE_AUTOMOC ON)
sightline_library(NAME ui SOURCES
  # the window that wires the features below
  main_window.cpp
  main_window_session.cpp           # sessions and crash recovery: the views into a session and back
  freed_heap.cpp                    # a closed window's freed heap handed back to the system
  help_text.cpp
  # the study as the document
  document/study_document.cpp       # the open study as the reader's document: state, undoable steps
  document/document_state.cpp
  document/document_library.cpp     # one document per study, the Edit menu's undo and redo
  document/identity_text.cpp        # whose study: title bar and corner annotations
  document/session_file.cpp         # sessions and autosaves as JSON
  document/autosave.cpp             # crash recovery: every change written per study
  document/report_import.cpp        # measurement reports (SR) into the document
  # the Series dock
  series/series_browser.cpp         # the Series dock: every series of the folder, one click to switch
  series/series_kind.cpp            # volume, scout, report, segmentation: what a series row is
  # loading a folder or the demo
  loading/recent_folders.cpp
  loading/load_worker.cpp
  loading/folder_listing.cpp        # a folder's listing and the series that opens unasked
  loading/folder_prefetch.cpp       # the command line's folder read from process start
  loading/open_series.cpp
  loading/demo_volume.cpp
  # the 3D view and the MPR panes
  views/pane_grab.cpp               # the point an MPR pane shows under the cursor (measure_editing, curve_editor)
  views/mpr_view.cpp
  views/oblique_mpr.cpp             # double-oblique MPR: rotation handles, the planes in the 3D view
  views/picked_plane.cpp            # the picked plane as a 2D pane, slab from pick
  views/dvr_view.cpp
  # click-to-slice
  pick/click_to_slice.cpp
  pick/pick_method_choice.cpp
  pick/pick_report.cpp
  # transfer function, window/level, slabs
  rendering/rendering_panel.cpp
  rendering/window_level_dialog.cpp # typing exact W/L values
  rendering/tf_editor.cpp
  rendering/slab_panel.cpp          # the Slab dock
  # rulers, angles, profiles, reports
  measure/measure_tool.cpp
  measure/measure_editing.cpp       # dragging and re-picking placed rulers' and angles' points
  measure/measurements_dock.cpp
  measure/profile_plot.cpp
  measure/sr_export.cpp             # picks as a DICOM SR
  # vessel tracing and curved MPR
  trace/trace_tool.cpp              # trace mode in the 3D view
  trace/curve_editor.cpp            # the curve in 3D and MPR, control-point drags, curve files
  trace/cpr_view.cpp                # the curved-MPR and cross-section dock
  # segments
  segment/segment_state.cpp         # segments in the document: shared, cropped masks
  segment/segment_json.cpp          # segments in sessions and autosave (run-length coded)
  segment/segment_overlay.cpp       # their cut in the MPR panes, their surface in 3D
  segment/segment_tool.cpp          # segment mode: grow from the pick, brush, edits, files
  segment/segment_job.cpp           # a grow or edit with its surface and quantities, on the worker
  segment/segments_dock.cpp         # the Segments dock
  segment/seg_identity.cpp          # whose a DICOM SEG is, before it is opened
  # cuts and surfaces
  cuts/cuts_state.cpp               # crop box, clip plane, scissors and surfaces in the document
  cuts/cuts_json.cpp                # ... in sessions
  cuts/cut_tools.cpp                # ... in the 3D view and the Cuts dock
  cuts/crop_box_panes.cpp           # the crop box drawn and dragged in the MPR panes
  # the PACS
  pacs/pacs_dialog.cpp              # File > Open from PACS: query, study/series tables, retrieve
  pacs/pacs_store.cpp               # File > Store Picks / Store Segment to PACS
  pacs/study_objects.cpp            # a PACS study's reports and segmentations, opened with their series
  pacs/servers_editor.cpp)          # the servers file in the GUI
target_link_libraries(sightline_ui PUBLIC Sightline::render Sightline::meshio Sightline::tf_file Sightline::markups Sightline::reformat Sightline::phantom
  Sightline::pacs Sightline::workers Sightline::segment Sightline::segment_dicom Qt5::Widgets VTK::GUISupportQt
  PRIVATE DCMTK::dcmdata)
sightline_vtk_autoinit(sightline_ui)
