#include "ui/shader_compiler.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "gpu/pipelines.h"

namespace salamander::ui {

namespace {

std::filesystem::path findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/bin");
  std::string folder;
  std::error_code code;
  while (std::getline(folders, folder, ':')) {
    const std::filesystem::path candidate = std::filesystem::path(folder) / program;
    if (!folder.empty() && std::filesystem::is_regular_file(candidate, code)) return candidate;
  }
  return {};
}

// Single quotes for the shell; paths come from the build tree, but spaces must still survive.
std::string quoted(const std::filesystem::path& path) {
  std::string text = "'";
  for (char character : path.string()) text += character == '\'' ? std::string("'\\''") : std::string(1, character);
  return text + "'";
}

// Runs `command` through the shell; returns its exit status and appends its stdout+stderr to `output`.
int run(const std::string& command, std::string& output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    output += "cannot run: " + command + "\n";
    return -1;
  }
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool isShader(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".vert" || extension == ".frag" || extension == ".comp";
}

}  // namespace

ShaderCompiler ShaderCompiler::forBuildTree() {
  // __FILE__ is src/ui/shader_compiler.cpp inside the checkout (CMake passes absolute source paths).
  const std::filesystem::path root = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  std::error_code code;
  if (!root.is_absolute() || !std::filesystem::is_directory(root / "src" / "passes", code)) {
    return ShaderCompiler({}, {}, gpu::shaderDirectory());
  }
  return ShaderCompiler(root / "src" / "passes", root / "shaders", gpu::shaderDirectory());
}

ShaderCompiler::ShaderCompiler(std::filesystem::path sourceDirectory, std::filesystem::path includeDirectory,
                               std::filesystem::path outputDirectory)
    : sourceDirectory_(std::move(sourceDirectory)),
      includeDirectory_(std::move(includeDirectory)),
      outputDirectory_(std::move(outputDirectory)),
      glslc_(findOnPath("glslc")),
      spirvVal_(findOnPath("spirv-val")) {}

bool ShaderCompiler::available() const {
  std::error_code code;
  return !glslc_.empty() && !sourceDirectory_.empty() && std::filesystem::is_directory(sourceDirectory_, code);
}

std::filesystem::file_time_type ShaderCompiler::newestInput(const std::filesystem::path& source) const {
  static const std::regex includeLine(R"(^\s*#\s*include\s*["<]([^">]+)[">])");
  std::error_code code;
  std::filesystem::file_time_type newest = std::filesystem::last_write_time(source, code);
  std::vector<std::filesystem::path> pending{source};
  std::set<std::filesystem::path> visited{source};
  while (!pending.empty()) {
    const std::filesystem::path file = pending.back();
    pending.pop_back();
    std::ifstream stream(file);
    std::string line;
    while (std::getline(stream, line)) {
      std::smatch match;
      if (!std::regex_search(line, match, includeLine)) continue;
      // The same search order as glslc: the including file's folder, then -I.
      for (const std::filesystem::path& folder : {file.parent_path(), includeDirectory_}) {
        const std::filesystem::path candidate = (folder / match[1].str()).lexically_normal();
        if (!std::filesystem::is_regular_file(candidate, code)) continue;
        if (visited.insert(candidate).second) {
          newest = std::max(newest, std::filesystem::last_write_time(candidate, code));
          pending.push_back(candidate);
        }
        break;
      }
    }
  }
  return newest;
}

std::vector<std::filesystem::path> ShaderCompiler::changedSources() const {
  std::vector<std::filesystem::path> changed;
  if (!available()) return changed;
  std::error_code code;
  for (auto it = std::filesystem::recursive_directory_iterator(sourceDirectory_, code);
       !code && it != std::filesystem::recursive_directory_iterator(); it.increment(code)) {
    if (!it->is_regular_file() || !isShader(it->path())) continue;
    const std::filesystem::path output = outputDirectory_ / (it->path().filename().string() + ".spv");
    std::error_code missing;
    const auto built = std::filesystem::last_write_time(output, missing);
    if (missing || newestInput(it->path()) > built) changed.push_back(it->path());
  }
  std::sort(changed.begin(), changed.end());
  return changed;
}

ShaderCompileReport ShaderCompiler::compileChanged() const {
  ShaderCompileReport report;
  std::error_code code;
  std::filesystem::create_directories(outputDirectory_, code);
  for (const std::filesystem::path& source : changedSources()) {
    const std::string name = source.filename().string();
    const std::filesystem::path output = outputDirectory_ / (name + ".spv");
    const std::filesystem::path temporary = outputDirectory_ / (name + ".spv.reload");
    std::string messages;
    // The flags of cmake/Shaders.cmake, so a reloaded shader is the one the build would have made.
    int status = run(quoted(glslc_) + " --target-env=vulkan1.2 -O -g -I " + quoted(includeDirectory_) + " -o " +
                         quoted(temporary) + " " + quoted(source),
                     messages);
    if (status == 0 && !spirvVal_.empty()) {
      status = run(quoted(spirvVal_) + " --target-env vulkan1.2 --scalar-block-layout " + quoted(temporary), messages);
    }
    if (status == 0) {
      std::filesystem::rename(temporary, output, code);
      if (code) {
        status = -1;
        messages += "cannot replace " + output.string() + ": " + code.message() + "\n";
      }
    }
    if (status == 0) {
      report.compiled.push_back(name);
    } else {
      std::filesystem::remove(temporary, code);
      report.failed.push_back(name);
      report.messages += messages.empty() ? name + ": compilation failed\n" : messages;
    }
  }
  return report;
}

}  // namespace salamander::ui
