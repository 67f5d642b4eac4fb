// Welch power spectral density with FFTW3 (see spectrum.h for the conventions).

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "magav/analysis/spectrum.h"

namespace magav::analysis {
namespace {

// FFTW's planner keeps global state: plan creation and destruction must not run concurrently
// (fftw_execute may). One mutex for the whole library.
std::mutex& FftwPlannerMutex() {
  static std::mutex mutex;
  return mutex;
}

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

struct FftwPlanDestroy {
  void operator()(fftw_plan_s* plan) const {
    const std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    fftw_destroy_plan(plan);
  }
};

// A real-to-complex transform of fixed length with its own aligned buffers.
class RealFft {
 public:
  // length >= 1 and <= INT_MAX (checked by the caller).
  explicit RealFft(std::size_t length)
      : length_(length),
        in_(static_cast<double*>(fftw_malloc(sizeof(double) * length))),
        out_(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (length / 2 + 1)))) {
    if (in_ == nullptr || out_ == nullptr) return;
    const std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    // FFTW_ESTIMATE does not touch the buffers while planning.
    plan_.reset(fftw_plan_dft_r2c_1d(static_cast<int>(length), in_.get(), out_.get(),
                                     FFTW_ESTIMATE));
  }

  bool ok() const { return plan_ != nullptr; }
  std::span<double> input() { return {in_.get(), length_}; }
  void Execute() { fftw_execute(plan_.get()); }
  // |X_k|^2 for k = 0 .. length/2.
  double PowerAt(std::size_t k) const {
    const double re = out_.get()[k][0];
    const double im = out_.get()[k][1];
    return re * re + im * im;
  }

 private:
  std::size_t length_;
  std::unique_ptr<double, FftwFree> in_;
  std::unique_ptr<fftw_complex, FftwFree> out_;
  std::unique_ptr<fftw_plan_s, FftwPlanDestroy> plan_;
};

std::vector<double> MakeWindow(Window window, std::size_t length) {
  std::vector<double> w(length, 1.0);
  const double two_pi_over_l = 2.0 * std::numbers::pi / static_cast<double>(length);
  for (std::size_t n = 0; n < length; ++n) {
    const double phase = two_pi_over_l * static_cast<double>(n);
    switch (window) {
      case Window::kHann:
        w[n] = 0.5 - 0.5 * std::cos(phase);
        break;
      case Window::kRectangular:
        break;
      case Window::kBlackmanHarris:
        // Harris (1978), 4-term minimum sidelobe coefficients.
        w[n] = 0.35875 - 0.48829 * std::cos(phase) + 0.14128 * std::cos(2.0 * phase) -
               0.01168 * std::cos(3.0 * phase);
        break;
    }
  }
  return w;
}

// Maximal runs [begin, end) of finite samples.
std::vector<std::pair<std::size_t, std::size_t>> FiniteRuns(std::span<const double> y) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t i = 0;
  while (i < y.size()) {
    while (i < y.size() && std::isnan(y[i])) ++i;
    const std::size_t begin = i;
    while (i < y.size() && !std::isnan(y[i])) ++i;
    if (i > begin) runs.emplace_back(begin, i);
  }
  return runs;
}

// Writes (segment - (least-squares line)) * window into out; the segment is centred on its
// midpoint so that mean and slope decouple. The sums are long double and about the first value
// (the readings may carry a large offset), in one pass: sum t (y - mean) = sum t (y - y_0) because
// sum t = 0. The subtraction is in double, with the
// long double mean split in two doubles: a few ulps of the residual, no more.
void DetrendInto(std::span<const double> segment, std::span<const double> window,
                 std::span<double> out) {
  const std::size_t length = segment.size();
  const long double centre = static_cast<long double>(length - 1) / 2.0L;
  // About the first value, so that the partial sums stay small.
  const long double reference = segment[0];
  long double sum = 0.0L;
  long double sum_ty = 0.0L;
  long double t = -centre;
  for (const double v : segment) {
    const long double deviation = static_cast<long double>(v) - reference;
    sum += deviation;
    sum_ty += t * deviation;
    t += 1.0L;
  }
  const long double mean = reference + sum / static_cast<long double>(length);
  const long double n = static_cast<long double>(length);
  const long double sum_tt = n * (n * n - 1.0L) / 12.0L;  // sum of (k - centre)^2, k < length
  const long double slope = sum_tt > 0.0L ? sum_ty / sum_tt : 0.0L;
  const double mean_hi = static_cast<double>(mean);
  const double mean_lo = static_cast<double>(mean - static_cast<long double>(mean_hi));
  const double slope_d = static_cast<double>(slope);
  const double centre_d = static_cast<double>(centre);
  for (std::size_t k = 0; k < length; ++k) {
    const double tk = static_cast<double>(k) - centre_d;
    out[k] = (((segment[k] - mean_hi) - mean_lo) - slope_d * tk) * window[k];
  }
}

