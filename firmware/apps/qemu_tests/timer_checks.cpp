// The emulated board's sample clock (SysTick at 1 kHz and 500 Hz) under QEMU with -icount shift=0, against
// an independent clock: executed instructions, 1 ns of virtual time each. A 4-instruction loop counts
// between two ticks: 1 ms is 250,000 iterations, 2 ms 500,000.
#include <cstdint>

#include "check.h"
#include "magav/drivers/stm32f4/systick_sample_clock.h"
#include "magav/mcu/stm32f4/clock.h"
#include "processor_time.h"
#include "tests.h"

namespace magav::apps {
namespace {

drivers::stm32f4::SysTickSampleClock* g_clock = nullptr;
volatile uint32_t g_ticks = 0;

void OnSysTick() {
  g_clock->HandleInterrupt();
  g_ticks = g_ticks + 1;
}

// Iterations of a 4-instruction loop until g_ticks moves on from `from`.
uint32_t CountUntilTick(uint32_t from) {
  uint32_t count = 0;
  const volatile uint32_t* ticks = &g_ticks;
  uint32_t seen = 0;
  __asm volatile(
      "1:\n"
      "  adds %[count], %[count], #1\n"
      "  ldr %[seen], [%[ticks]]\n"
      "  cmp %[seen], %[from]\n"
      "  beq 1b\n"
      : [count] "+l"(count), [seen] "=&l"(seen)
      : [ticks] "l"(ticks), [from] "l"(from)
      : "cc", "memory");
  return count;
}

// Iterations over `periods` whole tick periods.
uint32_t MeasureIterations(drivers::stm32f4::SysTickSampleClock& clock, uint32_t rate_hz, uint32_t periods) {
  if (clock.Start(rate_hz) != hal::Status::kOk) return 0;
  (void)CountUntilTick(g_ticks);  // align to a tick
  uint32_t total = 0;
  for (uint32_t p = 0; p < periods; ++p) total += CountUntilTick(g_ticks);
  clock.Stop();
  return total / periods;
}

}  // namespace

void RunTimerChecks() {
  static drivers::stm32f4::SysTickSampleClock clock(mcu::stm32f4::kQemuClockTree.sysclk_hz);
  g_clock = &clock;
  MAGAV_CHECK(clock.Start(0) == hal::Status::kInvalidArgument);
  MAGAV_CHECK(clock.Start(7) == hal::Status::kInvalidArgument);  // 168 MHz / 7 Hz is not whole
  MAGAV_CHECK(clock.Start(10) == hal::Status::kInvalidArgument);  // 16.8 M counts: beyond 24 bits

  SetSysTickHook(OnSysTick);
  const uint32_t at_1khz = MeasureIterations(clock, 1000, 50);
  const uint32_t at_500hz = MeasureIterations(clock, 500, 25);
  SetSysTickHook(nullptr);
  StartProcessorTime();
  check::PrintLine("SysTick sample clock at 1000 Hz: 4-instruction loops per period (250000 expected): ", at_1khz);
  check::PrintLine("SysTick sample clock at 500 Hz: 4-instruction loops per period (500000 expected): ", at_500hz);
  // Within 0.05 %: the interrupt's own instructions are not counted by the loop.
  MAGAV_CHECK(at_1khz >= 249'875 && at_1khz <= 250'125);
  MAGAV_CHECK(at_500hz >= 499'750 && at_500hz <= 500'250);
}

}  // namespace magav::apps
