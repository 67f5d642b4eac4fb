// The options that analyze and compare share: rate, input type, taus, statistics, confidence, spectrum,
// output format and figures.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "series_analysis.h"

namespace magav::cli {

struct AnalysisOptionText {
  std::optional<double> rate_hz;  // none: 1000 Hz for text, the recorded rate for a recording
  std::string input = "freq";
  std::string taus = "octave";
  std::string stats = "adev,oadev";
  double confidence = 0.683;
  bool no_psd = false;
  uint64_t psd_segment = 0;
  double psd_overlap = 0.5;
  std::string psd_window = "hann";
  std::string format = "table";
  std::string plot;
  std::string psd_plot;
  unsigned threads = 0;  // 0: analysis::DefaultSuiteThreads()
};

void AddAnalysisOptions(CLI::App& sub, AnalysisOptionText& options);

// The checked options, or nullopt + *error (one line).
std::optional<SeriesAnalysisOptions> ResolveAnalysisOptions(const AnalysisOptionText& text, std::string* error);

}  // namespace magav::cli
