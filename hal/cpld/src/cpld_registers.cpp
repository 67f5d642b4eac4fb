#include "magav/cpld/cpld_registers.h"

#include "magav/cpld/crc8.h"

namespace magav::cpld {
namespace {

bool IsPlausible(const PeriodRecord& r) {
  if ((r.flags & ~record_flags::kKnownMask) != 0) return false;
  if ((r.flags & record_flags::kValid) == 0) {
    return r.period_index == 0 && r.rise_count == 0 && r.fall_count == 0 && r.period_count == 0 && r.flags == 0;
  }
  if (r.period_count == 0) return false;
  const bool rise = (r.flags & record_flags::kRiseMissing) == 0;
  const bool fall = (r.flags & record_flags::kFallMissing) == 0;
  if (rise ? r.rise_count >= r.period_count : r.rise_count != 0) return false;
  if (fall ? r.fall_count >= r.period_count : r.fall_count != 0) return false;
  return !(rise && fall) || r.rise_count <= r.fall_count;
}

}  // namespace

void EncodeRecord(const PeriodRecord& record, uint8_t* out) {
  StoreLe32(record.period_index, out + 0);
  StoreLe32(record.rise_count, out + 4);
  StoreLe32(record.fall_count, out + 8);
  StoreLe32(record.period_count, out + 12);
  out[kFlagsOffset] = record.flags;
  out[kCrcOffset] = Crc8(out, kRecordFieldsSize);
}

RecordCheck DecodeRecord(const uint8_t* bytes, PeriodRecord* out) {
  if (Crc8(bytes, kRecordFieldsSize) != bytes[kCrcOffset]) return RecordCheck::kBadCrc;
  PeriodRecord record;
  record.period_index = LoadLe32(bytes + 0);
  record.rise_count = LoadLe32(bytes + 4);
  record.fall_count = LoadLe32(bytes + 8);
  record.period_count = LoadLe32(bytes + 12);
  record.flags = bytes[kFlagsOffset];
  if (!IsPlausible(record)) return RecordCheck::kImplausible;
  *out = record;
  return RecordCheck::kOk;
}

}  // namespace magav::cpld
