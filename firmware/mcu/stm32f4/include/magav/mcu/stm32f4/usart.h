// USART (RM0383 section 19.6). USART1 is QEMU's first -serial port.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct UsartRegisters {
  Register sr;    // 0x00
  Register dr;    // 0x04
  Register brr;   // 0x08
  Register cr1;   // 0x0C
  Register cr2;   // 0x10
  Register cr3;   // 0x14
  Register gtpr;  // 0x18
};
static_assert(offsetof(UsartRegisters, brr) == 0x08);
static_assert(offsetof(UsartRegisters, cr1) == 0x0C);
static_assert(offsetof(UsartRegisters, gtpr) == 0x18);

inline constexpr uintptr_t kUsart1Address = 0x40011000;
inline UsartRegisters& Usart1() { return At<UsartRegisters>(kUsart1Address); }

namespace usart {
inline constexpr uint32_t kSrOverrun = 1u << 3;
inline constexpr uint32_t kSrRxNotEmpty = 1u << 5;
inline constexpr uint32_t kSrTxEmpty = 1u << 7;
inline constexpr uint32_t kCr1RxEnable = 1u << 2;
inline constexpr uint32_t kCr1TxEnable = 1u << 3;
inline constexpr uint32_t kCr1RxNotEmptyInterrupt = 1u << 5;
inline constexpr uint32_t kCr1TxEmptyInterrupt = 1u << 7;
inline constexpr uint32_t kCr1Enable = 1u << 13;
// BRR for 16x oversampling: mantissa.fraction(4 bits) = f_pclk / (16 baud), i.e. f_pclk / baud rounded.
constexpr uint32_t Brr(uint32_t pclk_hz, uint32_t baud) { return (pclk_hz + baud / 2) / baud; }
}  // namespace usart

}  // namespace magav::mcu::stm32f4
