#include "magav/io/text_series_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <iterator>
#include <limits>
#include <string_view>

#include <fmt/format.h>

#include "magav/io/mapped_file.h"
#include "text_line.h"

namespace magav::io {
namespace {

constexpr int64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000};
constexpr int64_t kFixedPointLimit = int64_t{1} << 62;

// Builds a TextSeries line by line. The fixed-point counts are kept at the largest number of decimals seen so
// far; a value with more decimals rescales the earlier ones (at most kMaxFixedPointDecimals times in all).
class TextSeriesBuilder {
 public:
  explicit TextSeriesBuilder(std::string name) : name_(std::move(name)) {}

  // At most one reading per line: reserving that much avoids regrowing (and re-touching) the vectors.
  void Reserve(size_t lines) {
    series_.values.reserve(lines);
    series_.counts.reserve(lines);
  }

  bool Line(std::string_view line, std::string* error) {
    ++series_.lines;
    detail::ParsedLine parsed;
    if (!detail::ParseTextLine(line, name_, series_.lines, &parsed, error)) return false;
    switch (parsed.kind) {
      case detail::ParsedLine::Kind::kComment: return true;
      case detail::ParsedLine::Kind::kBlank:
        if (!series_.values.empty()) ++pending_blank_;
        return true;
      case detail::ParsedLine::Kind::kMissing:
        AddMissing(pending_blank_ + 1);
        pending_blank_ = 0;
        return true;
      case detail::ParsedLine::Kind::kValue: break;
    }
    AddMissing(pending_blank_);
    pending_blank_ = 0;
    series_.values.push_back(parsed.value);
    if (fixed_) AddCount(parsed);
    return true;
  }

  std::optional<TextSeries> Finish(std::string* error) {
    if (series_.present() == 0) {
      *error = fmt::format("{}: no readings (empty, or only comments)", name_);
      return std::nullopt;
    }
    series_.fixed_point = fixed_;
    series_.decimals = fixed_ ? decimals_ : 0;
    if (!fixed_) series_.counts = {};
    return std::move(series_);
  }

 private:
  void AddMissing(uint64_t count) {
    if (count == 0) return;
    series_.values.insert(series_.values.end(), count, std::numeric_limits<double>::quiet_NaN());
    if (fixed_) series_.counts.insert(series_.counts.end(), count, kMissingCount);
    series_.missing += count;
  }

  void AddCount(const detail::ParsedLine& parsed) {
    if (!parsed.fixed_point) {
      fixed_ = false;
      return;
    }
    if (parsed.decimals > decimals_) {  // bring the earlier counts to the new number of decimals
      const int64_t scale = kPow10[parsed.decimals - decimals_];
      for (int64_t& count : series_.counts) {
        if (count != kMissingCount && !Scale(count, scale, &count)) {
          fixed_ = false;
          return;
        }
      }
      decimals_ = parsed.decimals;
    }
    int64_t count = 0;
    if (!Scale(parsed.mantissa, kPow10[decimals_ - parsed.decimals], &count)) {
      fixed_ = false;
      return;
    }
    series_.counts.push_back(count);
  }

  // value * scale if it stays within +-2^62 (the exact form's range).
  static bool Scale(int64_t value, int64_t scale, int64_t* out) {
    return !__builtin_mul_overflow(value, scale, out) && *out <= kFixedPointLimit && *out >= -kFixedPointLimit;
  }

  std::string name_;
  TextSeries series_;
  bool fixed_ = true;
  int decimals_ = 0;
  uint64_t pending_blank_ = 0;  // blank lines since the last reading: gaps once another reading follows
};

std::optional<TextSeries> ParseText(std::string_view text, const std::string& name, std::string* error) {
  TextSeriesBuilder builder(name);
  builder.Reserve(static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  if (!detail::ForEachLine(text, [&](std::string_view line) { return builder.Line(line, error); })) {
    return std::nullopt;
  }
  return builder.Finish(error);
}

}  // namespace

std::optional<TextSeries> ReadTextSeries(std::istream& in, const std::string& name, std::string* error) {
  // A stream (standard input) cannot be mapped: read it whole, then parse like a mapped file.
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    *error = fmt::format("{}: read error: {}", name, std::strerror(errno));
    return std::nullopt;
  }
  return ParseText(text, name, error);
}

std::optional<TextSeries> ReadTextSeries(const std::string& path, std::string* error) {
  if (path == "-") return ReadTextSeries(std::cin, "<stdin>", error);
  auto file = MappedFile::Open(path, error);
  if (!file) return std::nullopt;
  const auto bytes = file->bytes();
  return ParseText(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path, error);
}

}  // namespace magav::io
