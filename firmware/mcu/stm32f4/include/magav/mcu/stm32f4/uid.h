// The 96-bit unique device ID (RM0383 section 24.1), read as 12 bytes (little-endian words).
#pragma once

#include <cstdint>

#include "magav/mcu/stm32f4/register.h"

namespace magav::mcu::stm32f4 {

inline constexpr uintptr_t kUniqueIdAddress = 0x1FFF7A10;

inline void ReadUniqueId(uint8_t out[12]) {
  const volatile uint8_t* id = reinterpret_cast<const volatile uint8_t*>(kUniqueIdAddress);
  for (int i = 0; i < 12; ++i) out[i] = id[i];
}

}  // namespace magav::mcu::stm32f4
