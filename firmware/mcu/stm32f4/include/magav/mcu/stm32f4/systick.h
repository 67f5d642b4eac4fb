// SysTick (ARMv7-M ARM B3.3): 24-bit down counter on the processor clock. Under QEMU with -icount it
// counts virtual time, i.e. executed instructions.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct SysTickRegisters {
  Register ctrl;   // 0x00
  Register load;   // 0x04
  Register val;    // 0x08
  Register calib;  // 0x0C
};
static_assert(offsetof(SysTickRegisters, calib) == 0x0C);

inline constexpr uintptr_t kSysTickAddress = 0xE000E010;
inline SysTickRegisters& SysTick() { return At<SysTickRegisters>(kSysTickAddress); }

namespace systick {
inline constexpr uint32_t kCtrlEnable = 1u << 0;
inline constexpr uint32_t kCtrlInterrupt = 1u << 1;
inline constexpr uint32_t kCtrlProcessorClock = 1u << 2;
inline constexpr uint32_t kCtrlCountFlag = 1u << 16;
inline constexpr uint32_t kMaxReload = 0x00FFFFFF;
}  // namespace systick

}  // namespace magav::mcu::stm32f4
