// The power controller (RM0383 section 5.4): the regulator's voltage scale, which bounds HCLK.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct PwrRegisters {
  Register cr;   // 0x00
  Register csr;  // 0x04
};
static_assert(offsetof(PwrRegisters, csr) == 0x04);

inline constexpr uintptr_t kPwrAddress = 0x40007000;
inline PwrRegisters& Pwr() { return At<PwrRegisters>(kPwrAddress); }

namespace pwr {
// F411: VOS[15:14] = 11 is scale 1 (HCLK up to 100 MHz); the reset value is scale 2 (up to 84 MHz).
inline constexpr uint32_t kCrVosMask = 3u << 14;
inline constexpr uint32_t kCrVosScale1 = 3u << 14;
inline constexpr uint32_t kCsrVosReady = 1u << 14;
}  // namespace pwr

}  // namespace magav::mcu::stm32f4
