# unit_tests: CPU only (no Vulkan device): allocator bookkeeping, render-graph barriers, loaders, math.
# gpu_tests: real renders on lavapipe through the real pipeline, validation layers on, pixel checks.
include(GoogleTest)

# Where ../shared lives as CI lays it out (a sibling of the checkout). Tests that need it skip when absent.
get_filename_component(SALAMANDER_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(unit_tests ${UNIT_TEST_SOURCES} support/test_paths.cpp support/test_images.cpp)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# salamander_render for the CPU-only camera, culling and cascade-fitting math (tests/unit/{camera,culling,cascades}_test).
# meshoptimizer: its encoders make the EXT_meshopt_compression test files (tests/unit/gltf_meshopt_test.cpp);
# libspng, TurboJPEG, libwebp and zlib the decoders' inputs (support/test_images.h).
find_package(ZLIB REQUIRED)
target_link_libraries(unit_tests PRIVATE salamander_scene salamander_gpu salamander_render meshoptimizer::meshoptimizer
  GTest::gtest_main PkgConfig::SPNG PkgConfig::TURBOJPEG PkgConfig::WEBP ZLIB::ZLIB)
target_compile_definitions(unit_tests PRIVATE SALAMANDER_SHARED_DIR="${SALAMANDER_SHARED_DIR}"
  SALAMANDER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SALAMANDER_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
# Each build folder's tests write their scratch files under its own test-tmp/ (gtest's TempDir() reads
# TEST_TMPDIR), so two checkouts testing at once on one machine never share a file in /tmp.
set(SALAMANDER_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp/)
file(MAKE_DIRECTORY ${SALAMANDER_TEST_TMPDIR})
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
  ENVIRONMENT "TEST_TMPDIR=${SALAMANDER_TEST_TMPDIR}")

# lavapipe, always: tests must not depend on whatever other ICD a machine has.
file(GLOB LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.*.json)
set(GPU_TEST_ENVIRONMENT "VK_DRIVER_FILES=${LAVAPIPE_ICD}" "LP_NUM_THREADS=2" "TEST_TMPDIR=${SALAMANDER_TEST_TMPDIR}")

file(GLOB GPU_TEST_SOURCES CONFIGURE_DEPENDS gpu/*.cpp)
if(GPU_TEST_SOURCES)
  add_executable(gpu_tests ${GPU_TEST_SOURCES} support/test_paths.cpp support/gpu_test_support.cpp
    support/render_helpers.cpp support/image_metrics.cpp)
  target_include_directories(gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gpu_tests PRIVATE salamander_render GTest::gtest_main PkgConfig::SPNG)
  target_compile_definitions(gpu_tests PRIVATE SALAMANDER_SHARED_DIR="${SALAMANDER_SHARED_DIR}"
    SALAMANDER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SALAMANDER_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  # Note: gtest_discover_tests applies only the first item of this list (VK_DRIVER_FILES) to the discovered
  # tests; the profile, window and capture tests below get all of it.
  # The Sample Viewer comparisons (Fidelity/*: still, material and animation references) share one environment
  # baked with the viewer's filtering (fidelity_test.cpp's suite, ~3 s on lavapipe): they run as one ctest
  # test, one process, so the bake is paid once instead of once per case; every other case is its own test.
  gtest_discover_tests(gpu_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-Fidelity/*"
    PROPERTIES LABELS gpu ENVIRONMENT "${GPU_TEST_ENVIRONMENT}")
  add_test(NAME fidelity_against_the_sample_viewer COMMAND gpu_tests --gtest_filter=Fidelity/*)
  set_tests_properties(fidelity_against_the_sample_viewer PROPERTIES LABELS "gpu;fidelity" TIMEOUT 900
    ENVIRONMENT "${GPU_TEST_ENVIRONMENT}")
  # The device profiles of src/gpu/device_features.h on this driver: Vulkan 1.2 + extensions, and that
  # without buffer device address (what RenderDoc presents on lavapipe). Pixel tests against the stored
  # references, the physics tests and synchronization validation, each profile in its own process.
  set(PROFILE_TESTS "ReferenceImagesTest.*:LightingPhysics*:SynchronizationValidationTest.DefaultScene*:FurnaceTest.*:GBufferPathsTest.DefaultScene:GBufferPathsTest.AlphaBlendModeTest:NegativeScaleTest.SuppliedTangents*:AntiAliasingTemporalSynchronizationTest.*")
  foreach(profile vulkan12 vulkan12-no-bda)
    add_test(NAME gpu_profile_${profile} COMMAND gpu_tests --gtest_filter=${PROFILE_TESTS})
    set_tests_properties(gpu_profile_${profile} PROPERTIES LABELS "gpu;profile"
      ENVIRONMENT "${GPU_TEST_ENVIRONMENT};SALAMANDER_DEVICE_PROFILE=${profile}")
  endforeach()
endif()

# --- Window mode and RenderDoc capture (issue "The application a graphics programmer uses") ---
# window_under_xvfb: the Window* GPU tests on a private X server (tests/capture/run_under_xvfb.py runs
# xvfb-run -a; skipped with a message when xvfb-run is missing). renderdoc_capture: renderdoccmd captures
# a headless run of the real binary and the .rdc is checked with python3-renderdoc (skipped when either
# is missing). Both use the system interpreter, where Debian installs the renderdoc module.
find_program(SALAMANDER_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SALAMANDER_SYSTEM_PYTHON)
  find_program(SALAMANDER_SYSTEM_PYTHON python3)
endif()
if(SALAMANDER_SYSTEM_PYTHON AND TARGET gpu_tests)
  add_test(NAME window_under_xvfb
    COMMAND ${SALAMANDER_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/capture/run_under_xvfb.py
            $<TARGET_FILE:gpu_tests> --gtest_filter=Window*)
  set_tests_properties(window_under_xvfb PROPERTIES LABELS "gpu;window" SKIP_RETURN_CODE 77 TIMEOUT 900
    ENVIRONMENT "${GPU_TEST_ENVIRONMENT}")
  add_test(NAME renderdoc_capture
    COMMAND ${SALAMANDER_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/capture/check_capture.py
            $<TARGET_FILE:salamander> $<TARGET_FILE:gpu_tests> ${CMAKE_BINARY_DIR}/test-output/renderdoc)
  set_tests_properties(renderdoc_capture PROPERTIES LABELS "gpu;capture" SKIP_RETURN_CODE 77 TIMEOUT 900
    ENVIRONMENT "${GPU_TEST_ENVIRONMENT}")
endif()
