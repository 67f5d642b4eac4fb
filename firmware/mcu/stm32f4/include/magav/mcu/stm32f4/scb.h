// Cortex-M4 system control block (ARMv7-M ARM B3.2) with CPACR (the FPU's access) and CoreDebug's DEMCR.
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct ScbRegisters {
  Register cpuid;  // 0x00
  Register icsr;   // 0x04
  Register vtor;   // 0x08
  Register aircr;  // 0x0C
  Register scr;    // 0x10
  Register ccr;    // 0x14
  Register shpr[3];  // 0x18..0x20
  Register shcsr;  // 0x24
  Register cfsr;   // 0x28
  Register hfsr;   // 0x2C
  Register dfsr;   // 0x30
  Register mmfar;  // 0x34
  Register bfar;   // 0x38
  Register afsr;   // 0x3C
  Register features[18];  // 0x40..0x84: ID registers and reserved
  Register cpacr;  // 0x88
};
static_assert(offsetof(ScbRegisters, vtor) == 0x08);
static_assert(offsetof(ScbRegisters, aircr) == 0x0C);
static_assert(offsetof(ScbRegisters, cfsr) == 0x28);
static_assert(offsetof(ScbRegisters, cpacr) == 0x88);

inline constexpr uintptr_t kScbAddress = 0xE000ED00;
inline ScbRegisters& Scb() { return At<ScbRegisters>(kScbAddress); }

inline constexpr uintptr_t kDemcrAddress = 0xE000EDFC;
inline Register& Demcr() { return At<Register>(kDemcrAddress); }

namespace scb {
inline constexpr uint32_t kCpacrFullAccessCp10Cp11 = 0xFu << 20;
inline constexpr uint32_t kAircrResetRequest = (0x05FAu << 16) | (1u << 2);
inline constexpr uint32_t kDemcrTraceEnable = 1u << 24;
}  // namespace scb

}  // namespace magav::mcu::stm32f4
