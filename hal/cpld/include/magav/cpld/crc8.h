// CRC-8/SAE-J1850 (width 8, poly 0x1D, init 0xFF, no reflection, xorout 0xFF; catalogue check value for
// "123456789": 0x4B), the CRC that protects each FIFO record on MISO. Chosen because over a 17-byte record it
// still detects every 1- and 2-bit error (the common HD=4 polynomials 0x07 and 0x2F lose that beyond 119 data
// bits), every burst up to 8 bits, and because its non-zero init and xorout make neither an all-0x00 nor an
// all-0xFF frame (a stuck MISO line) pass.
#pragma once

#include <cstddef>
#include <cstdint>

namespace magav::cpld {

inline constexpr uint8_t kCrc8Polynomial = 0x1D;
inline constexpr uint8_t kCrc8Init = 0xFF;
inline constexpr uint8_t kCrc8XorOut = 0xFF;

// Bitwise, no table: 17 bytes per record at a few kHz cost nothing, and the HDL computes it the same way.
constexpr uint8_t Crc8(const uint8_t* data, size_t size) {
  uint8_t crc = kCrc8Init;
  for (size_t i = 0; i < size; ++i) {
    crc = static_cast<uint8_t>(crc ^ data[i]);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80) != 0 ? static_cast<uint8_t>((crc << 1) ^ kCrc8Polynomial) : static_cast<uint8_t>(crc << 1);
    }
  }
  return static_cast<uint8_t>(crc ^ kCrc8XorOut);
}

}  // namespace magav::cpld
