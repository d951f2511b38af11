#include "app/bench_report.h"

#include <fstream>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

namespace salamander::app {

namespace {

using Run = benchmark::BenchmarkReporter::Run;

Run runOf(const std::string& name, std::int64_t familyIndex, std::int64_t frames, double realMs, double cpuMs) {
  Run run;
  run.run_name.function_name = name;
  run.family_index = familyIndex;
  run.per_family_instance_index = 0;
  run.repetition_index = Run::no_repetition_index;
  run.repetitions = 1;
  run.threads = 1;
  run.time_unit = benchmark::kMillisecond;
  run.statistics = nullptr;
  // The reporter divides accumulated time by iterations and scales seconds into time_unit.
  run.iterations = std::max<std::int64_t>(frames, 1);
  run.real_accumulated_time = realMs * 1e-3 * static_cast<double>(run.iterations);
  run.cpu_accumulated_time = cpuMs * 1e-3 * static_cast<double>(run.iterations);
  return run;
}

}  // namespace

std::string benchmarkName(const BenchConfiguration& configuration, const std::string& pass) {
  return fmt::format("salamander/{}/{}x{}/lights:{}/{}/{}", configuration.scene, configuration.width,
                     configuration.height, configuration.lights, configuration.lighting, pass);
}

Status writeGoogleBenchmarkJson(const BenchConfiguration& configuration, const std::vector<BenchEntry>& entries,
                                const std::string& device, const std::string& path) {
  std::ofstream file(path);
  if (!file) return makeError("{}: cannot open for writing", path);
  benchmark::AddCustomContext("salamander_device", device);
  benchmark::JSONReporter reporter;
  reporter.SetOutputStream(&file);
  reporter.SetErrorStream(&file);
  const benchmark::BenchmarkReporter::Context context;
  if (!reporter.ReportContext(context)) return makeError("{}: Google Benchmark's reporter refused the context", path);
  std::int64_t family = 0;
  for (const BenchEntry& entry : entries) {
    const std::string name = benchmarkName(configuration, entry.pass);
    const auto frames = static_cast<std::int64_t>(entry.gpuMs.samples);
    std::vector<Run> runs;
    Run iteration = runOf(name, family, frames, entry.gpuMs.mean, entry.cpuMs > 0.0 ? entry.cpuMs : entry.gpuMs.mean);
    iteration.counters["p95_ms"] = benchmark::Counter(entry.gpuMs.p95);
    iteration.counters["median_ms"] = benchmark::Counter(entry.gpuMs.median);
    runs.push_back(iteration);
    const std::pair<const char*, double> aggregates[] = {{"median", entry.gpuMs.median},
                                                         {"p95", entry.gpuMs.p95},
                                                         {"min", entry.gpuMs.minimum},
                                                         {"max", entry.gpuMs.maximum}};
    for (const auto& [aggregateName, value] : aggregates) {
      Run aggregate = runOf(name, family, frames, value, value);
      aggregate.run_type = Run::RT_Aggregate;
      aggregate.aggregate_name = aggregateName;
      aggregate.aggregate_unit = benchmark::kTime;
      aggregate.repetitions = frames;
      runs.push_back(aggregate);
    }
    reporter.ReportRuns(runs);
    ++family;
  }
  reporter.Finalize();
  file << "\n";
  if (!file) return makeError("{}: write failed", path);
  return success();
}

}  // namespace salamander::app
