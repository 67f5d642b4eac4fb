#pragma once
// Double-double arithmetic and a compensated running sum in double (internal to magav_analysis):
// the exact-enough block prefixes of the batch suite, without long double.

#include <cmath>
#include <cstdint>

namespace magav::analysis::detail {

// hi + lo with |lo| <= half an ulp of hi: about 32 significant digits.
struct DoubleDouble {
  double hi = 0.0;
  double lo = 0.0;
};

// a + b = s + e exactly (Knuth), for any a, b.
inline DoubleDouble TwoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

inline DoubleDouble Add(DoubleDouble a, DoubleDouble b) {
  const DoubleDouble s = TwoSum(a.hi, b.hi);
  return TwoSum(s.hi, s.lo + (a.lo + b.lo));
}

inline DoubleDouble Negate(DoubleDouble a) { return {-a.hi, -a.lo}; }

inline DoubleDouble Subtract(DoubleDouble a, DoubleDouble b) { return Add(a, Negate(b)); }

// a * k for an integer k < 2^53 (exact in double): the product's rounding error from fma.
inline DoubleDouble MultiplyByCount(DoubleDouble a, uint64_t k) {
  const double kd = static_cast<double>(k);
  const double p = a.hi * kd;
  const double e = std::fma(a.hi, kd, -p);
  return TwoSum(p, e + a.lo * kd);
}

inline double ToDouble(DoubleDouble a) { return a.hi + a.lo; }

// Neumaier's running sum in double: the rounding error of every addition is kept in `error`.
struct RunningSum {
  double sum = 0.0;
  double error = 0.0;
  void Add(double x) {
    const double t = sum + x;
    error += std::fabs(sum) >= std::fabs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double Value() const { return sum + error; }
  DoubleDouble Exact() const { return TwoSum(sum, error); }
};

// The same for double-double terms (Neumaier on the high parts, the low parts added alongside).
struct RunningSumDD {
  RunningSum high;
  double low = 0.0;
  void Add(DoubleDouble x) {
    high.Add(x.hi);
    low += x.lo;
  }
  DoubleDouble Exact() const { return detail::Add(high.Exact(), DoubleDouble{low, 0.0}); }
};

}  // namespace magav::analysis::detail
