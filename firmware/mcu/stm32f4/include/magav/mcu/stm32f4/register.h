// Memory-mapped registers as structs: one volatile 32-bit word per register, offsets checked against the
// reference manuals (RM0383 for the F411, RM0090 for the F405) with static_assert in each header.
#pragma once

#include <cstddef>
#include <cstdint>

namespace magav::mcu::stm32f4 {

using Register = volatile uint32_t;

// The peripheral at a fixed address. Not constexpr (an integer-to-pointer cast), but folded by the compiler.
template <typename Registers>
inline Registers& At(uintptr_t address) {
  return *reinterpret_cast<Registers*>(address);
}

}  // namespace magav::mcu::stm32f4
