// Data watchpoint and trace unit (ARMv7-M ARM C1.8): its cycle counter measures code on the board
// (QEMU does not emulate it; the emulated images use SysTick instead).
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct DwtRegisters {
  Register ctrl;    // 0x00
  Register cyccnt;  // 0x04
};
static_assert(offsetof(DwtRegisters, cyccnt) == 0x04);

inline constexpr uintptr_t kDwtAddress = 0xE0001000;
inline DwtRegisters& Dwt() { return At<DwtRegisters>(kDwtAddress); }

namespace dwt {
inline constexpr uint32_t kCtrlCycleCounterEnable = 1u << 0;
}  // namespace dwt

}  // namespace magav::mcu::stm32f4
