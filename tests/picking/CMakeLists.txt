# Picking service tests: numerics, geometry, the paper's cases, hard cases, properties.
sightline_add_test(NAME picking_tests LABELS unit TIMEOUT 300
  SOURCES
    test_numerics.cpp
    test_intervals.cpp
    test_ray_clip.cpp
    test_camera.cpp
    test_paper_cases.cpp
    test_hard_cases.cpp
    test_scene_effects.cpp
    test_properties.cpp
    test_noise.cpp
  LIBS Sightline::picking Sightline::phantom_model)

# The real executable, end to end on a generated volume (needs sightline-cli built).
sightline_add_test(NAME picking_cli_tests LABELS unit TIMEOUT 120
  SOURCES test_cli_pick.cpp
  LIBS Sightline::phantom_model sightline_test_support)
