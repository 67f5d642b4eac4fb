#include "magav/mcu/stm32f4/clock.h"

#include "magav/mcu/stm32f4/flash.h"
#include "magav/mcu/stm32f4/pwr.h"
#include "magav/mcu/stm32f4/rcc.h"

namespace magav::mcu::stm32f4 {
namespace {

constexpr uint32_t kHsiHz = 16'000'000;
// Start-up of the crystal and lock of the PLL take well under 2 ms; at 16 MHz this is far more.
constexpr uint32_t kReadyPolls = 200'000;

bool WaitFor(Register& reg, uint32_t mask, uint32_t value) {
  for (uint32_t i = 0; i < kReadyPolls; ++i) {
    if ((reg & mask) == value) return true;
  }
  return false;
}

}  // namespace

bool RunningUnderQemu() { return Rcc().cr == 0; }

ClockTree ConfigureClocks(const PllSettings& pll) {
  if (RunningUnderQemu()) return kQemuClockTree;
  const ClockTree on_hsi{kHsiHz, kHsiHz, kHsiHz, kHsiHz, false, false};
  RccRegisters& rcc = Rcc();

  rcc.cr = rcc.cr | rcc::kCrHseOn;
  if (!WaitFor(rcc.cr, rcc::kCrHseReady, rcc::kCrHseReady)) {
    rcc.cr = rcc.cr & ~rcc::kCrHseOn;
    return on_hsi;
  }
  if (pll.voltage_scale1) {
    rcc.apb1enr = rcc.apb1enr | rcc::kApb1Pwr;
    (void)rcc.apb1enr;  // the enable takes effect two cycles later
    Pwr().cr = (Pwr().cr & ~pwr::kCrVosMask) | pwr::kCrVosScale1;
  }
  rcc.pllcfgr = rcc::Pllcfgr(pll.m, pll.n, pll.p, pll.q);
  rcc.cr = rcc.cr | rcc::kCrPllOn;
  if (!WaitFor(rcc.cr, rcc::kCrPllReady, rcc::kCrPllReady)) {
    rcc.cr = rcc.cr & ~(rcc::kCrPllOn | rcc::kCrHseOn);
    return on_hsi;
  }
  // Wait states first: the core must never run faster than the flash allows.
  FlashRegisters& flash = FlashInterface();
  flash.acr = (pll.flash_wait_states & flash::kAcrLatencyMask) | flash::kAcrPrefetch |
              flash::kAcrInstructionCache | flash::kAcrDataCache;
  (void)WaitFor(flash.acr, flash::kAcrLatencyMask, pll.flash_wait_states & flash::kAcrLatencyMask);
  // AHB /1, APB1 /2 (at most 50 MHz), APB2 /1.
  rcc.cfgr = (rcc.cfgr & ~(rcc::kCfgrHpreMask | rcc::kCfgrPpre1Mask | rcc::kCfgrPpre2Mask)) | rcc::kCfgrPpre1Div2;
  rcc.cfgr = (rcc.cfgr & ~rcc::kCfgrSwMask) | rcc::kCfgrSwPll;
  if (!WaitFor(rcc.cfgr, rcc::kCfgrSwsMask, rcc::kCfgrSwsPll)) return on_hsi;

  const uint32_t sysclk = pll.hse_hz / pll.m * pll.n / pll.p;
  return {sysclk, sysclk / 2, sysclk, sysclk, false, true};
}

}  // namespace magav::mcu::stm32f4
