// The nested vectored interrupt controller (ARMv7-M ARM B3.4) and the STM32F4 interrupt numbers used here
// (RM0383 table 37, RM0090 table 61: the same numbers on both parts).
#pragma once

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

struct NvicRegisters {
  Register iser[8];  // 0x000
  Register reserved0[24];
  Register icer[8];  // 0x080
  Register reserved1[24];
  Register ispr[8];  // 0x100
  Register reserved2[24];
  Register icpr[8];  // 0x180
  Register reserved3[24];
  Register iabr[8];  // 0x200
  Register reserved4[56];
  volatile uint8_t ip[240];  // 0x300
};
static_assert(offsetof(NvicRegisters, icer) == 0x080);
static_assert(offsetof(NvicRegisters, icpr) == 0x180);
static_assert(offsetof(NvicRegisters, ip) == 0x300);

inline constexpr uintptr_t kNvicAddress = 0xE000E100;
inline NvicRegisters& Nvic() { return At<NvicRegisters>(kNvicAddress); }

enum class Irq : uint32_t { kTim2 = 28, kSpi1 = 35, kUsart1 = 37, kOtgFs = 67 };

// priority: 0 (highest) .. 15; the F4 implements the upper 4 bits.
inline void EnableIrq(Irq irq, uint8_t priority) {
  const auto n = static_cast<uint32_t>(irq);
  Nvic().ip[n] = static_cast<uint8_t>(priority << 4);
  Nvic().icpr[n / 32] = 1u << (n % 32);
  Nvic().iser[n / 32] = 1u << (n % 32);
}

inline void DisableInterrupts() { __asm volatile("cpsid i" ::: "memory"); }
inline void EnableInterrupts() { __asm volatile("cpsie i" ::: "memory"); }
inline void WaitForInterrupt() { __asm volatile("wfi" ::: "memory"); }
inline void DataSyncBarrier() { __asm volatile("dsb 0xF" ::: "memory"); }
inline void InstructionSyncBarrier() { __asm volatile("isb 0xF" ::: "memory"); }

// Saves PRIMASK and masks interrupts for its lifetime (short critical sections in main context).
class InterruptLock {
 public:
  InterruptLock() {
    __asm volatile("mrs %0, primask" : "=r"(primask_)::"memory");
    DisableInterrupts();
  }
  ~InterruptLock() { __asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  InterruptLock(const InterruptLock&) = delete;
  InterruptLock& operator=(const InterruptLock&) = delete;

 private:
  uint32_t primask_ = 0;
};

}  // namespace magav::mcu::stm32f4
