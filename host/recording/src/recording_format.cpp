#include "magav/recording/recording_format.h"

#include <charconv>
#include <cstring>

#include <fmt/format.h>

#include "magav/protocol/byte_order.h"
#include "magav/protocol/crc32.h"

namespace magav::recording {
namespace {

using protocol::LoadU16;
using protocol::LoadU32;
using protocol::StoreU16;
using protocol::StoreU32;

// Offsets of the header fields (docs/recording-format.md, "Header").
constexpr size_t kVersionAt = 8;
constexpr size_t kHeaderSizeAt = 10;
constexpr size_t kIdentityAt = 14;
constexpr size_t kRateAt = kIdentityAt + protocol::kIdentifyReplyPayloadSize;  // 56
constexpr size_t kChannelsAt = kRateAt + 2;
constexpr size_t kFlagsAt = kChannelsAt + 1;
constexpr size_t kScaleAt = kFlagsAt + 1;
constexpr size_t kStartTimeAt = kScaleAt + 4;
constexpr size_t kStringsAt = kStartTimeAt + 8;  // 72
static_assert(kStringsAt + 2 + 2 + 4 == kHeaderMinSize);

void StoreI64(uint8_t* p, int64_t v) {
  const auto u = static_cast<uint64_t>(v);
  StoreU32(p, static_cast<uint32_t>(u & 0xFFFFFFFFu));
  StoreU32(p + 4, static_cast<uint32_t>(u >> 32));
}

int64_t LoadI64(const uint8_t* p) {
  const uint64_t u = static_cast<uint64_t>(LoadU32(p)) | (static_cast<uint64_t>(LoadU32(p + 4)) << 32);
  return static_cast<int64_t>(u);
}

}  // namespace

bool EncodeHeader(const RecordingHeader& header, std::vector<uint8_t>* out, std::string* error) {
  uint8_t reply[protocol::kMaxPacketSize];
  if (protocol::EncodeIdentifyReply(header.identity, 0, reply, sizeof reply) == 0) {
    *error = "the device identity is not a valid IdentifyReply";
    return false;
  }
  if (header.channels < 1 || header.channels > protocol::kMaxChannels ||
      header.channels != header.identity.channel_count) {
    *error = fmt::format("channel count {} is not 1..3 or not the device's {}", header.channels,
                         header.identity.channel_count);
    return false;
  }
  if (header.rate_hz == 0) {
    *error = "the sample rate is 0";
    return false;
  }
  if (header.field_lsb_ft != static_cast<uint32_t>(protocol::kFieldLsbFemtotesla)) {
    *error = fmt::format("scale {} fT per LSB: only 1000 (1 pT) is defined", header.field_lsb_ft);
    return false;
  }
  if (header.software_version.size() > kMaxHeaderStringSize || header.note.size() > kMaxHeaderStringSize) {
    *error = fmt::format("software version or note longer than {} bytes", kMaxHeaderStringSize);
    return false;
  }
  const size_t total = kHeaderMinSize + header.software_version.size() + header.note.size();
  // Sized first and filled in place (insertions into a growing vector trip GCC 12's -Warray-bounds).
  out->assign(total, 0);
  uint8_t* p = out->data();
  std::memcpy(p, kMagic, kMagicSize);
  StoreU16(p + kVersionAt, kFormatVersion);
  StoreU32(p + kHeaderSizeAt, static_cast<uint32_t>(total));
  std::memcpy(p + kIdentityAt, reply + protocol::kHeaderSize, protocol::kIdentifyReplyPayloadSize);
  StoreU16(p + kRateAt, header.rate_hz);
  p[kChannelsAt] = header.channels;
  p[kFlagsAt] = header.flags;
  StoreU32(p + kScaleAt, header.field_lsb_ft);
  StoreI64(p + kStartTimeAt, header.start_time_ns);
  size_t at = kStringsAt;
  for (const std::string* text : {&header.software_version, &header.note}) {
    StoreU16(p + at, static_cast<uint16_t>(text->size()));
    at += 2;
    if (!text->empty()) std::memcpy(p + at, text->data(), text->size());
    at += text->size();
  }
  StoreU32(p + at, protocol::Crc32(p, at));
  return true;
}

HeaderStatus DecodeHeader(std::span<const uint8_t> data, RecordingHeader* header, size_t* size,
                          std::string* error) {
  *size = 0;
  // Each check needs only the bytes it looks at, so a short prefix of a foreign file is still "not a
  // recording" rather than "incomplete".
  const size_t magic_have = data.size() < kMagicSize ? data.size() : kMagicSize;
  if (magic_have > 0 && std::memcmp(data.data(), kMagic, magic_have) != 0) {
    *error = "not a magav recording (bad magic)";
    return HeaderStatus::kBadMagic;
  }
  if (data.size() < kHeaderFixedSize) {
    *error = "the recording's header is incomplete";
    return HeaderStatus::kIncomplete;
  }
  const uint16_t version = LoadU16(data.data() + kVersionAt);
  if (version != kFormatVersion) {
    *error = fmt::format("recording format version {} is not supported (this reader knows {})", version,
                         kFormatVersion);
    return HeaderStatus::kBadVersion;
  }
  const uint32_t total = LoadU32(data.data() + kHeaderSizeAt);
  if (total < kHeaderMinSize || total > kMaxHeaderSize) {
    *error = fmt::format("header size {} is out of range", total);
    return HeaderStatus::kBadHeader;
  }
  if (data.size() < total) {
    *size = total;
    *error = "the recording's header is incomplete";
    return HeaderStatus::kIncomplete;
  }
  const uint8_t* p = data.data();
  if (LoadU32(p + total - 4) != protocol::Crc32(p, total - 4)) {
    *error = "the recording's header is damaged (bad CRC)";
    return HeaderStatus::kBadHeader;
  }
  RecordingHeader decoded;
  decoded.format_version = version;
  const protocol::PacketView view{protocol::PacketType::kIdentifyReply, 0, p + kIdentityAt,
                                  static_cast<uint8_t>(protocol::kIdentifyReplyPayloadSize)};
  if (!protocol::DecodeIdentifyReply(view, &decoded.identity)) {
    *error = "the recording's device identity is not valid";
    return HeaderStatus::kBadHeader;
  }
  decoded.rate_hz = LoadU16(p + kRateAt);
  decoded.channels = p[kChannelsAt];
  decoded.flags = p[kFlagsAt];
  decoded.field_lsb_ft = LoadU32(p + kScaleAt);
  decoded.start_time_ns = LoadI64(p + kStartTimeAt);
  if (decoded.rate_hz == 0 || decoded.channels != decoded.identity.channel_count ||
      decoded.field_lsb_ft != static_cast<uint32_t>(protocol::kFieldLsbFemtotesla)) {
    *error = "the recording's rate, channel count or scale is not valid";
    return HeaderStatus::kBadHeader;
  }
  size_t at = kStringsAt;
  for (std::string* text : {&decoded.software_version, &decoded.note}) {
    const size_t length = LoadU16(p + at);
    at += 2;
    if (length > kMaxHeaderStringSize || at + length + 4 > total) {  // the CRC at least must still follow
      *error = "the recording's header strings are too long or overrun the header";
      return HeaderStatus::kBadHeader;
    }
    text->assign(p + at, p + at + length);
    at += length;
  }
  if (at + 4 != total) {
    *error = "the recording's header size does not match its fields";
    return HeaderStatus::kBadHeader;
  }
  *header = std::move(decoded);
  *size = total;
  return HeaderStatus::kOk;
}

bool EncodeRecord(RecordKind kind, int64_t time_ns, std::span<const uint8_t> body, std::vector<uint8_t>* out) {
  if (body.size() > kMaxRecordBodySize) return false;
  const size_t start = out->size();
  out->resize(start + kRecordOverhead + body.size());
  uint8_t* p = out->data() + start;
  p[0] = static_cast<uint8_t>(kind);
  p[1] = 0;
  StoreU16(p + 2, static_cast<uint16_t>(body.size()));
  StoreI64(p + 4, time_ns);
  if (!body.empty()) std::memcpy(p + kRecordHeaderSize, body.data(), body.size());
  StoreU32(p + kRecordHeaderSize + body.size(), protocol::Crc32(p, kRecordHeaderSize + body.size()));
  return true;
}

}  // namespace magav::recording

namespace magav::recording {

std::optional<uint64_t> ParseResumeEvent(std::string_view text) {
  if (!text.starts_with(kResumeEventPrefix)) return std::nullopt;
  text.remove_prefix(kResumeEventPrefix.size());
  uint64_t gap = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), gap);
  if (ec != std::errc{} || end == text.data() || (end != text.data() + text.size() && *end != ' ')) {
    return std::nullopt;
  }
  return gap;
}

}  // namespace magav::recording
