// Shader hot reload (R in the window): recompiles the GLSL sources that changed since their SPIR-V was
// written, with the same glslc flags as cmake/Shaders.cmake, into the folder the pipelines load from
// (gpu::shaderDirectory()). A source counts as changed when it, or any file it #includes (followed
// recursively), is newer than its .spv. A failed compile leaves the previous .spv in place and reports
// glslc's messages, so the running renderer is never handed a broken shader.
//
// The sources are found through this file's compile-time path (the checkout the binary was built from);
// a relocated binary without that checkout has nothing to compile and only re-reads the .spv files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace salamander::ui {

struct ShaderCompileReport {
  std::vector<std::string> compiled;  // shader file names that were rebuilt, e.g. "lighting.frag"
  std::vector<std::string> failed;
  std::string messages;               // glslc / spirv-val output of the failures
  [[nodiscard]] bool ok() const { return failed.empty(); }
};

class ShaderCompiler {
 public:
  // src/passes and shaders/ of the checkout this file was compiled in (empty paths when absent).
  static ShaderCompiler forBuildTree();
  ShaderCompiler(std::filesystem::path sourceDirectory, std::filesystem::path includeDirectory,
                 std::filesystem::path outputDirectory);

  // glslc is on PATH and the source folder exists.
  [[nodiscard]] bool available() const;
  [[nodiscard]] const std::filesystem::path& sourceDirectory() const { return sourceDirectory_; }
  // Sources (.vert, .frag, .comp) below the source folder whose .spv is missing or older than the
  // source or one of its includes.
  [[nodiscard]] std::vector<std::filesystem::path> changedSources() const;
  // Compiles changedSources(); each success replaces its .spv atomically (write, validate, rename).
  [[nodiscard]] ShaderCompileReport compileChanged() const;

 private:
  std::filesystem::file_time_type newestInput(const std::filesystem::path& source) const;
  std::filesystem::path sourceDirectory_;
  std::filesystem::path includeDirectory_;
  std::filesystem::path outputDirectory_;
  std::filesystem::path glslc_;
  std::filesystem::path spirvVal_;
};

}  // namespace salamander::ui
