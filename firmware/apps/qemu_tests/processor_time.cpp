#include "processor_time.h"

#include "magav/mcu/stm32f4/startup.h"
#include "magav/mcu/stm32f4/systick.h"

namespace magav::apps {
namespace {
namespace mcu = magav::mcu::stm32f4;
volatile uint32_t g_wraps = 0;
void (*volatile g_hook)() = nullptr;
constexpr uint64_t kPeriod = uint64_t{mcu::systick::kMaxReload} + 1;
}  // namespace

void StartProcessorTime() {
  mcu::SysTick().ctrl = 0;
  mcu::SysTick().load = mcu::systick::kMaxReload;
  mcu::SysTick().val = 0;
  mcu::SysTick().ctrl = mcu::systick::kCtrlEnable | mcu::systick::kCtrlInterrupt | mcu::systick::kCtrlProcessorClock;
}

uint64_t ProcessorTicks() {
  // Read wraps, counter, wraps again: if a wrap came in between, read once more.
  for (;;) {
    const uint32_t wraps = g_wraps;
    const uint32_t value = mcu::SysTick().val;
    if (wraps == g_wraps) return wraps * kPeriod + (mcu::systick::kMaxReload - value);
  }
}

void SetSysTickHook(void (*hook)()) { g_hook = hook; }

}  // namespace magav::apps

extern "C" void SysTick_Handler() {
  if (magav::apps::g_hook != nullptr) {
    magav::apps::g_hook();
  } else {
    magav::apps::g_wraps = magav::apps::g_wraps + 1;
  }
}
