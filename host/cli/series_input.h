// The input side of `magav analyze` / `magav compare`: which reader (--input-format), the sample rate, and the
// bounded-memory path of `magav analyze --stream` (chunks of the file straight into the exact online
// accumulator; adev, oadev, mdev and tdev only).
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "magav/io/series.h"
#include "magav/report/analysis_report.h"

namespace magav::cli {

struct SeriesAnalysisOptions;

// Reads PATH as FORMAT (io::ReadSeries). *rate_hz = the given rate, else the recording's own, else 1000 Hz.
std::optional<io::Series> ReadSeries(const std::string& path, std::optional<double> given_rate, double* rate_hz,
                                     std::string* error, io::InputFormat format = io::InputFormat::kAuto);

// Adds --input-format (auto, text, f64, f32, i32, native) to a subcommand.
void AddInputFormatOption(CLI::App& sub, std::string& format);

// The checked --input-format; nullopt + *error.
std::optional<io::InputFormat> ResolveInputFormat(const std::string& text, std::string* error);

// Values per chunk of the --stream path (64 Ki: 512 KiB of doubles).
inline constexpr size_t kStreamChunk = 65536;

// `magav analyze --stream`: reads PATH chunk by chunk into OnlineAllan (overlapping terms decimated above
// OnlineAllan::kSuggestedFullOverlapLimit), so the memory does not grow with the file. Values become integer
// counts: the input's own integers (i32: 1; native: 1 pT), else the decimal LSB 10^-d when every value of the
// first chunk has at most d <= 6 decimals (text as `magav sim` writes it: exact), else a power-of-two LSB 2^-24
// of the first chunk's spread (quantisation noise ~1e-8 of the data's spread: far below any resolution).
// Statistics other than adev, oadev, mdev and tdev, --input phase and --taus all are errors.
std::optional<report::AnalysisReport> AnalyzeStream(const std::string& path, io::InputFormat format,
                                                    std::optional<double> given_rate, const std::string& source,
                                                    const SeriesAnalysisOptions& options, std::string* error);

}  // namespace magav::cli
