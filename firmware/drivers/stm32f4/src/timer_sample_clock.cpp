#include "magav/drivers/stm32f4/timer_sample_clock.h"

namespace magav::drivers::stm32f4 {

namespace tim = mcu::stm32f4::tim;

void TimerSampleClock::HandleInterrupt() {
  if ((timer_.sr & tim::kSrUpdate) == 0) return;
  timer_.sr = ~tim::kSrUpdate;  // rc_w0: writing 0 clears, 1 leaves the other flags alone
  ticks_ = ticks_ + 1;
}

hal::Status TimerSampleClock::DoStart(uint32_t rate_hz) {
  if (rate_hz == 0 || timer_clock_hz_ % rate_hz != 0 || timer_clock_hz_ / rate_hz < 2) {
    return hal::Status::kInvalidArgument;
  }
  timer_.cr1 = 0;
  timer_.dier = 0;
  timer_.psc = 0;
  timer_.arr = timer_clock_hz_ / rate_hz - 1;  // the counter runs 0..ARR: ARR + 1 counts per period
  timer_.cnt = 0;
  timer_.cr1 = tim::kCr1UpdateRequestSource;
  timer_.egr = tim::kEgrUpdate;  // load PSC and ARR now (URS: no interrupt for this one)
  timer_.sr = 0;
  rate_hz_ = rate_hz;
  taken_ = ticks_;
  timer_.dier = tim::kDierUpdateInterrupt;
  timer_.cr1 = tim::kCr1UpdateRequestSource | tim::kCr1Enable;
  return hal::Status::kOk;
}

void TimerSampleClock::DoStop() {
  timer_.cr1 = 0;
  timer_.dier = 0;
  timer_.sr = 0;
  rate_hz_ = 0;
  taken_ = ticks_;
}

uint32_t TimerSampleClock::DoTakeTicks() {
  const uint32_t now = ticks_;  // one 32-bit read: atomic against the interrupt
  const uint32_t ticks = now - taken_;
  taken_ = now;
  return ticks;
}

}  // namespace magav::drivers::stm32f4
