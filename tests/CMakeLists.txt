# Test groups (ctest -L LABEL): unit, data (needs ../shared/data), gui (Xvfb), bench-smoke.
add_subdirectory(cli)
