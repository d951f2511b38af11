# libFuzzer targets for the loaders (issue 7). Added by the top level when SALAMANDER_FUZZ is ON, which needs
# clang and SALAMANDER_SANITIZE (the loaders are then built with ASan+UBSan and coverage instrumentation).
# `make test` builds them in build-asan/ and ctest runs each for a fixed number of executions from a fixed
# seed (label "fuzz", see scripts/fuzz.sh), so that every machine runs the same inputs and gives the same
# verdict, busy or idle; time-bounded exploration from random seeds is scripts/fuzz.sh's own mode. The
# committed inputs of tests/fuzz/corpus and tests/fuzz/regressions are also replayed by
# the normal unit test FuzzRegressions.* (tests/unit/bad_input_corpus_test.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SALAMANDER_FUZZ needs clang: configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT SALAMANDER_SANITIZE)
  message(FATAL_ERROR "SALAMANDER_FUZZ needs SALAMANDER_SANITIZE=ON: a fuzzer without ASan misses most bugs")
endif()

# Executions of each target under ctest, from seed 1 (after the corpus itself). Chosen so that the three
# together take about two minutes on the 2-core CI machine (measured there: see docs/PERF.md, "Fuzzing");
# a slower machine takes longer but runs exactly the same inputs.
set(SALAMANDER_FUZZ_RUNS_GLTF 20000 CACHE STRING "libFuzzer executions of fuzz_gltf under ctest")
set(SALAMANDER_FUZZ_RUNS_IMAGE 6500 CACHE STRING "libFuzzer executions of fuzz_image under ctest")
set(SALAMANDER_FUZZ_RUNS_HDR 240000 CACHE STRING "libFuzzer executions of fuzz_hdr under ctest")

foreach(target gltf image hdr)
  string(TOUPPER ${target} upper)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_${target} PRIVATE salamander_scene)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${target}
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh --fuzzer $<TARGET_FILE:fuzz_${target}>
                   --runs ${SALAMANDER_FUZZ_RUNS_${upper}} --seed 1 --work ${CMAKE_BINARY_DIR}/fuzz-work ${target})
  # Not a budget (the run count is): only a guard against a hang that libFuzzer's own -timeout misses.
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 1200)
endforeach()
