#include "magav/drivers/stm32f4/watchdog.h"

#include "magav/mcu/stm32f4/iwdg.h"
#include "magav/mcu/stm32f4/rcc.h"

namespace magav::drivers::stm32f4 {

namespace iwdg = mcu::stm32f4::iwdg;
namespace rcc = mcu::stm32f4::rcc;

bool Watchdog::Start(uint32_t timeout_ms) {
  if (timeout_ms == 0 || timeout_ms > 4095) return false;
  mcu::stm32f4::IwdgRegisters& dog = mcu::stm32f4::Iwdg();
  dog.kr = iwdg::kKeyStart;  // also starts the LSI
  dog.kr = iwdg::kKeyUnlock;
  dog.pr = 3;  // /32
  dog.rlr = timeout_ms;
  // The update crosses into the LSI domain: a few LSI cycles (bounded wait).
  bool updated = false;
  for (uint32_t i = 0; i < 100'000 && !updated; ++i) updated = (dog.sr & iwdg::kSrUpdating) == 0;
  dog.kr = iwdg::kKeyReload;
  return updated;
}

void Watchdog::Feed() { mcu::stm32f4::Iwdg().kr = iwdg::kKeyReload; }

bool Watchdog::TookLastReset() {
  mcu::stm32f4::RccRegisters& r = mcu::stm32f4::Rcc();
  const bool by_watchdog = (r.csr & rcc::kCsrIwdgReset) != 0;
  r.csr = r.csr | rcc::kCsrRemoveFlags;
  return by_watchdog;
}

}  // namespace magav::drivers::stm32f4
