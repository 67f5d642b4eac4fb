// The native recording (host/recording) as an io::Series and as a stream: the readings of channel 0 in nT,
// exactly as `magav export --format text` and the live path give them (integer pT counts, missing = every gap
// slot and every sample the device flagged unusable). The stream replays the recording packet by packet
// through the same decoder (ReplayTransport + DeviceSession), so its memory does not grow with the recording.
#include <chrono>
#include <deque>
#include <limits>

#include <fmt/format.h>

#include "magav/device/device_session.h"
#include "magav/recording/recording_export.h"
#include "magav/recording/recording_reader.h"
#include "magav/recording/replay_transport.h"
#include "series_formats.h"

namespace magav::io::detail {
namespace {

constexpr double kPicoteslaPerNanotesla = 1000.0;

bool IsMissing(const stream::StreamEvent& event) {
  return event.kind == stream::StreamEvent::Kind::kGap || !stream::IsUsableReading(event.record);
}

bool CheckMagic(const std::string& path, std::string* error) {
  if (recording::IsRecordingFile(path)) return true;
  *error = fmt::format("{}: not a magav recording (no MAGAVREC magic); check --input-format", path);
  return false;
}

}  // namespace

std::optional<Series> ReadNativeSeries(const std::string& path, std::string* error) {
  if (!CheckMagic(path, error)) return std::nullopt;
  recording::RecordingReader reader;
  if (!reader.Open(path, error)) return std::nullopt;
  const double rate_hz = reader.header().rate_hz;
  auto text = recording::ReadRecordingAsSeries(path, error);
  if (!text) return std::nullopt;
  Series series;
  series.format = InputFormat::kNative;
  series.owned = std::move(text->values);
  series.values = series.owned;
  series.counts = std::move(text->counts);
  series.decimals = text->decimals;
  series.scale = 1.0 / kPicoteslaPerNanotesla;
  series.missing = text->missing;
  series.rate_hz = rate_hz;
  return series;
}

namespace {

class NativeStream final : public SeriesStream {
 public:
  NativeStream(std::string path, std::unique_ptr<recording::ReplayTransport> transport)
      : path_(std::move(path)), transport_(std::move(transport)), session_(*transport_) {}

  bool Start(std::string* error) {
    protocol::IdentifyInfo identity{};
    return session_.Identify(&identity, error) && session_.Start(error);
  }

  std::optional<size_t> Read(std::span<double> out, std::string* error) override {
    size_t k = 0;
    while (k < out.size()) {
      if (pending_missing_ > 0) {
        const uint64_t n = std::min<uint64_t>(pending_missing_, out.size() - k);
        std::fill_n(out.begin() + static_cast<std::ptrdiff_t>(k), n, std::numeric_limits<double>::quiet_NaN());
        k += n;
        pending_missing_ -= n;
        continue;
      }
      if (!events_.empty()) {
        const stream::StreamEvent& event = events_.front();
        if (IsMissing(event)) {
          pending_missing_ = event.kind == stream::StreamEvent::Kind::kGap ? event.count : 1;
        } else {
          // pT / 1000 in one correctly rounded division: the double the text reader parses from "x.yyy".
          out[k++] = static_cast<double>(event.record.field_pt[0]) / kPicoteslaPerNanotesla;
          ++present_;
        }
        events_.pop_front();
        continue;
      }
      if (finished_) break;
      if (!Poll(error)) return std::nullopt;
    }
    if (k == 0 && present_ == 0 && !reported_empty_) {
      reported_empty_ = true;
      *error = fmt::format("{}: no readings", path_);
      return std::nullopt;
    }
    return k;
  }

 private:
  bool Poll(std::string* error) {
    polled_.clear();
    const device::TransportStatus status = session_.Poll(polled_, std::chrono::milliseconds(0));
    events_.insert(events_.end(), polled_.begin(), polled_.end());
    if (status == device::TransportStatus::kOk || status == device::TransportStatus::kTimeout) {
      if (status == device::TransportStatus::kTimeout && polled_.empty() && !transport_->at_end()) {
        *error = fmt::format("replay of '{}' stalled", path_);
        return false;
      }
      return true;
    }
    finished_ = true;
    const recording::RecordingReader& reader = transport_->reader();
    if (reader.end() == recording::RecordingReader::End::kCorrupt ||
        reader.end() == recording::RecordingReader::End::kReadError) {
      *error = reader.error();
      return false;
    }
    return true;
  }

  std::string path_;
  std::unique_ptr<recording::ReplayTransport> transport_;
  device::DeviceSession session_;
  std::vector<stream::StreamEvent> polled_;
  std::deque<stream::StreamEvent> events_;
  uint64_t pending_missing_ = 0;
  uint64_t present_ = 0;
  bool finished_ = false;
  bool reported_empty_ = false;
};

}  // namespace

std::unique_ptr<SeriesStream> OpenNativeStream(const std::string& path, std::string* error) {
  if (!CheckMagic(path, error)) return nullptr;
  auto transport = recording::ReplayTransport::Open(path, error);
  if (!transport) return nullptr;
  auto stream = std::make_unique<NativeStream>(path, std::move(transport));
  if (!stream->Start(error)) return nullptr;
  return stream;
}

}  // namespace magav::io::detail
