#include "magav/drivers/stm32f4/systick_sample_clock.h"

#include "magav/mcu/stm32f4/systick.h"

namespace magav::drivers::stm32f4 {

namespace systick = mcu::stm32f4::systick;

hal::Status SysTickSampleClock::DoStart(uint32_t rate_hz) {
  if (rate_hz == 0 || core_clock_hz_ % rate_hz != 0) return hal::Status::kInvalidArgument;
  const uint32_t reload = core_clock_hz_ / rate_hz - 1;
  if (reload == 0 || reload > systick::kMaxReload) return hal::Status::kInvalidArgument;
  mcu::stm32f4::SysTickRegisters& tick = mcu::stm32f4::SysTick();
  tick.ctrl = 0;
  tick.load = reload;
  tick.val = 0;  // any write clears the counter: the first period is a whole one
  taken_ = ticks_;
  tick.ctrl = systick::kCtrlEnable | systick::kCtrlInterrupt | systick::kCtrlProcessorClock;
  return hal::Status::kOk;
}

void SysTickSampleClock::DoStop() {
  mcu::stm32f4::SysTick().ctrl = 0;
  taken_ = ticks_;
}

uint32_t SysTickSampleClock::DoTakeTicks() {
  const uint32_t now = ticks_;
  const uint32_t ticks = now - taken_;
  taken_ = now;
  return ticks;
}

}  // namespace magav::drivers::stm32f4
