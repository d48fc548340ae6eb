/* peaks.c: host copy/triad bandwidth (STREAM conventions) and add+mul FLOP peaks, scalar and
 * SIMD, in float32 and float64, measured with the flags the solver is built with. */
#include "peaks.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#define MIB ((size_t)1 << 20)
#define BANDWIDTH_REPEATS 5
#define FLOP_REPEATS 5
#define FLOP_RUN_S 0.025    /* length of one timed FLOP run */
#define FLOP_CHAINS 12      /* independent mul+add chains per kernel: covers latency x ports */
#define FLOP_KERNELS 4      /* f32 and f64, scalar and SIMD */

/* The widest vector this translation unit may use (x86 macros; elsewhere assume 16 bytes). */
#if defined(__AVX512F__)
#define SIMD_BYTES 64
#elif defined(__AVX__)
#define SIMD_BYTES 32
#else
#define SIMD_BYTES 16
#endif

/* The copy loop has to stay plain loads and stores, as in the solver's kernels: compilers may turn
 * it into a memcpy call, which may use non-temporal stores. The scalar FLOP kernels have to stay
 * scalar: the vectorizers would pack their independent chains. Clang has no per-function switch
 * for that, so there each chain value is pinned to its own register (x86 only). */
#if defined(__clang__)
#define PLAIN_LOOPS __attribute__((no_builtin("memcpy")))
#define SCALAR_ONLY
#if defined(__x86_64__) || defined(__i386__)
#define KEEP_SCALAR(v) __asm__("" : "+x"(v))
#endif
#elif defined(__GNUC__)
#define PLAIN_LOOPS __attribute__((optimize("no-tree-loop-distribute-patterns")))
#define SCALAR_ONLY __attribute__((optimize("no-tree-vectorize", "no-tree-slp-vectorize")))
#else
#define PLAIN_LOOPS
#define SCALAR_ONLY
#endif
#ifndef KEEP_SCALAR
#define KEEP_SCALAR(v) ((void)0)
#endif

/* Unknown to the compiler, so that no FLOP loop can be folded or dropped. */
static volatile double flop_mul = 0.999, flop_add = 0.001;
static volatile double result_sink;

static double wall_s(void)
{
#ifdef _OPENMP
    return omp_get_wtime();
#else
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
#endif
}

static int default_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/* "491520K", "32M", "1024" -> bytes */
static size_t parse_cache_size(const char *s)
{
    char *end;
    unsigned long v = strtoul(s, &end, 10);
    switch (*end) {
    case 'K': return (size_t)v << 10;
    case 'M': return (size_t)v << 20;
    case 'G': return (size_t)v << 30;
    default: return (size_t)v;
    }
}

static int read_sysfs_line(const char *path, char *buf, size_t len)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    int ok = fgets(buf, (int)len, f) != NULL;
    fclose(f);
    return ok ? 0 : -1;
}

/* the size of cpu0's highest cache level, 0 if sysfs does not say */
static size_t sysfs_llc_bytes(void)
{
    const char *dir = "/sys/devices/system/cpu/cpu0/cache";
    int top_level = 0;
    size_t top_size = 0;
    for (int i = 0; i < 16; ++i) {
        char path[96], level[32], size[32];
        snprintf(path, sizeof(path), "%s/index%d/level", dir, i);
        if (read_sysfs_line(path, level, sizeof(level)) != 0) break;
        snprintf(path, sizeof(path), "%s/index%d/size", dir, i);
        if (read_sysfs_line(path, size, sizeof(size)) != 0) continue;
        int lv = atoi(level);
        size_t bytes = parse_cache_size(size);
        if (lv > top_level || (lv == top_level && bytes > top_size)) {
            top_level = lv;
            top_size = bytes;
        }
    }
    return top_size;
}

static size_t llc_bytes(void)
{
#ifdef _SC_LEVEL3_CACHE_SIZE
    long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
    if (l3 > 0) return (size_t)l3;
#endif
    return sysfs_llc_bytes();
}

static size_t bandwidth_array_bytes(void)
{
    size_t bytes = 8 * llc_bytes();
    if (bytes < 64 * MIB) bytes = 64 * MIB;
    if (bytes > 512 * MIB) bytes = 512 * MIB;
    return bytes;
}

/* ---- bandwidth ---- */

typedef struct stream_arrays {
    double *a, *b, *c;
    long n;
} stream_arrays;

