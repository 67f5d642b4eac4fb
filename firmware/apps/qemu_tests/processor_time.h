// A 64-bit count of SysTick (processor clock) ticks: the 24-bit down-counter extended by counting its wraps
// in SysTick_Handler. Under QEMU with -icount shift=0 one instruction is 1 ns of virtual time, so these
// ticks measure executed instructions (kQemuSysTickHz of them per second).
#pragma once

#include <cstdint>

namespace magav::apps {

// QEMU's netduinoplus2 clocks SysTick with its fixed 168 MHz SYSCLK.
inline constexpr uint32_t kQemuSysTickHz = 168'000'000;

void StartProcessorTime();
uint64_t ProcessorTicks();
// While set, SysTick_Handler calls this instead of counting wraps (a test that runs a SysTick sample clock).
void SetSysTickHook(void (*hook)());
// Ticks to instructions under -icount shift=0 (1 ns each).
inline uint64_t TicksToNanoseconds(uint64_t ticks) { return ticks * 1000 / (kQemuSysTickHz / 1'000'000); }

}  // namespace magav::apps
