#pragma once
// Noise identification for a whole suite: IdentifyAlpha (noise_identification.h) at many (m, dmax)
// pairs, on several threads, sharing the work that pairs have in common. Every result equals
// IdentifyAlpha(y, m, dmax) bit for bit, for any thread count:
//  - the block averages of the longest gap-free run are made once per m, exactly as IdentifyAlpha
//    makes them (so IdentifyAlpha(averages, 1, dmax) is IdentifyAlpha(y, m, dmax));
//  - the B1 fall-back (fewer than kMinLag1Points averages) does not depend on dmax: one call per m;
//  - the lag-1 method differences while delta >= 0.25 and d < dmax, so a dmax = 2 result that
//    failed, stopped before d = 2, or has raw > -4.5 (delta < 0.25) is the dmax = 3 result too.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "magav/analysis/noise_identification.h"

namespace magav::analysis {

using AlphaKey = std::pair<uint64_t, int>;  // (m, dmax)

std::map<AlphaKey, std::optional<AlphaEstimate>> IdentifyAlphas(std::span<const double> y,
                                                                std::span<const AlphaKey> wanted,
                                                                unsigned threads);

}  // namespace magav::analysis
