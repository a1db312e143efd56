# Picking service tests: numerics, geometry, the paper's cases, hard cases, properties.
sightline_add_test(NAME picking_tests LABELS unit TIMEOUT 300
  SOURCES
    numerics_test.cpp
    intervals_test.cpp
    ray_clip_test.cpp
    camera_test.cpp
    paper_cases_test.cpp
    hard_cases_test.cpp
    scene_effects_test.cpp
    cpu_model_test.cpp  # the CPU ray caster's sampling (issue 24)
    properties_test.cpp
    noise_test.cpp
    rescale_test.cpp
    scissors_planes_test.cpp  # scissors as clip planes for the CPU ray caster (issue 23)
  LIBS Sightline::picking Sightline::phantom_model)

# The trace against analytic centrelines (helix, tortuous vessel, the demo's aorta).
sightline_add_test(NAME trace_tests LABELS unit TIMEOUT 120
  SOURCES trace_test.cpp
  LIBS Sightline::picking Sightline::phantom_model)

# The real executable, end to end on a generated volume (needs sightline-cli built).
sightline_add_test(NAME picking_cli_tests LABELS unit TIMEOUT 120
  SOURCES cli_pick_test.cpp
  LIBS Sightline::phantom_model sightline_test_support)

# Surfaces in the pick (the paper's 4.4): exact crossings, BVH, shells with the volume.
sightline_add_test(NAME picking_surface_tests LABELS unit TIMEOUT 120
  SOURCES surface_test.cpp
  LIBS Sightline::picking Sightline::phantom_model)
