# Salamander: a deferred PBR renderer on Vulkan 1.3. Targets follow the data flow and the layering:
# core <- scene (no Vulkan) ; core <- gpu <- frame ; gpu+scene <- render (upload, passes, renderer, output) <- app.
cmake_minimum_required(VERSION 3.25)
project(salamander LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SALAMANDER_WERROR "Treat warnings as errors" OFF)
option(SALAMANDER_SANITIZE "Build the CPU-only libraries and unit tests with ASan+UBSan" OFF)
# --- reliability (issue 7): libFuzzer targets, see tests/fuzz/CMakeLists.txt and scripts/fuzz.sh.
option(SALAMANDER_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang and SALAMANDER_SANITIZE)" OFF)

find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression (libmeshoptimizer-dev's CMake config)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
# glTF textures: PNG through libspng, JPEG through libjpeg-turbo's TurboJPEG API (scene/image_decoding.h).
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_program(GLSLC glslc REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

add_library(salamander_warnings INTERFACE)
target_compile_options(salamander_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
  -Wno-missing-field-initializers  # designated initializers zero the rest on purpose
  # GCC 12's -Wrestrict / -Wstringop-overflow report false positives inside libstdc++'s std::string and
  # std::vector at -O2 (GCC bugs 105329, 106199); they are off for GCC only.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow>
  $<$<BOOL:${SALAMANDER_WERROR}>:-Werror>)

add_library(salamander_sanitize INTERFACE)
if(SALAMANDER_SANITIZE)
  target_compile_options(salamander_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(salamander_sanitize INTERFACE -fsanitize=address,undefined)
endif()

include(cmake/Shaders.cmake)

# --- core: logging, checks, Result<T>, files. Owns no Vulkan objects.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(salamander_core STATIC ${CORE_SOURCES})
target_include_directories(salamander_core PUBLIC src shaders)
target_compile_definitions(salamander_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(salamander_core PUBLIC spdlog::spdlog salamander_warnings salamander_sanitize)

# --- scene (1 LOAD): glTF, HDR, default scene -> CpuScene. Must never include Vulkan.
file(GLOB_RECURSE SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp)
add_library(salamander_scene STATIC ${SCENE_SOURCES})
target_compile_definitions(salamander_scene PRIVATE TINYGLTF_ENABLE_DRACO)
target_link_libraries(salamander_scene PUBLIC salamander_core PRIVATE draco::draco meshoptimizer::meshoptimizer
  PkgConfig::WEBP PkgConfig::SPNG PkgConfig::TURBOJPEG)

# --- gpu + frame: device, allocator, RAII resources, uploads; the pass layer (render graph).
file(GLOB_RECURSE GPU_SOURCES CONFIGURE_DEPENDS src/gpu/*.cpp src/frame/*.cpp)
add_library(salamander_gpu STATIC ${GPU_SOURCES})
target_link_libraries(salamander_gpu PUBLIC salamander_core Vulkan::Vulkan)
target_compile_definitions(salamander_gpu PRIVATE SALAMANDER_SHADER_DIR="${CMAKE_BINARY_DIR}/shaders")

# --- render (2 UPLOAD, 3 FRAME, 4 OUTPUT): upload, passes, renderer, output, stats, ui.
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS src/upload/*.cpp src/passes/*.cpp src/renderer/*.cpp
  src/output/*.cpp src/stats/*.cpp src/ui/*.cpp)
add_library(salamander_render STATIC ${RENDER_SOURCES}
  ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_vulkan.cpp)
set_source_files_properties(${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_vulkan.cpp
  PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(salamander_render PUBLIC /usr/include/imgui /usr/include/imgui/backends /usr/include/stb)
target_link_libraries(salamander_render PUBLIC salamander_gpu salamander_scene glfw imgui)

salamander_add_shaders(salamander_shaders ${CMAKE_SOURCE_DIR}/src/passes ${CMAKE_BINARY_DIR}/shaders)
add_dependencies(salamander_render salamander_shaders)

# --- app: CLI -> load -> upload -> frame loop -> present or readback.
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(salamander ${APP_SOURCES})
target_include_directories(salamander PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(salamander PRIVATE salamander_render CLI11::CLI11 benchmark::benchmark)

enable_testing()
add_subdirectory(tests)

# --- reliability (issue 7): the loaders get libFuzzer's coverage instrumentation (the fuzz targets link them).
if(SALAMANDER_FUZZ)
  target_compile_options(salamander_core PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(salamander_scene PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(tests/fuzz)
endif()
