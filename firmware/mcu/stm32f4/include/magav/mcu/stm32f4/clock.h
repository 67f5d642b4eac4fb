// The clock tree: HSE -> PLL -> SYSCLK, bus prescalers and flash wait states, or nothing under QEMU, whose
// STM32 model has no RCC (it reads as zero) and fixed peripheral clocks.
#pragma once

#include <cstdint>

namespace magav::mcu::stm32f4 {

struct PllSettings {
  uint32_t hse_hz;
  uint32_t m, n, p, q;          // f_vco = hse / m * n; SYSCLK = f_vco / p; USB = f_vco / q
  uint32_t flash_wait_states;
  bool voltage_scale1;          // F411: needed above 84 MHz
};

// Black Pill (F411CE, 25 MHz crystal): 96 MHz core, 48 MHz USB, flash 3 WS, APB1 48 MHz, APB2 96 MHz.
inline constexpr PllSettings kBlackPillPll{25'000'000, 25, 192, 2, 4, 3, true};

struct ClockTree {
  uint32_t sysclk_hz;
  uint32_t apb1_hz;
  uint32_t apb2_hz;
  uint32_t apb1_timer_hz;  // TIM2..5: twice APB1 when APB1 is divided
  bool emulated;           // QEMU: RCC absent, clocks as QEMU's models have them
  bool on_hse;             // false: the crystal did not start, running on HSI 16 MHz
};

// RCC_CR reads 0 under QEMU; on silicon HSION/HSIRDY are set out of reset.
bool RunningUnderQemu();

// Starts HSE, the PLL, the wait states and switches SYSCLK over, with bounded waits: if the crystal or the
// PLL does not come up the core stays on HSI (on_hse = false). Under QEMU it touches nothing.
ClockTree ConfigureClocks(const PllSettings& pll);

// The clocks of QEMU's STM32F405 models: SYSCLK 168 MHz, timers counting at 1 GHz of virtual time.
inline constexpr ClockTree kQemuClockTree{168'000'000, 42'000'000, 84'000'000, 1'000'000'000, true, false};

}  // namespace magav::mcu::stm32f4
