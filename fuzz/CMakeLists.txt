# libFuzzer targets over the bytes-to-volume path (issue 8) and the PACS answers (issue 16); built only with
# -DSIGHTLINE_FUZZ=ON and clang. The top level instruments every target of such a build
# (fuzzer-no-link + ASan + UBSan), so io/ is covered, not only these harnesses.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SIGHTLINE_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

foreach(harness fuzz_dicom_file fuzz_dicom_series)
  add_executable(${harness} ${harness}.cpp fuzz_input.cpp fuzz_scan_and_load.cpp)
  target_link_libraries(${harness} PRIVATE Sightline::io_dicom)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  sightline_warnings(${harness})
endforeach()

# Untrusted server answers (pacs/): HTTP response framing, WADO-RS multipart bodies and QIDO-RS JSON.
foreach(harness fuzz_http_response fuzz_multipart fuzz_qido_json)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE Sightline::pacs_formats)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  sightline_warnings(${harness})
endforeach()

# Seeds come from the phantom generator at run time: fuzz_seed_corpus OUTDIR.
add_executable(fuzz_seed_corpus fuzz_seed_corpus.cpp fuzz_input.cpp)
target_link_libraries(fuzz_seed_corpus PRIVATE Sightline::phantom)
sightline_warnings(fuzz_seed_corpus)
