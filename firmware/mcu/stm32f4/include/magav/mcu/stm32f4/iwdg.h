// Independent watchdog (RM0383 section 15.4), clocked by the ~32 kHz LSI.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct IwdgRegisters {
  Register kr;   // 0x00
  Register pr;   // 0x04
  Register rlr;  // 0x08
  Register sr;   // 0x0C
};
static_assert(offsetof(IwdgRegisters, rlr) == 0x08);
static_assert(offsetof(IwdgRegisters, sr) == 0x0C);

inline constexpr uintptr_t kIwdgAddress = 0x40003000;
inline IwdgRegisters& Iwdg() { return At<IwdgRegisters>(kIwdgAddress); }

namespace iwdg {
inline constexpr uint32_t kKeyUnlock = 0x5555;
inline constexpr uint32_t kKeyReload = 0xAAAA;
inline constexpr uint32_t kKeyStart = 0xCCCC;
inline constexpr uint32_t kSrUpdating = 3u;  // PVU | RVU
}  // namespace iwdg

}  // namespace magav::mcu::stm32f4
