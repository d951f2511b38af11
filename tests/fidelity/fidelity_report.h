// The fidelity suite's results as text: the console table and docs/FIDELITY.md's table (Markdown), which
// tools/fidelity/update-docs.sh splices between the markers in docs/FIDELITY.md. Header-only (see
// reference_set.h).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fidelity/image_metrics.h"

namespace salamander::fidelity {

inline constexpr double kPassPsnr = 30.0;  // dB over the model's pixels, for every model (issue 8)

struct ModelResult {
  std::string model;
  ImageMetrics none;        // tone mapping none vs NAME_venice_none.png
  ImageMetrics neutral;     // Khronos PBR Neutral vs NAME_venice_khr_pbr_neutral.png
  ImageMetrics background;  // the background pixels (outside the mask) of the tone-mapping-none image
  ImageMetrics singleScatter;  // tone mapping none without the multi-scatter term (--no-multiscatter)
  double renderSeconds = 0.0;
};

// NaN: not measured (the project models' references have no background).
inline std::string formatDecibels(double psnr) {
  if (std::isnan(psnr)) return "n/a";
  return std::isinf(psnr) ? std::string("inf") : fmt::format("{:.2f}", psnr);
}

inline std::string markdownTable(const std::vector<ModelResult>& results) {
  std::string text =
      "| Model | model pixels | PSNR none (dB) | MAE none | worst 1% none | PSNR PBR Neutral (dB) | MAE PBR Neutral | "
      "worst 1% PBR Neutral | background PSNR (dB) | PSNR without multi-scatter (dB) |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ModelResult& result : results) {
    const bool pass = result.none.psnr >= kPassPsnr && result.neutral.psnr >= kPassPsnr;
    text += fmt::format("| {}{} | {} | {} | {:.4f} | {:.4f} | {} | {:.4f} | {:.4f} | {} | {} |\n", result.model,
                        pass ? "" : " (below the bar)", result.none.pixels, formatDecibels(result.none.psnr),
                        result.none.meanAbsoluteError, result.none.worstPercentError,
                        formatDecibels(result.neutral.psnr), result.neutral.meanAbsoluteError,
                        result.neutral.worstPercentError, formatDecibels(result.background.psnr),
                        formatDecibels(result.singleScatter.psnr));
  }
  return text;
}

inline std::string consoleTable(const std::vector<ModelResult>& results) {
  std::string text = fmt::format("{:<32} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>6}\n", "model",
                                 "pixels", "PSNR", "MAE", "worst1%", "PSNR-N", "MAE-N", "worst1%N", "bgPSNR",
                                 "1-scat", "sec");
  for (const ModelResult& result : results) {
    text += fmt::format("{:<32} {:>7} {:>8} {:>8.4f} {:>8.4f} {:>8} {:>8.4f} {:>8.4f} {:>8} {:>8} {:>6.1f}\n",
                        result.model, result.none.pixels, formatDecibels(result.none.psnr),
                        result.none.meanAbsoluteError, result.none.worstPercentError,
                        formatDecibels(result.neutral.psnr), result.neutral.meanAbsoluteError,
                        result.neutral.worstPercentError, formatDecibels(result.background.psnr),
                        formatDecibels(result.singleScatter.psnr), result.renderSeconds);
  }
  return text;
}

}  // namespace salamander::fidelity
