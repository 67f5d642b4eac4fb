// General-purpose timers TIM2..TIM5 (RM0383 section 13.4); TIM2 and TIM5 are 32-bit.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct TimRegisters {
  Register cr1;    // 0x00
  Register cr2;    // 0x04
  Register smcr;   // 0x08
  Register dier;   // 0x0C
  Register sr;     // 0x10
  Register egr;    // 0x14
  Register ccmr1;  // 0x18
  Register ccmr2;  // 0x1C
  Register ccer;   // 0x20
  Register cnt;    // 0x24
  Register psc;    // 0x28
  Register arr;    // 0x2C
  Register reserved0;
  Register ccr[4];  // 0x34..0x40
  Register reserved1;
  Register dcr;    // 0x48
  Register dmar;   // 0x4C
  Register option;  // 0x50 (TIM2_OR)
};
static_assert(offsetof(TimRegisters, sr) == 0x10);
static_assert(offsetof(TimRegisters, cnt) == 0x24);
static_assert(offsetof(TimRegisters, psc) == 0x28);
static_assert(offsetof(TimRegisters, arr) == 0x2C);
static_assert(offsetof(TimRegisters, ccr) == 0x34);
static_assert(offsetof(TimRegisters, dcr) == 0x48);
static_assert(offsetof(TimRegisters, option) == 0x50);

inline constexpr uintptr_t kTim2Address = 0x40000000;
inline TimRegisters& Tim2() { return At<TimRegisters>(kTim2Address); }

namespace tim {
inline constexpr uint32_t kCr1Enable = 1u << 0;
inline constexpr uint32_t kCr1UpdateRequestSource = 1u << 2;  // only overflow raises the update interrupt
inline constexpr uint32_t kDierUpdateInterrupt = 1u << 0;
inline constexpr uint32_t kSrUpdate = 1u << 0;
inline constexpr uint32_t kEgrUpdate = 1u << 0;
}  // namespace tim

}  // namespace magav::mcu::stm32f4
