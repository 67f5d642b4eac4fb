// The flash interface (RM0383 section 3.8): wait states and caches.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct FlashRegisters {
  Register acr;      // 0x00
  Register keyr;     // 0x04
  Register optkeyr;  // 0x08
  Register sr;       // 0x0C
  Register cr;       // 0x10
  Register optcr;    // 0x14
};
static_assert(offsetof(FlashRegisters, sr) == 0x0C);
static_assert(offsetof(FlashRegisters, optcr) == 0x14);

inline constexpr uintptr_t kFlashInterfaceAddress = 0x40023C00;
inline FlashRegisters& FlashInterface() { return At<FlashRegisters>(kFlashInterfaceAddress); }

namespace flash {
inline constexpr uint32_t kAcrLatencyMask = 15u << 0;
inline constexpr uint32_t kAcrPrefetch = 1u << 8;
inline constexpr uint32_t kAcrInstructionCache = 1u << 9;
inline constexpr uint32_t kAcrDataCache = 1u << 10;
}  // namespace flash

}  // namespace magav::mcu::stm32f4
