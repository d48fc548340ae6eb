/* sl_math.h: the transcendental functions kernels may use, written once with IEEE-exact
 * operations only, so that C and OpenCL give the same bits (DESIGN.md 2: libm and OpenCL
 * built-ins differ in the last bit). Accuracy is stated per function and tested. */
#ifndef SL_MATH_H
#define SL_MATH_H
#include "portable.h"

/* a^(1/7) for a > 0 near 1 (|a - 1| < 0.5): first-order guess then four Newton steps on y^7 = a.
 * Relative error below 2 ulp in that range. Used by the hydrostatic density of eq 3.14. */
static INLINE REAL sl_root7(REAL a)
{
    REAL y = R(1.0) + (a - R(1.0)) / R(7.0);
    for (int k = 0; k < 4; k++) {
        REAL y2 = y * y;
        REAL y6 = y2 * y2 * y2;
        y = (R(6.0) * y + a / y6) / R(7.0);
    }
    return y;
}

/* (1 + x)^(1/7) - 1 without cancellation. For |x| <= 0.05 (every hydrostatic density
 * difference across one kernel support of a weakly-compressible fluid) the binomial series to
 * x^5, whose first dropped term is below 3e-8 of the result; beyond it, sl_root7. */
static INLINE int sl_root7m1_series_ok(REAL x) { return !(x > R(0.05) || x < R(-0.05)); }
/* the series alone (the value of sl_root7m1 where sl_root7m1_series_ok) */
static INLINE REAL sl_root7m1_series(REAL x)
{
    const REAL c1 = R(0.14285714285714285), c2 = R(-0.061224489795918366);
    const REAL c3 = R(0.037900874635568516), c4 = R(-0.027072053311120366);
    const REAL c5 = R(0.020884155411435712);
    return x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * c5))));
}
static INLINE REAL sl_root7m1(REAL x)
{
    if (!sl_root7m1_series_ok(x)) return sl_root7(R(1.0) + x) - R(1.0);
    return sl_root7m1_series(x);
}

/* 2^k for integer k in [-126, 127] (float) or [-1022, 1023] (double), by repeated squaring. */
static INLINE REAL sl_pow2i(int k)
{
    REAL base = k < 0 ? R(0.5) : R(2.0);
    int m = k < 0 ? -k : k;
    REAL r = R(1.0);
    while (m > 0) {
        if (m & 1) r = r * base;
        base = base * base;
        m >>= 1;
    }
    return r;
}

/* e^x: x = k ln2 + r with |r| <= ln2/2, Taylor series of e^r to degree 12, times 2^k.
 * Relative error below 4 ulp; returns 0 below -87 (float) / -700 (double), clamps above. */
static INLINE REAL sl_exp(REAL x)
{
#ifdef SL_DOUBLE
    const REAL lo_cut = R(-700.0), hi_cut = R(700.0);
#else
    const REAL lo_cut = R(-87.0), hi_cut = R(88.0);
#endif
    if (!(x == x)) return x;                       /* NaN (the int conversion below needs a number) */
    if (x < lo_cut) return R(0.0);
    if (x > hi_cut) x = hi_cut;
    const REAL inv_ln2 = R(1.4426950408889634);
    const REAL ln2_hi = R(0.693145751953125);     /* 16 significant bits: k * ln2_hi exact */
    const REAL ln2_lo = R(1.4286068203094172e-06);
    REAL t = x * inv_ln2;
    int k = (int)(t < R(0.0) ? t - R(0.5) : t + R(0.5));
    REAL r = (x - (REAL)k * ln2_hi) - (REAL)k * ln2_lo;
    REAL s = R(1.0);
    for (int j = 12; j >= 1; j--) s = R(1.0) + s * r / (REAL)j;
    /* split the scale so that 2^k never overflows before the product does */
    int k1 = k / 2;
    return s * sl_pow2i(k1) * sl_pow2i(k - k1);
}

/* natural logarithm of x > 0 (x = 0 gives -inf; negative x and NaN give NaN): x = 2^k f with
 * f in [sqrt(1/2), sqrt(2)) found by exact scalings, then ln f = 2 atanh(s), s = (f-1)/(f+1),
 * |s| < 0.172, by its odd series (to s^23 in double, s^13 in float); k ln 2 in two parts.
 * Relative error below 4 ulp away from x = 1, absolute below 2 ulp near it. */
static INLINE REAL sl_log(REAL x)
{
    if (!(x > R(0.0))) return x == R(0.0) ? -SL_INF : (x - x) / (x - x);
    if (x - x != R(0.0)) return x;                 /* +inf */
    int k = 0;
    REAL f = x;
    while (f >= R(65536.0)) { f = f * R(1.52587890625e-05); k += 16; }
    while (f < R(1.52587890625e-05)) { f = f * R(65536.0); k -= 16; }
    while (f >= R(1.4142135623730951)) { f = f * R(0.5); k += 1; }
    while (f < R(0.70710678118654757)) { f = f * R(2.0); k -= 1; }
    REAL s = (f - R(1.0)) / (f + R(1.0));
    REAL s2 = s * s;
#ifdef SL_DOUBLE
    const int terms = 12;
#else
    const int terms = 7;
#endif
    REAL sum = R(0.0);
    for (int j = terms - 1; j >= 0; j--) sum = R(1.0) / (REAL)(2 * j + 1) + s2 * sum;
    const REAL ln2_hi = R(0.693145751953125);
    const REAL ln2_lo = R(1.4286068203094172e-06);
    return ((REAL)k * ln2_hi + R(2.0) * s * sum) + (REAL)k * ln2_lo;
}

/* x^y for x > 0 as e^(y ln x); x = 0 gives 0 for y > 0 and +inf for y < 0. */
static INLINE REAL sl_pow(REAL x, REAL y)
{
    if (y == R(0.0)) return R(1.0);
    if (x == R(0.0)) return y > R(0.0) ? R(0.0) : SL_INF;
    return sl_exp(y * sl_log(x));
}

#endif