static void arrays_free(stream_arrays *s)
{
    free(s->a);
    free(s->b);
    free(s->c);
}

static int arrays_alloc(stream_arrays *s, size_t bytes)
{
    void *a = NULL, *b = NULL, *c = NULL;
    int failed = posix_memalign(&a, 64, bytes) | posix_memalign(&b, 64, bytes) |
                 posix_memalign(&c, 64, bytes);
    s->a = a;
    s->b = b;
    s->c = c;
    s->n = (long)(bytes / sizeof(double));
    if (failed || !a || !b || !c) {
        arrays_free(s);
        return -1;
    }
    return 0;
}

/* Places each page with the thread that streams it later (same static schedule); returns the
 * number of threads the region actually ran with. */
static int arrays_first_touch(stream_arrays *s, int threads)
{
    double *a = s->a, *b = s->b, *c = s->c;
    long n = s->n;
    int ran = 1;
#pragma omp parallel num_threads(threads)
    {
#ifdef _OPENMP
#pragma omp master
        ran = omp_get_num_threads();
#endif
#pragma omp for schedule(static)
        for (long i = 0; i < n; ++i) {
            a[i] = 0.0;
            b[i] = 1.0;
            c[i] = 2.0;
        }
    }
    return ran;
}

PLAIN_LOOPS static double copy_s(const stream_arrays *s, int threads)
{
    double *restrict a = s->a;
    const double *restrict b = s->b;
    long n = s->n;
    double t0 = wall_s();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < n; ++i) a[i] = b[i];
    double t = wall_s() - t0;
    result_sink = a[n / 2];
    return t;
}

PLAIN_LOOPS static double triad_s(const stream_arrays *s, int threads)
{
    double *restrict a = s->a;
    const double *restrict b = s->b, *restrict c = s->c;
    const double scale = flop_mul;
    long n = s->n;
    double t0 = wall_s();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < n; ++i) a[i] = b[i] + scale * c[i];
    double t = wall_s() - t0;
    result_sink = a[n / 2];
    return t;
}

/* Best of the repeats, copy and triad taking turns: on a shared machine a noisy moment spoils one
 * repeat of each rather than every repeat of one. The same goes for the FLOP kernels. */
static void measure_bandwidth(sl_host_peaks *p, const stream_arrays *s, int threads)
{
    double best_copy = 1e300, best_triad = 1e300;
    for (int r = 0; r < BANDWIDTH_REPEATS; ++r) {
        double t = copy_s(s, threads);
        if (t < best_copy) best_copy = t;
        t = triad_s(s, threads);
        if (t < best_triad) best_triad = t;
    }
    double array_bytes = (double)s->n * sizeof(double);
    p->copy_bytes_per_s = 2.0 * array_bytes / best_copy;
    p->triad_bytes_per_s = 3.0 * array_bytes / best_triad;
}

/* ---- FLOPs: every chain is x = x * m + a, one mul and one add, converging to 1 ---- */

SCALAR_ONLY static double chains_f32_scalar(long iters)
{
    const float m = (float)flop_mul, a = (float)flop_add;
    float x[FLOP_CHAINS];
    for (int k = 0; k < FLOP_CHAINS; ++k) x[k] = (float)k;
    for (long it = 0; it < iters; ++it)
        for (int k = 0; k < FLOP_CHAINS; ++k) {
            x[k] = x[k] * m + a;
            KEEP_SCALAR(x[k]);
        }
    double sum = 0.0;
    for (int k = 0; k < FLOP_CHAINS; ++k) sum += x[k];
    return sum;
}

SCALAR_ONLY static double chains_f64_scalar(long iters)
{
    const double m = flop_mul, a = flop_add;
    double x[FLOP_CHAINS];
    for (int k = 0; k < FLOP_CHAINS; ++k) x[k] = (double)k;
    for (long it = 0; it < iters; ++it)
        for (int k = 0; k < FLOP_CHAINS; ++k) {
            x[k] = x[k] * m + a;
            KEEP_SCALAR(x[k]);
        }
    double sum = 0.0;
    for (int k = 0; k < FLOP_CHAINS; ++k) sum += x[k];
    return sum;
}

#define LANES_F32 (FLOP_CHAINS * SIMD_BYTES / 4)
#define LANES_F64 (FLOP_CHAINS * SIMD_BYTES / 8)

