// ARM semihosting (the "bkpt 0xAB" calls of ARM's semihosting spec v2): text to the host and an exit status.
// Only for images run under QEMU with -semihosting-config enable=on,target=native (or a debugger): without
// one the breakpoint faults, so this stays out of the board images.
#pragma once

#include <cstdint>

namespace magav::apps::semihosting {

inline constexpr uint32_t kSysWrite0 = 0x04;
inline constexpr uint32_t kSysExitExtended = 0x20;
inline constexpr uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

inline uint32_t Call(uint32_t operation, const void* argument) {
  register uint32_t r0 __asm("r0") = operation;
  register const void* r1 __asm("r1") = argument;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void Write(const char* text) { (void)Call(kSysWrite0, text); }

// QEMU's exit status becomes `code`.
[[noreturn]] inline void Exit(uint32_t code) {
  const uint32_t block[2] = {kApplicationExit, code};
  (void)Call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace magav::apps::semihosting
