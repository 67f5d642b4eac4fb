// What the MCU must know about the board around the CPLD that the CPLD cannot tell it: the scale of the
// excitation DAC. (The counter clock f_clk is read from the CPLD's CLOCK_HZ register instead.)
#pragma once

#include <cstdint>

namespace magav::cpld {

struct CpldBoardConstants {
  // Peak excitation field H_m (as mu0*H, nT) per DAC code: set by the DAC's reference, the current-source
  // resistor and the coil constant. The default, a power of two fraction, makes round amplitudes exact codes:
  // 200,000 nT = code 6400.
  double amplitude_nt_per_code = 31.25;
  // The highest code the current source can follow without clipping (the DAC itself is 16 bits).
  uint16_t max_amplitude_code = 64000;  // 2,000,000 nT with the default scale
};

}  // namespace magav::cpld
