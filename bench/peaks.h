/* peaks.h: measured host limits for the roofline columns of the benchmark rows. They are what
 * this binary reaches with the project's flags (no contraction, no -march), not datasheet peaks. */
#ifndef SLUICE_BENCH_PEAKS_H
#define SLUICE_BENCH_PEAKS_H

#include <stddef.h>

typedef struct sl_host_peaks {
    int threads;                 /* OpenMP threads used */
    double copy_bytes_per_s;     /* a[i] = b[i] over arrays well above the last-level cache, read + write bytes counted (STREAM 'copy' convention), best of several repeats */
    double triad_bytes_per_s;    /* a[i] = b[i] + s * c[i], 3 arrays counted */
    double flops_f32_scalar;     /* separate mul and add (no FMA: the project forbids contraction), independent chains, scalar */
    double flops_f32_simd;       /* same with the widest SIMD this binary is compiled for (#pragma omp simd over enough independent accumulators) */
    double flops_f64_scalar, flops_f64_simd;
    size_t array_bytes;          /* size of each array used for the bandwidth test */
} sl_host_peaks;

/* Measures the host's copy/triad bandwidth and add+mul FLOP peaks with `threads` OpenMP threads
 * (0: the OpenMP default). Takes about one to two seconds. Returns 0, or -1 if memory ran out. */
int sl_host_peaks_measure(sl_host_peaks *p, int threads);

/* one-line description for logs, e.g. "copy 9.8 GB/s, triad ..., f32 add+mul 4.1 GFLOP/s scalar, 16 SIMD" */
void sl_host_peaks_describe(const sl_host_peaks *p, char *buf, size_t len);

#endif
