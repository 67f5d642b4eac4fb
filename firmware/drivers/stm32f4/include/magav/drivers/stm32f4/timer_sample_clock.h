// The sample clock on a general-purpose timer (TIM2): its update interrupt counts ticks at the sample rate
// (500 Hz or 1 kHz); the firmware's main loop takes them. Exact to the timer's input clock: the period is
// timer_clock_hz / rate counts (32-bit auto-reload, no prescaler).
//
// Not for QEMU 7.2: its STM32 timer model does not auto-reload, and its update interrupts come erratically
// (measured: 44 ms and 144 ms apart for a 1 ms period, whatever PSC/ARR); the emulated images pace
// themselves with SysTickSampleClock instead.
#pragma once

#include <cstdint>

#include "magav/hal/sample_clock.h"
#include "magav/mcu/stm32f4/tim.h"

namespace magav::drivers::stm32f4 {

class TimerSampleClock final : public hal::SampleClock {
 public:
  TimerSampleClock(mcu::stm32f4::TimRegisters& timer, uint32_t timer_clock_hz)
      : timer_(timer), timer_clock_hz_(timer_clock_hz) {}

  // From the timer's interrupt handler.
  void HandleInterrupt();

  bool tick_pending() const { return ticks_ != taken_; }
  uint32_t rate_hz() const { return rate_hz_; }

 private:
  hal::Status DoStart(uint32_t rate_hz) override;
  void DoStop() override;
  uint32_t DoTakeTicks() override;

  mcu::stm32f4::TimRegisters& timer_;
  uint32_t timer_clock_hz_;
  uint32_t rate_hz_ = 0;
  volatile uint32_t ticks_ = 0;  // incremented by the interrupt (free-running)
  uint32_t taken_ = 0;           // ticks handed to the main loop
};

}  // namespace magav::drivers::stm32f4
