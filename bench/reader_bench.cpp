// Throughput of each reader (text, f64, f32, i32) on a generated file of 1e7 readings: the whole-file reader
// (io::ReadSeries: f64 viewed in place through mmap) and the chunked stream (io::OpenSeriesStream, 64 Ki values
// per Read). The files are written to /tmp on first use and removed when the program ends. The native recording
// is left out here (its reading is the replay through the device decoder: see simulated_device_bench).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "magav/io/series.h"

namespace {

using magav::io::InputFormat;

constexpr size_t kReadings = 10'000'000;

// The generated files, removed at exit.
class BenchFiles {
 public:
  ~BenchFiles() {
    for (const auto& [format, path] : paths_) std::remove(path.c_str());
  }
  const std::string& Get(InputFormat format) {
    auto it = paths_.find(format);
    if (it != paths_.end()) return it->second;
    const std::string path = "/tmp/magav-bench-" + std::to_string(::getpid()) + "." + magav::io::Name(format);
    Write(path, format);
    return paths_.emplace(format, path).first->second;
  }

 private:
  static void Write(const std::string& path, InputFormat format) {
    std::ofstream out(path, std::ios::binary);
    std::string buffer;
    uint64_t x = 12345;
    char text[32];
    for (size_t i = 0; i < kReadings; ++i) {
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;
      const int64_t pt = 48'000'000 + static_cast<int64_t>((x >> 44) & 0xFFFFF) - 524288;  // as `magav sim`
      if (format == InputFormat::kText) {
        const int n = std::snprintf(text, sizeof text, "%lld.%03lld\n", static_cast<long long>(pt / 1000),
                                    static_cast<long long>(pt % 1000));
        buffer.append(text, static_cast<size_t>(n));
      } else if (format == InputFormat::kF64) {
        const double v = static_cast<double>(pt) / 1000.0;
        buffer.append(reinterpret_cast<const char*>(&v), 8);
      } else if (format == InputFormat::kF32) {
        const float v = static_cast<float>(pt) / 1000.0f;
        buffer.append(reinterpret_cast<const char*>(&v), 4);
      } else {
        const auto v = static_cast<int32_t>(pt);
        buffer.append(reinterpret_cast<const char*>(&v), 4);
      }
      if (buffer.size() > (1u << 20)) {
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        buffer.clear();
      }
    }
    out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  }
  std::map<InputFormat, std::string> paths_;
};

BenchFiles& Files() {
  static BenchFiles files;
  return files;
}

int64_t FileSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return static_cast<int64_t>(in.tellg());
}

const InputFormat kFormats[] = {InputFormat::kText, InputFormat::kF64, InputFormat::kF32, InputFormat::kI32};

void BM_ReadSeries(benchmark::State& state) {
  const InputFormat format = kFormats[state.range(0)];
  const std::string& path = Files().Get(format);
  state.SetLabel(magav::io::Name(format));
  for (auto _ : state) {
    std::string error;
    auto series = magav::io::ReadSeries(path, format, &error);
    if (!series) state.SkipWithError(error.c_str());
    double sum = 0.0;  // touch every value, as an analysis would
    for (const double v : series->values) sum += v;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kReadings));
  state.SetBytesProcessed(state.iterations() * FileSize(path));
}
BENCHMARK(BM_ReadSeries)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SeriesStream(benchmark::State& state) {
  const InputFormat format = kFormats[state.range(0)];
  const std::string& path = Files().Get(format);
  state.SetLabel(magav::io::Name(format));
  std::vector<double> chunk(65536);
  for (auto _ : state) {
    std::string error;
    auto stream = magav::io::OpenSeriesStream(path, format, &error);
    if (!stream) state.SkipWithError(error.c_str());
    double sum = 0.0;
    for (;;) {
      const auto got = stream->Read(chunk, &error);
      if (!got || *got == 0) break;
      for (size_t i = 0; i < *got; ++i) sum += chunk[i];
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(kReadings));
  state.SetBytesProcessed(state.iterations() * FileSize(path));
}
BENCHMARK(BM_SeriesStream)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
