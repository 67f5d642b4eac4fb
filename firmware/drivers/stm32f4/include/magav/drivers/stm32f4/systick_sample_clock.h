// The sample clock on SysTick: its interrupt counts ticks at the sample rate, from the processor clock
// (reload = core_hz / rate - 1, which must fit SysTick's 24 bits: 168 MHz / 500 Hz does). The emulated board uses it: QEMU models SysTick faithfully (with -icount it counts virtual
// time exactly), unlike its STM32 timers (see timer_sample_clock.h). SysTick is then this clock's alone.
#pragma once

#include <cstdint>

#include "magav/hal/sample_clock.h"

namespace magav::drivers::stm32f4 {

class SysTickSampleClock final : public hal::SampleClock {
 public:
  explicit SysTickSampleClock(uint32_t core_clock_hz) : core_clock_hz_(core_clock_hz) {}

  // From SysTick_Handler.
  void HandleInterrupt() { ticks_ = ticks_ + 1; }

  bool tick_pending() const { return ticks_ != taken_; }

 private:
  hal::Status DoStart(uint32_t rate_hz) override;
  void DoStop() override;
  uint32_t DoTakeTicks() override;

  uint32_t core_clock_hz_;
  volatile uint32_t ticks_ = 0;  // incremented by the interrupt (free-running)
  uint32_t taken_ = 0;
};

}  // namespace magav::drivers::stm32f4
