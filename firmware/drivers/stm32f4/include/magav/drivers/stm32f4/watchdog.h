// The independent watchdog (IWDG, LSI ~32 kHz): once started it cannot be stopped; the main loop feeds it
// every pass, so a hung loop resets the MCU within the timeout.
#pragma once

#include <cstdint>

namespace magav::drivers::stm32f4 {

class Watchdog {
 public:
  // timeout_ms: 1..4095 (prescaler /32: one count per ~1 ms of LSI; the LSI varies 17..47 kHz, so the real
  // timeout lies between ~0.7x and ~1.9x). false: out of range or the IWDG did not take the settings.
  static bool Start(uint32_t timeout_ms);
  static void Feed();
  // The last reset came from the watchdog (and clears the reset flags).
  static bool TookLastReset();
};

}  // namespace magav::drivers::stm32f4
