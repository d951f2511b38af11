# libFuzzer targets for the loaders (issue 7). Added by the top level when SALAMANDER_FUZZ is ON, which needs
# clang and SALAMANDER_SANITIZE (the loaders are then built with ASan+UBSan and coverage instrumentation).
# `make test` builds them in build-asan/ and ctest runs each for a bounded time (label "fuzz", see
# scripts/fuzz.sh); the committed inputs of tests/fuzz/corpus and tests/fuzz/regressions are also replayed by
# the normal unit test FuzzRegressions.* (tests/unit/bad_input_corpus_test.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SALAMANDER_FUZZ needs clang: configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT SALAMANDER_SANITIZE)
  message(FATAL_ERROR "SALAMANDER_FUZZ needs SALAMANDER_SANITIZE=ON: a fuzzer without ASan misses most bugs")
endif()

# Seconds each target runs under ctest; CI's total (3 targets) stays within 3 minutes.
set(SALAMANDER_FUZZ_SECONDS 40 CACHE STRING "seconds each fuzz target runs under ctest")

foreach(target gltf image hdr)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_${target} PRIVATE salamander_scene)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${target}
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --fuzzer $<TARGET_FILE:fuzz_${target}>
                   --seconds ${SALAMANDER_FUZZ_SECONDS} --work ${CMAKE_BINARY_DIR}/fuzz-work ${target})
  # libFuzzer's own limits end a run well before this; the margin covers loading the seed corpus.
  math(EXPR fuzz_timeout "${SALAMANDER_FUZZ_SECONDS} + 60")
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
endforeach()