std::optional<Psd> Fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return std::nullopt;
}

}  // namespace

std::optional<Window> ParseWindow(std::string_view name) {
  if (name == "hann" || name == "hanning") return Window::kHann;
  if (name == "rectangular" || name == "rect" || name == "boxcar") return Window::kRectangular;
  if (name == "blackman_harris" || name == "blackman-harris" || name == "blackmanharris") {
    return Window::kBlackmanHarris;
  }
  return std::nullopt;
}

const char* Name(Window window) {
  switch (window) {
    case Window::kHann: return "hann";
    case Window::kRectangular: return "rectangular";
    case Window::kBlackmanHarris: return "blackman_harris";
  }
  return "unknown";
}

std::optional<Psd> WelchPsd(std::span<const double> y, double rate_hz, const WelchOptions& options,
                            std::string* error) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0) {
    return Fail(error, "spectrum: the sample rate must be finite and > 0");
  }
  if (!std::isfinite(options.overlap) || options.overlap < 0.0 || options.overlap >= 1.0) {
    return Fail(error, "spectrum: the overlap must be in [0, 1)");
  }
  constexpr uint64_t kMaxLength = static_cast<uint64_t>(std::numeric_limits<int>::max());
  if (options.segment_length != 0 &&
      (options.segment_length < 4 || options.segment_length > kMaxLength)) {
    return Fail(error, "spectrum: the segment length must be 0 (automatic) or in 4 .. 2^31-1");
  }
  for (const double v : y) {
    if (std::isinf(v)) return Fail(error, "spectrum: the data contain an infinite value");
  }

  const auto runs = FiniteRuns(y);
  std::size_t longest = 0;
  for (const auto& [begin, end] : runs) longest = std::max(longest, end - begin);

  std::size_t length = 0;
  if (options.segment_length == 0) {
    constexpr std::size_t kMinAuto = 16;
    if (longest < kMinAuto) {
      return Fail(error, "spectrum: no gap-free run of at least 16 samples");
    }
    length = kMinAuto;
    while (length * 2 <= longest / 8 && length * 2 <= kMaxLength) length *= 2;
  } else {
    length = static_cast<std::size_t>(options.segment_length);
    if (longest < length) {
      return Fail(error, "spectrum: no gap-free run of " + std::to_string(length) +
                             " samples (the segment length); longest is " +
                             std::to_string(longest));
    }
  }
  const double overlap_samples = std::round(options.overlap * static_cast<double>(length));
  const auto overlap_count = static_cast<std::size_t>(overlap_samples);
  const std::size_t hop = overlap_count >= length ? 1 : length - overlap_count;

  RealFft fft(length);
  if (!fft.ok()) return Fail(error, "spectrum: could not create the FFTW plan");
  const std::vector<double> window = MakeWindow(options.window, length);
  double window_power = 0.0;
  for (const double w : window) window_power += w * w;

  const std::size_t half = length / 2;
  std::vector<long double> power_sum(half + 1, 0.0L);
  uint64_t segments = 0;
  std::span<double> input = fft.input();
  for (const auto& [begin, end] : runs) {
    for (std::size_t start = begin; start + length <= end; start += hop) {
      DetrendInto(y.subspan(start, length), window, input);
      fft.Execute();
      for (std::size_t k = 1; k <= half; ++k) power_sum[k] += fft.PowerAt(k);
      ++segments;
    }
  }

  Psd psd;
  psd.resolution_hz = rate_hz / static_cast<double>(length);
  psd.segments = segments;
  psd.segment_length = length;
  psd.window = options.window;
  psd.overlap = options.overlap;
  psd.points.reserve(half);
  const long double scale =
      1.0L / (static_cast<long double>(rate_hz) * static_cast<long double>(window_power) *
              static_cast<long double>(segments));
  for (std::size_t k = 1; k <= half; ++k) {
    // One-sided: the negative frequencies fold onto k, except at Nyquist (even length), which
    // has no mirror image.
    const bool nyquist = length % 2 == 0 && k == half;
    const long double factor = nyquist ? 1.0L : 2.0L;
    psd.points.push_back(PsdPoint{psd.resolution_hz * static_cast<double>(k),
                                  static_cast<double>(factor * power_sum[k] * scale)});
  }
  return psd;
}

std::vector<PsdPoint> AmplitudeSpectralDensity(const Psd& psd) {
  std::vector<PsdPoint> asd;
  asd.reserve(psd.points.size());
  for (const PsdPoint& p : psd.points) asd.push_back(PsdPoint{p.f, std::sqrt(p.psd)});
  return asd;
}

double BandPower(const Psd& psd, double f_from, double f_to) {
  long double sum = 0.0L;
  for (const PsdPoint& p : psd.points) {
    if (p.f >= f_from && p.f <= f_to) sum += p.psd;
  }
  return static_cast<double>(sum * static_cast<long double>(psd.resolution_hz));
}

}  // namespace magav::analysis
