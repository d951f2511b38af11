# unit_tests: CPU only (no Vulkan device): allocator bookkeeping, render-graph barriers, loaders, math.
# gpu_tests: real renders on lavapipe through the real pipeline, validation layers on, pixel checks.
include(GoogleTest)

# Where ../shared lives as CI lays it out (a sibling of the checkout). Tests that need it skip when absent.
get_filename_component(SALAMANDER_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)

file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(unit_tests ${UNIT_TEST_SOURCES} support/test_paths.cpp)
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(unit_tests PRIVATE salamander_scene salamander_gpu GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE SALAMANDER_SHARED_DIR="${SALAMANDER_SHARED_DIR}"
  SALAMANDER_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# lavapipe, always: tests must not depend on whatever other ICD a machine has.
file(GLOB LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.*.json)
set(GPU_TEST_ENVIRONMENT "VK_DRIVER_FILES=${LAVAPIPE_ICD}" "LP_NUM_THREADS=2")

file(GLOB GPU_TEST_SOURCES CONFIGURE_DEPENDS gpu/*.cpp)
if(GPU_TEST_SOURCES)
  add_executable(gpu_tests ${GPU_TEST_SOURCES} support/test_paths.cpp support/gpu_test_support.cpp
    support/render_helpers.cpp)
  target_include_directories(gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gpu_tests PRIVATE salamander_render GTest::gtest_main)
  target_compile_definitions(gpu_tests PRIVATE SALAMANDER_SHARED_DIR="${SALAMANDER_SHARED_DIR}"
    SALAMANDER_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  gtest_discover_tests(gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu ENVIRONMENT "${GPU_TEST_ENVIRONMENT}")
endif()
