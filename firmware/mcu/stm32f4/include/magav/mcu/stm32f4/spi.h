// SPI (RM0383 section 20.5). SPI1 sits on APB2.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct SpiRegisters {
  Register cr1;      // 0x00
  Register cr2;      // 0x04
  Register sr;       // 0x08
  Register dr;       // 0x0C
  Register crcpr;    // 0x10
  Register rxcrcr;   // 0x14
  Register txcrcr;   // 0x18
  Register i2scfgr;  // 0x1C
  Register i2spr;    // 0x20
};
static_assert(offsetof(SpiRegisters, dr) == 0x0C);
static_assert(offsetof(SpiRegisters, i2spr) == 0x20);

inline constexpr uintptr_t kSpi1Address = 0x40013000;
inline SpiRegisters& Spi1() { return At<SpiRegisters>(kSpi1Address); }

namespace spi {
inline constexpr uint32_t kCr1Cpha = 1u << 0;
inline constexpr uint32_t kCr1Cpol = 1u << 1;
inline constexpr uint32_t kCr1Master = 1u << 2;
constexpr uint32_t Cr1BaudDivider(uint32_t log2_divider) { return ((log2_divider - 1) & 7u) << 3; }  // f_pclk / 2^n
inline constexpr uint32_t kCr1Enable = 1u << 6;
inline constexpr uint32_t kCr1SoftSlaveSelect = 1u << 8;  // SSI
inline constexpr uint32_t kCr1SoftSlaveManagement = 1u << 9;  // SSM
inline constexpr uint32_t kSrRxNotEmpty = 1u << 0;
inline constexpr uint32_t kSrTxEmpty = 1u << 1;
inline constexpr uint32_t kSrBusy = 1u << 7;
}  // namespace spi

}  // namespace magav::mcu::stm32f4
