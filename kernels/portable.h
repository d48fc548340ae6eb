/* portable.h: the dialect every kernel body is written in.
 * The same text compiles as C99 (backends/c), as OpenCL C 1.2 (backends/opencl) and as CUDA C++
 * (backends/cuda, nvcc with --fmad=false and IEEE division and square root).
 * Promise: only IEEE-exact arithmetic (+ - * / sqrt, comparisons) reaches the hardware,
 * with contraction off, so that both compilers produce the same bits (DESIGN.md 2). */
#ifndef SL_PORTABLE_H
#define SL_PORTABLE_H

/* OpenCL C compilers define __OPENCL_C_VERSION__ (and drivers __OPENCL_VERSION__) */
#if defined(__OPENCL_C_VERSION__) || defined(__OPENCL_VERSION__)
#define SL_OPENCL_C 1
#endif

/* nvcc (device and host passes) defines __CUDACC__ */
#if defined(__CUDACC__) && !defined(SL_OPENCL_C)
#define SL_CUDA_C 1
#endif

/* Entry points (the kernels/ .cl files) are written once for OpenCL and CUDA:
 *   SL_KERNEL name(args) { uint i = SL_GID; ... }   */
#ifdef SL_OPENCL_C
#define SL_KERNEL __kernel void
#define SL_GID ((uint)get_global_id(0))
#elif defined(SL_CUDA_C)
/* static: the float32 and float64 objects each hold their own copy */
#define SL_KERNEL static __global__ void
#define SL_GID ((uint)(blockIdx.x * blockDim.x + threadIdx.x))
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
#elif defined(SL_CUDA_C)
#include <stdint.h>
#include <math.h>
/* CUDA: contraction is switched off by --fmad=false (backends/cuda/CMakeLists.txt) */
#define GLOBAL
#define CONST const
#define INLINE __device__ inline
typedef uint64_t sl_u64;
typedef uint32_t sl_u32;
typedef int32_t sl_i32;
typedef uint32_t uint;
/* like the C backend, CUDA reads the switches from the parameter block (uniform branches) */
#define CFG(name) (P->name)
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
#else   /* C and CUDA */
#define sl_sqrt(x) sqrtf(x)
#define sl_fabs(x) fabsf(x)
#endif
#endif

/* +infinity in working precision (INFINITY exists in C99, OpenCL C and CUDA) */
#define SL_INF ((REAL)INFINITY)
/* atomic increment of a 32-bit counter, returning the old value (only the counting sort uses it,
 * and its result does not depend on the order the increments happen in) */
#ifdef SL_OPENCL_C
#define SL_ATOMIC_U32 volatile uint
#define sl_atomic_inc(p) atomic_inc(p)
#elif defined(SL_CUDA_C)
#define SL_ATOMIC_U32 sl_u32
#define sl_atomic_inc(p) atomicAdd((p), 1u)
#else
#define SL_ATOMIC_U32 sl_u32
#define sl_atomic_inc(p) __atomic_fetch_add((p), 1u, __ATOMIC_RELAXED)
#endif

/* a loop the C compiler should vectorise (OpenMP simd; it has no sums across iterations). gcc
 * only: clang (the fuzzer's build) cannot vectorise these loops and warns for each */
#if !defined(SL_OPENCL_C) && !defined(SL_CUDA_C) && defined(_OPENMP) && !defined(__clang__)
#define SL_SIMD _Pragma("omp simd")
#else
#define SL_SIMD
#endif
/* a function that must be inlined for such a loop to vectorise */
#if !defined(SL_OPENCL_C) && !defined(SL_CUDA_C) && defined(__GNUC__)
#define SL_FLATTEN __attribute__((always_inline)) INLINE
#else
#define SL_FLATTEN INLINE
#endif

#define sl_min(a, b) ((a) < (b) ? (a) : (b))
#define sl_max(a, b) ((a) > (b) ? (a) : (b))
/* finite test with IEEE operations only: inf - inf and NaN - NaN are NaN */
#define sl_isfinite(x) ((x) - (x) == R(0.0))

#endif
