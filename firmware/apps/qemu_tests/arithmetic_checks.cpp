// What bit-identity of the model between the host and the M4 rests on: correctly rounded IEEE double
// arithmetic (libgcc's soft-float here, SSE2 on x86-64) and 64-bit integer mixing. Expected values are
// the IEEE results (bit patterns from any IEEE machine) and the published SplitMix64 outputs for seed 0.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "check.h"
#include "magav/model/noise/random.h"
#include "tests.h"

namespace magav::apps {
namespace {

uint64_t Bits(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// Through volatile, so that the compiler cannot fold the operations at build time (on the host).
volatile double g_tenth = 0.1, g_fifth = 0.2, g_two = 2.0, g_one = 1.0, g_three = 3.0;

}  // namespace

void RunArithmeticChecks() {
  MAGAV_CHECK(Bits(g_tenth + g_fifth) == 0x3FD3333333333334ULL);
  MAGAV_CHECK(Bits(std::sqrt(g_two)) == 0x3FF6A09E667F3BCDULL);
  MAGAV_CHECK(Bits(g_one / g_three) == 0x3FD5555555555555ULL);
  MAGAV_CHECK(Bits(g_tenth * g_three) == 0x3FD3333333333334ULL);

  model::noise::SplitMix64 mix(0);
  MAGAV_CHECK(mix.Next() == 0xE220A8397B1DCDAFULL);
  MAGAV_CHECK(mix.Next() == 0x6E789E6AA1B965F4ULL);
  MAGAV_CHECK(mix.Next() == 0x06C45D188009454FULL);
}

}  // namespace magav::apps
