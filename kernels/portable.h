/* portable.h: the dialect every kernel body is written in.
 * The same text compiles as C99 (backends/c) and as OpenCL C 1.2 (backends/opencl).
 * Promise: only IEEE-exact arithmetic (+ - * / sqrt, comparisons) reaches the hardware,
 * with contraction off, so that both compilers produce the same bits (DESIGN.md 2). */
#ifndef SL_PORTABLE_H
#define SL_PORTABLE_H

/* OpenCL C compilers define __OPENCL_C_VERSION__ (and drivers __OPENCL_VERSION__) */
#if defined(__OPENCL_C_VERSION__) || defined(__OPENCL_VERSION__)
#define SL_OPENCL_C 1
#endif

#ifdef SL_OPENCL_C
#pragma OPENCL FP_CONTRACT OFF
#ifdef SL_DOUBLE
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#endif
#define GLOBAL __global
#define CONST __constant
#define INLINE inline
typedef ulong sl_u64;
typedef uint sl_u32;
typedef int sl_i32;
/* compile-time switches: the host passes -DSL_CFG_<name>=value for exactly the modules in use */
#define CFG(name) (SL_CFG_##name)
#else
#include <stdint.h>
#include <math.h>
/* C: contraction is switched off by -ffp-contract=off (CMakeLists.txt) */
#define GLOBAL
#define CONST const
#define INLINE inline
typedef uint64_t sl_u64;
typedef uint32_t sl_u32;
typedef int32_t sl_i32;
typedef uint32_t uint;
/* the C backend reads the same switches from the parameter block at run time */
#define CFG(name) (P->name)
#endif

#ifdef SL_DOUBLE
typedef double REAL;
#define R(x) (x)
#define sl_sqrt(x) sqrt(x)
#define sl_fabs(x) fabs(x)
#else
typedef float REAL;
/* literal in working precision: write R(0.5), never R(1) (the suffix is pasted on) */
#define R(x) (x##f)
#ifdef SL_OPENCL_C
#define sl_sqrt(x) sqrt(x)
#define sl_fabs(x) fabs(x)
#else
#define sl_sqrt(x) sqrtf(x)
#define sl_fabs(x) fabsf(x)
#endif
#endif

#define sl_min(a, b) ((a) < (b) ? (a) : (b))
#define sl_max(a, b) ((a) > (b) ? (a) : (b))
/* finite test with IEEE operations only: inf - inf and NaN - NaN are NaN */
#define sl_isfinite(x) ((x) - (x) == R(0.0))

#endif
