// The byte layout of a magav recording (docs/recording-format.md): a CRC-protected header, then records, each
// length-prefixed and CRC-protected, holding either one raw protocol packet exactly as received or an event
// line. Every field is little-endian and encoded byte by byte (protocol/byte_order.h), never by struct casts.
//
// The layout is chosen so that any prefix of a valid file is a valid recording up to its last complete
// record: records are only ever appended, and a torn last record is recognised by its size alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "magav/protocol/messages.h"

namespace magav::recording {

inline constexpr char kMagic[8] = {'M', 'A', 'G', 'A', 'V', 'R', 'E', 'C'};
inline constexpr size_t kMagicSize = sizeof kMagic;
inline constexpr uint16_t kFormatVersion = 1;

// Header: magic(8) version u16 header_size u32, then the fixed fields, two strings, CRC-32.
inline constexpr size_t kHeaderFixedSize = 8 + 2 + 4;               // magic, version, header_size
inline constexpr size_t kHeaderMinSize = 80;                        // both strings empty
inline constexpr size_t kMaxHeaderSize = 1u << 20;                  // a reader refuses larger headers
inline constexpr size_t kMaxHeaderStringSize = 4096;                // software version, note

// Header flags.
namespace header_flags {
// The packets came out of a byte-stream framing (serial): replay decodes them with DecodeExactPacket.
inline constexpr uint8_t kExactPackets = 0x01;
}  // namespace header_flags

// Record: kind u8, reserved u8 (0), body length u16, time i64, body, CRC-32 of everything before it.
inline constexpr size_t kRecordHeaderSize = 12;
inline constexpr size_t kRecordOverhead = kRecordHeaderSize + 4;
// Packets are at most 64 bytes and event lines short: a larger length can only be damage, which keeps a
// damaged length from passing as a torn tail of many kilobytes.
inline constexpr size_t kMaxRecordBodySize = 1024;

enum class RecordKind : uint8_t {
  kPacket = 1,  // body: one protocol packet, the bytes exactly as the transport delivered them
  kEvent = 2,   // body: one line of UTF-8 text ("gap: device disconnected", "reconnected", ...)
};

// The event that marks where a device was lost and its stream resumed (`--reconnect`): "resume gap_slots=N"
// followed by free text. N is the gap the session inserted there; a replay continues the stream after the same
// gap (PacketTransport::TakeStreamRestart), so it gives the same sample slots as the live run.
inline constexpr std::string_view kResumeEventPrefix = "resume gap_slots=";

// The gap of a resume event's text; nullopt if the text is not one.
std::optional<uint64_t> ParseResumeEvent(std::string_view text);

struct RecordingHeader {
  uint16_t format_version = kFormatVersion;  // set by the reader; the writer always writes kFormatVersion
  protocol::IdentifyInfo identity{};         // the device's IdentifyReply (validated as the protocol does)
  uint16_t rate_hz = 0;                      // the sample rate of the recorded stream
  uint8_t channels = 1;                      // field channels per sample, 1..3
  uint8_t flags = 0;                         // header_flags
  uint32_t field_lsb_ft = static_cast<uint32_t>(protocol::kFieldLsbFemtotesla);  // 1000: 1 LSB = 1 pT
  int64_t start_time_ns = 0;                 // UTC, ns since 1970-01-01 (system clock at the start)
  std::string software_version;              // of the host software that recorded ("magav 0.1.0")
  std::string note;                          // free text
};

struct Record {
  RecordKind kind = RecordKind::kPacket;
  int64_t time_ns = 0;        // host receive time (packets) or event time: UTC, ns since epoch
  std::vector<uint8_t> body;  // the packet's bytes, or the event's text
  std::string text() const { return {body.begin(), body.end()}; }
};

// Encodes the header, or returns false with *error: identity not valid for the protocol, channels not 1..3 or
// not the identity's channel count, rate 0, scale not 1000 fT, a string longer than kMaxHeaderStringSize.
bool EncodeHeader(const RecordingHeader& header, std::vector<uint8_t>* out, std::string* error);

enum class HeaderStatus { kOk, kIncomplete, kBadMagic, kBadVersion, kBadHeader };

// Decodes a header from the first bytes of a file. kIncomplete: more bytes are needed (*size then holds how
// many in all, if known, else 0). On kOk, *size = the header's size, where the first record starts.
// kBadHeader: bad CRC or a field out of range (*error says which).
HeaderStatus DecodeHeader(std::span<const uint8_t> data, RecordingHeader* header, size_t* size,
                          std::string* error);

// Appends one encoded record to *out. false if the body is longer than kMaxRecordBodySize.
bool EncodeRecord(RecordKind kind, int64_t time_ns, std::span<const uint8_t> body, std::vector<uint8_t>* out);

}  // namespace magav::recording