static double chains_f32_simd(long iters)
{
    const float m = (float)flop_mul, a = (float)flop_add;
    float x[LANES_F32];
    for (int k = 0; k < LANES_F32; ++k) x[k] = (float)k;
    for (long it = 0; it < iters; ++it) {
#pragma omp simd
        for (int k = 0; k < LANES_F32; ++k) x[k] = x[k] * m + a;
    }
    double sum = 0.0;
    for (int k = 0; k < LANES_F32; ++k) sum += x[k];
    return sum;
}

static double chains_f64_simd(long iters)
{
    const double m = flop_mul, a = flop_add;
    double x[LANES_F64];
    for (int k = 0; k < LANES_F64; ++k) x[k] = (double)k;
    for (long it = 0; it < iters; ++it) {
#pragma omp simd
        for (int k = 0; k < LANES_F64; ++k) x[k] = x[k] * m + a;
    }
    double sum = 0.0;
    for (int k = 0; k < LANES_F64; ++k) sum += x[k];
    return sum;
}

typedef struct flop_kernel {
    double (*run)(long iters);
    int chains;          /* scalar values updated per iteration */
} flop_kernel;

/* wall time of `iters` iterations of the kernel on every thread at once */
static double flop_run_s(flop_kernel k, long iters, int threads)
{
    double sum = 0.0;
    double t0 = wall_s();
#pragma omp parallel num_threads(threads) reduction(+ : sum)
    sum += k.run(iters);
    double t = wall_s() - t0;
    result_sink = sum;
    return t;
}

/* iterations for one run of about FLOP_RUN_S */
static long calibrated_iters(flop_kernel k, int threads)
{
    long iters = 1 << 12;
    double t;
    while ((t = flop_run_s(k, iters, threads)) < 0.01) iters *= 2;
    return (long)((double)iters * FLOP_RUN_S / t) + 1;
}

static void best_flops_per_s(const flop_kernel *kernels, int threads, double *rates)
{
    long iters[FLOP_KERNELS];
    double best[FLOP_KERNELS];
    for (int i = 0; i < FLOP_KERNELS; ++i) {
        iters[i] = calibrated_iters(kernels[i], threads);
        best[i] = 1e300;
    }
    for (int r = 0; r < FLOP_REPEATS; ++r)
        for (int i = 0; i < FLOP_KERNELS; ++i) {
            double t = flop_run_s(kernels[i], iters[i], threads);
            if (t < best[i]) best[i] = t;
        }
    for (int i = 0; i < FLOP_KERNELS; ++i)
        rates[i] = 2.0 * kernels[i].chains * (double)iters[i] * threads / best[i];
}

int sl_host_peaks_measure(sl_host_peaks *p, int threads)
{
    memset(p, 0, sizeof(*p));
    if (threads <= 0) threads = default_threads();
    stream_arrays s;
    p->array_bytes = bandwidth_array_bytes();
    if (arrays_alloc(&s, p->array_bytes) != 0) return -1;
    p->threads = threads = arrays_first_touch(&s, threads);
    measure_bandwidth(p, &s, threads);
    arrays_free(&s);

    const flop_kernel kernels[FLOP_KERNELS] = {
        {chains_f32_scalar, FLOP_CHAINS}, {chains_f32_simd, LANES_F32},
        {chains_f64_scalar, FLOP_CHAINS}, {chains_f64_simd, LANES_F64}};
    double rates[FLOP_KERNELS];
    best_flops_per_s(kernels, threads, rates);
    p->flops_f32_scalar = rates[0];
    p->flops_f32_simd = rates[1];
    p->flops_f64_scalar = rates[2];
    p->flops_f64_simd = rates[3];
    return 0;
}

void sl_host_peaks_describe(const sl_host_peaks *p, char *buf, size_t len)
{
    snprintf(buf, len,
             "copy %.3g GB/s, triad %.3g GB/s, f32 add+mul %.3g GFLOP/s scalar, %.3g SIMD, "
             "f64 %.3g scalar, %.3g SIMD (%d threads, %zu MiB arrays, %d-byte vectors)",
             1e-9 * p->copy_bytes_per_s, 1e-9 * p->triad_bytes_per_s, 1e-9 * p->flops_f32_scalar,
             1e-9 * p->flops_f32_simd, 1e-9 * p->flops_f64_scalar, 1e-9 * p->flops_f64_simd,
             p->threads, p->array_bytes / MIB, SIMD_BYTES);
}
