/* cuda_backend.cu: the CUDA backend. The entry points are the kernels/ .cl files themselves, compiled by
 * nvcc through kernels/portable.h (SL_KERNEL, SL_GID): no physics is written here. This file
 * owns one device buffer per field, launches the stage kernels on one stream, sorts with CUB's
 * radix sort (the (cell, id) keys are unique, so any correct sort gives the one canonical order
 * of the other backends) and checks every CUDA call and launch, naming the kernel.
 * Compiled twice, with REAL = float (suffix _f32) and REAL = double (suffix _f64); nvcc runs with
 * --fmad=false, -prec-div=true, -prec-sqrt=true and -ftz=false (backends/cuda/CMakeLists.txt). */
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cuda_runtime.h>
#include <cub/device/device_radix_sort.cuh>
extern "C" {
#include "sluice/backend.h"
#include "staging.h"
#include "fault.h"
}
#include "cuda_check.h"
#include "cells.cl"
#include "fluid.cl"
#include "integrate.cl"
#include "reduce.cl"

#define SL_CAT2(a, b) a##_##b
#define SL_CAT(a, b) SL_CAT2(a, b)
#define SL_CNAME(name) SL_CAT(name, SL_CNAME_SUFFIX)


enum { K_CELL_KEYS, K_GATHER_REAL, K_GATHER_U32, K_CELL_RANGES, K_COUNT_NB, K_EOS,
       K_MDBC, K_STRAIN_RATE, K_FORCES, K_PREDICT, K_CORRECT, K_VERLET, K_MIN_CHUNK, K_HEALTH,
       K_BODY_SLOTS, K_BODY_SUM, K_BODY_PLACE, K_VLIST_BUILD, K_VLIST_DRIFT, K_MAX_U32, K_SHIFT_GRADIENT,
       K_SHIFT_DISPLACEMENT, K_SHIFT_DENSITY, K_SHIFT_APPLY, K_FLUID_SUM, K_LAMINAR_FACTOR, K_COUNT };
static const char *const kernel_names[K_COUNT] = {
    "cell_keys", "gather_real", "gather_u32", "cell_ranges", "count_neighbours",
    "eos", "mdbc", "strain_rate", "fluid_forces", "sym_predict", "sym_correct", "verlet",
    "min_chunk", "health_chunk", "body_slots", "body_sum", "body_place", "vlist_build",
    "vlist_drift_chunk", "max_u32_chunk", "shift_gradient", "shift_displacement", "shift_density", "shift_apply",
    "fluid_sum_chunk", "laminar_factor"};

typedef struct custate {
    int device;
    cudaStream_t stream;
    size_t n, ncells, nchunks;
    int block[K_COUNT];       /* threads per block, from the occupancy query of each kernel */
    int sync_each;            /* SLUICE_CUDA_SYNC=1: wait after every launch (exact fault site) */
    const char *last;         /* the kernel launched last, named by errors found at a sync */
    char since[96];           /* "the stream (last kernel launched: ...)" for those errors */
    sl_params *params;
    REAL *f[SL_F_COUNT], *backup[SL_F_SORTED_COUNT];
    sl_u32 *u[SL_U_COUNT], *ubackup[SL_U_COUNT];
    sl_u64 *key, *key_sorted;
    sl_u32 *perm, *perm_sorted, *cbeg, *cend, *utmp;
    REAL *tmp, *chunk_real;
    sl_i32 *chunk_first, *chunk_code;
    sl_u32 *nb_count, *nb_sum, *nb_sq;
    void *sort_temp;
    size_t sort_temp_bytes;
    int sort_end_bit;         /* keys are (cell << 32 | id): 32 + bits of the cell count */
    size_t nb, np;            /* rigid bodies and body particles (the last np ids) */
    sl_u32 *bfirst, *slot;    /* allocated only when nb > 0 */
    REAL *r0x, *r0y, *r0z, *bstate, *bsums;
    sl_u32 *vlist, *vcount, *chunk_u32;   /* the Verlet list (model.verlet_list) */
    REAL *vref[3];            /* positions at its build */
    int vl_ok;                /* built since the last sort, upload, id/kind write, restore */
} custate;

/* every operation first makes the backend's device current (another backend in the process,
 * or another thread, may have changed it); a no-op when it already is */
static custate *S(sl_backend *b)
{
    custate *s = (custate *)b->impl;
    cudaSetDevice(s->device);
    return s;
}

template <typename K> static int pick_block(K kernel)
{
    int grid = 0, block = 0;
    if (cudaOccupancyMaxPotentialBlockSize(&grid, &block, kernel, 0, 256) != cudaSuccess ||
        block <= 0)
        block = 128;
    return block;
}

static void pick_blocks(custate *s)
{
    s->block[K_CELL_KEYS] = pick_block(cell_keys);
    s->block[K_GATHER_REAL] = pick_block(gather_real);
    s->block[K_GATHER_U32] = pick_block(gather_u32);
    s->block[K_CELL_RANGES] = pick_block(cell_ranges);
    s->block[K_COUNT_NB] = pick_block(count_neighbours);
    s->block[K_EOS] = pick_block(eos);
    s->block[K_MDBC] = pick_block(mdbc);
    s->block[K_STRAIN_RATE] = pick_block(strain_rate);
    s->block[K_FORCES] = pick_block(fluid_forces);
    s->block[K_LAMINAR_FACTOR] = pick_block(laminar_factor);
    s->block[K_PREDICT] = pick_block(sym_predict);
    s->block[K_CORRECT] = pick_block(sym_correct);
    s->block[K_VERLET] = pick_block(verlet);
    s->block[K_MIN_CHUNK] = pick_block(min_chunk);
    s->block[K_FLUID_SUM] = pick_block(fluid_sum_chunk);
    s->block[K_HEALTH] = pick_block(health_chunk);
    s->block[K_BODY_SLOTS] = pick_block(body_slots);
    s->block[K_BODY_SUM] = pick_block(body_sum);
    s->block[K_BODY_PLACE] = pick_block(body_place);
    s->block[K_VLIST_BUILD] = pick_block(vlist_build);
    s->block[K_VLIST_DRIFT] = pick_block(vlist_drift_chunk);
    s->block[K_MAX_U32] = pick_block(max_u32_chunk);
    s->block[K_SHIFT_GRADIENT] = pick_block(shift_gradient);
    s->block[K_SHIFT_DISPLACEMENT] = pick_block(shift_displacement);
    s->block[K_SHIFT_DENSITY] = pick_block(shift_density);
    s->block[K_SHIFT_APPLY] = pick_block(shift_apply);
}

static int after_launch(custate *s, int kid, char *err, size_t errlen)
{
    s->last = kernel_names[kid];
    SL_CU(cudaGetLastError(), kernel_names[kid]);
    if (sl_fault_launch(kernel_names[kid])) {
        sl_cufail(err, errlen, cudaErrorLaunchFailure, "kernel launch", kernel_names[kid]);
        size_t used = strlen(err);
        snprintf(err + used, errlen - used, "%s", SL_FAULT_NOTE);
        return -1;
    }
    if (s->sync_each) SL_CU(cudaStreamSynchronize(s->stream), kernel_names[kid]);
    return 0;
}

/* one work-item per index below count, as the OpenCL NDRange */
#define SL_LAUNCH(s, kid, kernel, count, ...)                                                \
    do {                                                                                   \
        unsigned c_ = (unsigned)(count);                                                   \
        if (c_ == 0) break;                                                                \
        int b_ = (s)->block[kid];                                                          \
        kernel<<<(c_ + (unsigned)b_ - 1) / (unsigned)b_, b_, 0, (s)->stream>>>(__VA_ARGS__); \
        if (after_launch((s), (kid), err, errlen)) return -1;                              \
    } while (0)

/* errors of earlier asynchronous work surface at the next synchronising call */
static const char *since(custate *s)
{
    snprintf(s->since, sizeof(s->since), "the stream (last kernel launched: %s)",
             s->last ? s->last : "none");
    return s->since;
}

static int to_host(custate *s, void *dst, const void *src, size_t bytes, char *err, size_t errlen)
{
    SL_CU(cudaMemcpyAsync(dst, src, bytes, cudaMemcpyDeviceToHost, s->stream), since(s));
    SL_CU(cudaStreamSynchronize(s->stream), since(s));
    return 0;
}

static int to_device(custate *s, void *dst, const void *src, size_t bytes, char *err,
                     size_t errlen)
{
    SL_CU(cudaMemcpyAsync(dst, src, bytes, cudaMemcpyHostToDevice, s->stream), since(s));
    SL_CU(cudaStreamSynchronize(s->stream), since(s));
    return 0;
}

static int cu_upload(sl_backend *b, const sl_particles *pt, char *err, size_t errlen)
{
    S(b)->vl_ok = 0;
    return sl_stage_upload(b, pt, err, errlen);
}

static int cu_download(sl_backend *b, sl_particles *pt, char *err, size_t errlen)
{
    return sl_stage_download(b, pt, err, errlen);
}

static int cu_read_field(sl_backend *b, sl_field f, void *dst, char *err, size_t errlen)
{
    custate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "CUDA backend: field %s not allocated", sl_field_name(f));
        return -1;
    }
    return to_host(s, dst, s->f[f], s->n * sizeof(REAL), err, errlen);
}

static int cu_write_field(sl_backend *b, sl_field f, const void *src, char *err, size_t errlen)
{
    custate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "CUDA backend: field %s not allocated", sl_field_name(f));
        return -1;
    }
    return to_device(s, s->f[f], src, s->n * sizeof(REAL), err, errlen);
}

static int cu_read_ufield(sl_backend *b, sl_ufield f, uint32_t *dst, char *err, size_t errlen)
{
    custate *s = S(b);
    return to_host(s, dst, s->u[f], s->n * 4, err, errlen);
}

static int cu_write_ufield(sl_backend *b, sl_ufield f, const uint32_t *src, char *err,
                          size_t errlen)
{
    custate *s = S(b);
    s->vl_ok = 0;
    return to_device(s, s->u[f], src, s->n * 4, err, errlen);
}

template <typename T> static void swap_ptr(T **a, T **b)
{
    T *t = *a;
    *a = *b;
    *b = t;
}

static int cu_sort(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n, nc = (uint)s->ncells;
    REAL **f = s->f;
    s->vl_ok = 0;
    SL_LAUNCH(s, K_CELL_KEYS, cell_keys, n, s->params, n, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
              s->u[SL_U_ID], s->key, s->perm);
    size_t bytes = s->sort_temp_bytes;
    SL_CU(cub::DeviceRadixSort::SortPairs(s->sort_temp, bytes, s->key, s->key_sorted, s->perm,
                                          s->perm_sorted, (int)n, 0, s->sort_end_bit, s->stream),
          "the cell sort");
    s->last = "cub::DeviceRadixSort::SortPairs";
    for (int a = 0; a < SL_F_SORTED_COUNT; a++) {
        if (!f[a]) continue;
        SL_LAUNCH(s, K_GATHER_REAL, gather_real, n, n, s->perm_sorted, f[a], s->tmp);
        swap_ptr(&f[a], &s->tmp);
    }
    for (int a = 0; a < SL_U_COUNT; a++) {
        SL_LAUNCH(s, K_GATHER_U32, gather_u32, n, n, s->perm_sorted, s->u[a], s->utmp);
        swap_ptr(&s->u[a], &s->utmp);
    }
    SL_LAUNCH(s, K_CELL_RANGES, cell_ranges, nc, nc, n, s->key_sorted, s->cbeg, s->cend);
    return 0;
}

/* a pass of a model with a Verlet list needs one built since the last sort */
static int list_ready(sl_backend *b, const char *pass, char *err, size_t errlen)
{
    if (!b->model.verlet_list || ((custate *)b->impl)->vl_ok) return 1;
    snprintf(err, errlen, "CUDA backend: %s: the Verlet list is not built (list_build after "
             "sort)", pass);
    return 0;
}

static int cu_eos(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n;
    SL_LAUNCH(s, K_EOS, eos, n, s->params, n, s->f[SL_F_RHO], s->f[SL_F_P]);
    return 0;
}

/* absent fields are NULL; the kernels do not touch them (their module is switched off) */
static int cu_walls(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    if (b->model.walls != SL_WALLS_MDBC) return 0;
    if (!list_ready(b, "walls", err, errlen)) return -1;
    uint n = (uint)s->n;
    REAL **f = s->f;
    SL_LAUNCH(s, K_MDBC, mdbc, n, s->params, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX],
              f[SL_F_VY], f[SL_F_VZ], f[SL_F_RHO], s->u[SL_U_KIND], f[SL_F_GOX], f[SL_F_GOY],
              f[SL_F_GOZ], s->bstate, s->cbeg, s->cend, s->vlist, s->vcount, f[SL_F_WVX],
              f[SL_F_WVY], f[SL_F_WVZ]);
    return 0;
}

static int cu_rheology(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    if (!b->model.rheology) return 0;
    if (!list_ready(b, "rheology", err, errlen)) return -1;
    uint n = (uint)s->n;
    REAL **f = s->f;
    SL_LAUNCH(s, K_STRAIN_RATE, strain_rate, n, s->params, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
              f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ], f[SL_F_WVX], f[SL_F_WVY], f[SL_F_WVZ],
              f[SL_F_RHO], s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount, f[SL_F_MU],
              f[SL_F_GDOT]);
    return 0;
}

static int cu_forces(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    if (!list_ready(b, "forces", err, errlen)) return -1;
    uint n = (uint)s->n;
    REAL **f = s->f;
    if (b->model.kernel_corr == SL_KC_PAIR)
        SL_LAUNCH(s, K_LAMINAR_FACTOR, laminar_factor, n, s->params, n, f[SL_F_X], f[SL_F_Y],
                  f[SL_F_Z], f[SL_F_RHO], s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount,
                  f[SL_F_KC]);
    SL_LAUNCH(s, K_FORCES, fluid_forces, n, s->params, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
              f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ], f[SL_F_RHO], f[SL_F_P], s->u[SL_U_KIND],
              s->cbeg, s->cend, s->vlist, s->vcount, f[SL_F_MU], f[SL_F_WVX], f[SL_F_WVY],
              f[SL_F_WVZ], f[SL_F_KC], f[SL_F_AX], f[SL_F_AY], f[SL_F_AZ], f[SL_F_DRHO], f[SL_F_DTP]);
    return 0;
}

/* the chunk results of a reduction (chunk_real) combined on the host in chunk order */
static int combine_chunks(custate *s, uint nch, double (*combine)(const double *, size_t),
                          double *out, const char *what, char *err, size_t errlen)
{
    REAL *raw = (REAL *)malloc(nch * sizeof(REAL) + 8);
    double *v = (double *)malloc(nch * sizeof(double) + 8);
    int rc = (!raw || !v) ? -1 : to_host(s, raw, s->chunk_real, nch * sizeof(REAL), err, errlen);
    if (!raw || !v) snprintf(err, errlen, "CUDA backend: %s: out of host memory", what);
    if (rc == 0) {
        sl_stage_from_real(v, raw, nch, sizeof(REAL));
        *out = combine(v, nch);
    }
    free(raw);
    free(v);
    return rc;
}

static int cu_min_dtp(sl_backend *b, double *dt, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    SL_LAUNCH(s, K_MIN_CHUNK, min_chunk, nch, nch, n, SL_CHUNK, s->f[SL_F_DTP], s->chunk_real);
    return combine_chunks(s, nch, sl_combine_min, dt, "min_dtp", err, errlen);
}

static int cu_fluid_sum(sl_backend *b, sl_field f, double *sum, char *err, size_t errlen)
{
    custate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "CUDA backend: fluid_sum: field %s is not held", sl_field_name(f));
        return -1;
    }
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    SL_LAUNCH(s, K_FLUID_SUM, fluid_sum_chunk, nch, nch, n, SL_CHUNK, s->u[SL_U_KIND], s->f[f],
              s->chunk_real);
    return combine_chunks(s, nch, sl_combine_sum, sum, "fluid_sum", err, errlen);
}

/* the parameter block again, from the model with its new body force */
static int cu_set_body_force(sl_backend *b, const double force[3], char *err, size_t errlen)
{
    custate *s = S(b);
    unsigned char blob[sizeof(sl_params) + 64];
    for (int a = 0; a < 3; a++) b->model.body_force[a] = force[a];
    size_t psize = sl_params_fill(&b->model, blob);
    return to_device(s, s->params, blob, psize, err, errlen);
}

/* the arguments every integration entry point takes after dt (kernels/integrate.cl order) */
#define SL_INTEGRATION_FIELDS(s, f)                                                             \
    (s)->u[SL_U_KIND], f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ],     \
        f[SL_F_RHO], f[SL_F_AX], f[SL_F_AY], f[SL_F_AZ], f[SL_F_DRHO], f[SL_F_VX0], f[SL_F_VY0], \
        f[SL_F_VZ0], f[SL_F_RHO0], f[SL_F_CX], f[SL_F_CY], f[SL_F_CZ]

static int cu_sym_predict(sl_backend *b, double dt, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n;
    REAL **f = s->f;
    SL_LAUNCH(s, K_PREDICT, sym_predict, n, s->params, n, (REAL)dt, SL_INTEGRATION_FIELDS(s, f));
    return 0;
}

static int cu_sym_correct(sl_backend *b, double dt, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n;
    REAL **f = s->f;
    SL_LAUNCH(s, K_CORRECT, sym_correct, n, s->params, n, (REAL)dt, SL_INTEGRATION_FIELDS(s, f));
    return 0;
}

static int cu_shift_prepare(sl_backend *b, double dt, char *err, size_t errlen)
{
    custate *s = S(b);
    REAL **f = s->f;
    if (!f[SL_F_GCX]) {
        snprintf(err, errlen, "CUDA backend: shift_prepare: the model does not shift");
        return -1;
    }
    if (!list_ready(b, "shift_prepare", err, errlen)) return -1;
    uint n = (uint)s->n;
    SL_LAUNCH(s, K_SHIFT_GRADIENT, shift_gradient, n, s->params, n, f[SL_F_X], f[SL_F_Y],
              f[SL_F_Z], f[SL_F_RHO], s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount,
              f[SL_F_GCX], f[SL_F_GCY], f[SL_F_GCZ]);
    SL_LAUNCH(s, K_SHIFT_DISPLACEMENT, shift_displacement, n, s->params, n, (REAL)dt,
              s->u[SL_U_KIND], f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ], f[SL_F_GCX], f[SL_F_GCY],
              f[SL_F_GCZ]);
    SL_LAUNCH(s, K_SHIFT_DENSITY, shift_density, n, s->params, n, f[SL_F_X], f[SL_F_Y],
              f[SL_F_Z], s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount, f[SL_F_GCX],
              f[SL_F_GCY], f[SL_F_GCZ], f[SL_F_SDRHO]);
    return 0;
}

static int cu_shift_apply(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    REAL **f = s->f;
    if (!f[SL_F_GCX]) {
        snprintf(err, errlen, "CUDA backend: shift_apply: the model does not shift");
        return -1;
    }
    uint n = (uint)s->n;
    SL_LAUNCH(s, K_SHIFT_APPLY, shift_apply, n, s->params, n, s->u[SL_U_KIND], f[SL_F_X],
              f[SL_F_Y], f[SL_F_Z], f[SL_F_RHO], f[SL_F_GCX], f[SL_F_GCY], f[SL_F_GCZ],
              f[SL_F_SDRHO], f[SL_F_CX], f[SL_F_CY], f[SL_F_CZ]);
    return 0;
}

static int cu_verlet(sl_backend *b, double dt, int euler, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n;
    REAL **f = s->f;
    SL_LAUNCH(s, K_VERLET, verlet, n, s->params, n, (REAL)dt, euler, SL_INTEGRATION_FIELDS(s, f));
    return 0;
}

static int cu_health(sl_backend *b, sl_health *h, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    REAL **f = s->f;
    SL_LAUNCH(s, K_HEALTH, health_chunk, nch, s->params, nch, n, SL_CHUNK, s->u[SL_U_KIND],
              f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ], f[SL_F_RHO],
              s->chunk_first, s->chunk_code, s->chunk_real);
    int32_t *first = (int32_t *)malloc(nch * 4 + 4), *code = (int32_t *)malloc(nch * 4 + 4);
    REAL *raw = (REAL *)malloc(nch * sizeof(REAL) + 8);
    double *dev = (double *)malloc(nch * sizeof(double) + 8);
    int rc = (!first || !code || !raw || !dev) ? -1 : 0;
    if (rc) snprintf(err, errlen, "CUDA backend: health: out of host memory");
    if (rc == 0) rc = to_host(s, first, s->chunk_first, nch * 4, err, errlen);
    if (rc == 0) rc = to_host(s, code, s->chunk_code, nch * 4, err, errlen);
    if (rc == 0) rc = to_host(s, raw, s->chunk_real, nch * sizeof(REAL), err, errlen);
    if (rc == 0) {
        sl_stage_from_real(dev, raw, nch, sizeof(REAL));
        sl_stage_health(h, first, code, dev, nch);
    }
    free(first);
    free(code);
    free(raw);
    free(dev);
    return rc;
}

static int copy_state(custate *s, int to_backup, char *err, size_t errlen)
{
    for (int a = 0; a < SL_F_SORTED_COUNT + SL_U_COUNT; a++) {
        int real = a < SL_F_SORTED_COUNT;
        void *live = real ? (void *)s->f[a] : (void *)s->u[a - SL_F_SORTED_COUNT];
        void *bak = real ? (void *)s->backup[a] : (void *)s->ubackup[a - SL_F_SORTED_COUNT];
        if (!live) continue;
        size_t bytes = s->n * (real ? sizeof(REAL) : 4);
        SL_CU(cudaMemcpyAsync(to_backup ? bak : live, to_backup ? live : bak, bytes,
                              cudaMemcpyDeviceToDevice, s->stream), "the state backup");
    }
    return 0;
}

static int cu_backup(sl_backend *b, char *err, size_t errlen) { return copy_state(S(b), 1, err, errlen); }
static int cu_restore(sl_backend *b, char *err, size_t errlen)
{
    S(b)->vl_ok = 0;
    return copy_state(S(b), 0, err, errlen);
}

static int cu_count_neighbours(sl_backend *b, uint32_t *count, uint32_t *idsum, uint32_t *idsq,
                               char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n;
    REAL **f = s->f;
    if (!list_ready(b, "count_neighbours", err, errlen)) return -1;
    SL_LAUNCH(s, K_COUNT_NB, count_neighbours, n, s->params, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
              s->u[SL_U_ID], s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount, s->nb_count,
              s->nb_sum, s->nb_sq);
    size_t bytes = (size_t)n * 4;
    if (to_host(s, count, s->nb_count, bytes, err, errlen)) return -1;
    if (to_host(s, idsum, s->nb_sum, bytes, err, errlen)) return -1;
    return to_host(s, idsq, s->nb_sq, bytes, err, errlen);
}

static int cu_list_drift(sl_backend *b, double *d2, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    REAL **f = s->f;
    if (!s->vl_ok) {
        *d2 = INFINITY;
        return 0;
    }
    SL_LAUNCH(s, K_VLIST_DRIFT, vlist_drift_chunk, nch, s->params, nch, n, SL_CHUNK, f[SL_F_X],
              f[SL_F_Y], f[SL_F_Z], s->vref[0], s->vref[1], s->vref[2], s->chunk_real);
    return combine_chunks(s, nch, sl_combine_max, d2, "list_drift", err, errlen);
}

static int cu_list_reference(sl_backend *b, int a, void *dst, int *valid, char *err,
                             size_t errlen)
{
    custate *s = S(b);
    *valid = s->vl_ok && a < b->model.dim;
    return *valid ? to_host(s, dst, s->vref[a], s->n * sizeof(REAL), err, errlen) : 0;
}

/* the longest list of the last build */
static int longest_list(custate *s, size_t *need, char *err, size_t errlen)
{
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    SL_LAUNCH(s, K_MAX_U32, max_u32_chunk, nch, nch, n, SL_CHUNK, s->vcount, s->chunk_u32);
    sl_u32 *v = (sl_u32 *)malloc(nch * sizeof(sl_u32) + 8);
    int rc = v ? to_host(s, v, s->chunk_u32, nch * sizeof(sl_u32), err, errlen) : -1;
    if (!v) snprintf(err, errlen, "CUDA backend: list_build: out of host memory");
    *need = 0;
    for (uint c = 0; rc == 0 && c < nch; c++) *need = v[c] > *need ? v[c] : *need;
    free(v);
    return rc;
}

/* a longer stride: a new list buffer and the parameter block that carries the stride */
static int grow_list(sl_backend *b, custate *s, size_t stride, char *err, size_t errlen)
{
    unsigned char blob[sizeof(sl_params) + 64];
    SL_CU(cudaStreamSynchronize(s->stream), since(s));
    cudaFree(s->vlist);
    s->vlist = NULL;
    SL_CU(cudaMalloc((void **)&s->vlist, s->n * stride * sizeof(sl_u32) + 4), "the grown Verlet list");
    b->model.list_stride = stride;
    size_t psize = sl_params_fill(&b->model, blob);
    return to_device(s, s->params, blob, psize, err, errlen);
}

static int cu_list_build(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    uint n = (uint)s->n;
    REAL **f = s->f;
    if (!b->model.verlet_list) {
        snprintf(err, errlen, "CUDA backend: list_build: the model keeps no Verlet list");
        return -1;
    }
    for (;;) {
        size_t need, stride = sl_model_vlist_stride(&b->model);
        SL_LAUNCH(s, K_VLIST_BUILD, vlist_build, n, s->params, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
                  s->u[SL_U_KIND], f[SL_F_GOX], f[SL_F_GOY], f[SL_F_GOZ], s->cbeg, s->cend,
                  s->vlist, s->vcount, s->vref[0], s->vref[1], s->vref[2]);
        if (longest_list(s, &need, err, errlen) != 0) return -1;
        size_t grown = sl_vlist_grow(need, stride);
        if (grown == stride) break;
        if (grow_list(b, s, grown, err, errlen) != 0) return -1;
    }
    s->vl_ok = 1;
    return 0;
}

/* rigid bodies (kernels/bodies.h): the body table once, then the state in and the sums out */
static int cu_bodies_upload(sl_backend *b, const uint32_t *first, const double *r0, char *err,
                            size_t errlen)
{
    custate *s = S(b);
    size_t np = s->np;
    REAL *r = (REAL *)malloc(3 * np * sizeof(REAL) + 8);
    if (!r) {
        snprintf(err, errlen, "CUDA backend: bodies_upload: out of host memory");
        return -1;
    }
    for (size_t k = 0; k < np; k++)
        for (int a = 0; a < 3; a++) r[a * np + k] = (REAL)r0[3 * k + a];
    int rc = to_device(s, s->bfirst, first, (s->nb + 1) * 4, err, errlen);
    if (rc == 0) rc = to_device(s, s->r0x, r, np * sizeof(REAL), err, errlen);
    if (rc == 0) rc = to_device(s, s->r0y, r + np, np * sizeof(REAL), err, errlen);
    if (rc == 0) rc = to_device(s, s->r0z, r + 2 * np, np * sizeof(REAL), err, errlen);
    free(r);
    return rc;
}

/* where each body particle sits after the last sort */
static int body_slots_run(custate *s, char *err, size_t errlen)
{
    uint n = (uint)s->n, id0 = (uint)(s->n - s->np);
    SL_LAUNCH(s, K_BODY_SLOTS, body_slots, n, n, id0, s->u[SL_U_KIND], s->u[SL_U_ID], s->slot);
    return 0;
}

static int cu_body_place(sl_backend *b, const double *state, char *err, size_t errlen)
{
    custate *s = S(b);
    uint np = (uint)s->np;
    REAL **f = s->f;
    size_t count = s->nb * SL_BODY_STATE;
    REAL *st = (REAL *)malloc(count * sizeof(REAL) + 8);
    if (!st) {
        snprintf(err, errlen, "CUDA backend: body_place: out of host memory");
        return -1;
    }
    for (size_t k = 0; k < count; k++) st[k] = (REAL)state[k];
    int rc = to_device(s, s->bstate, st, count * sizeof(REAL), err, errlen);
    free(st);
    if (rc) return rc;
    if (body_slots_run(s, err, errlen)) return -1;
    SL_LAUNCH(s, K_BODY_PLACE, body_place, np, s->params, np, s->slot, s->u[SL_U_KIND], s->r0x,
              s->r0y, s->r0z, s->bstate, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX], f[SL_F_VY],
              f[SL_F_VZ], f[SL_F_CX], f[SL_F_CY], f[SL_F_CZ], f[SL_F_GOX], f[SL_F_GOY],
              f[SL_F_GOZ]);
    return 0;
}

static int cu_body_sums(sl_backend *b, double *sums, char *err, size_t errlen)
{
    custate *s = S(b);
    uint nb = (uint)s->nb;
    REAL **f = s->f;
    if (body_slots_run(s, err, errlen)) return -1;
    SL_LAUNCH(s, K_BODY_SUM, body_sum, nb, s->params, nb, s->bfirst, s->slot, s->r0x, s->r0y,
              s->r0z, s->bstate, f[SL_F_AX], f[SL_F_AY], f[SL_F_AZ], f[SL_F_MU], s->bsums);
    size_t count = s->nb * SL_BODY_SUMS;
    REAL *raw = (REAL *)malloc(count * sizeof(REAL) + 8);
    if (!raw) {
        snprintf(err, errlen, "CUDA backend: body_sums: out of host memory");
        return -1;
    }
    int rc = to_host(s, raw, s->bsums, count * sizeof(REAL), err, errlen);
    if (rc == 0)
        for (size_t k = 0; k < count; k++) sums[k] = (double)raw[k];
    free(raw);
    return rc;
}

static int cu_finish(sl_backend *b, char *err, size_t errlen)
{
    custate *s = S(b);
    SL_CU(cudaStreamSynchronize(s->stream), since(s));
    return 0;
}

static void release(void *p)
{
    if (p) cudaFree(p);
}

static void cu_destroy(sl_backend *b)
{
    if (!b) return;
    custate *s = (custate *)b->impl;
    if (s) {
        cudaSetDevice(s->device);
        if (s->stream) cudaStreamSynchronize(s->stream);
        for (int a = 0; a < SL_F_COUNT; a++) release(s->f[a]);
        for (int a = 0; a < SL_F_SORTED_COUNT; a++) release(s->backup[a]);
        for (int a = 0; a < SL_U_COUNT; a++) {
            release(s->u[a]);
            release(s->ubackup[a]);
        }
        void *misc[] = {s->params, s->key, s->key_sorted, s->perm, s->perm_sorted, s->cbeg,
                        s->cend, s->utmp, s->tmp, s->chunk_real, s->chunk_first, s->chunk_code,
                        s->nb_count, s->nb_sum, s->nb_sq, s->sort_temp, s->bfirst, s->slot,
                        s->r0x, s->r0y, s->r0z, s->bstate, s->bsums, s->vlist, s->vcount,
                        s->chunk_u32, s->vref[0], s->vref[1], s->vref[2]};
        for (size_t i = 0; i < sizeof(misc) / sizeof(misc[0]); i++) release(misc[i]);
        if (s->stream) cudaStreamDestroy(s->stream);
        free(s);
    }
    free(b);
}

static const sl_backend_ops cu_ops = {
    cu_upload, cu_download, cu_read_field, cu_write_field, cu_read_ufield, cu_write_ufield,
    cu_sort, cu_walls, cu_eos, cu_rheology, cu_forces, cu_min_dtp, cu_sym_predict,
    cu_sym_correct, cu_verlet, cu_health, cu_backup, cu_restore, cu_count_neighbours,
    cu_finish, cu_destroy, cu_bodies_upload, cu_body_place, cu_body_sums, cu_list_drift,
    cu_list_build, cu_list_reference, cu_shift_prepare, cu_shift_apply, cu_fluid_sum,
    cu_set_body_force,
};

/* device memory the buffers below take, in bytes, with about 16 bytes per particle for the
 * radix sort's scratch */
static double bytes_needed(const custate *s, const sl_model *m)
{
    double fields = 0;
    for (int a = 0; a < SL_F_COUNT; a++)
        if (sl_field_present(m, (sl_field)a)) fields += a < SL_F_SORTED_COUNT ? 2 : 1;
    return (double)s->n * sizeof(REAL) * (fields + 2) +
           (double)s->n * (4 * SL_U_COUNT * 2 + 16 + 8 + 4 + 12 + 16) +
           (double)s->ncells * 8 + (double)s->nchunks * (sizeof(REAL) + 8) + sizeof(sl_params) +
           (s->nb ? (double)(s->nb + 1 + s->np) * 4 +
                        (double)(3 * s->np + s->nb * (SL_BODY_STATE + SL_BODY_SUMS)) * sizeof(REAL)
                  : 0.0) +
           (double)s->n * sl_model_vlist_bytes_per_particle(m);
}

/* every buffer zero at the start, as the C backend's calloc */
template <typename T> static int dalloc(T **p, size_t count, const char *what, char *err,
                                        size_t errlen)
{
    size_t bytes = (count ? count : 1) * sizeof(T);
    SL_CU(cudaMalloc((void **)p, bytes), what);
    SL_CU(cudaMemset(*p, 0, bytes), what);
    return 0;
}

static int alloc_buffers(custate *s, const sl_model *m, char *err, size_t errlen)
{
    size_t n = s->n;
#define MK(p, count, what) do { if (dalloc(&(p), (count), (what), err, errlen)) return -1; } while (0)
    for (int a = 0; a < SL_F_COUNT; a++)
        if (sl_field_present(m, (sl_field)a)) MK(s->f[a], n, sl_field_name((sl_field)a));
    for (int a = 0; a < SL_F_SORTED_COUNT; a++)
        if (s->f[a]) MK(s->backup[a], n, "the state backup");
    for (int a = 0; a < SL_U_COUNT; a++) {
        MK(s->u[a], n, "id/kind");
        MK(s->ubackup[a], n, "the id/kind backup");
    }
    MK(s->key, n, "sort keys");
    MK(s->key_sorted, n, "sorted keys");
    MK(s->perm, n, "the sort permutation");
    MK(s->perm_sorted, n, "the sorted permutation");
    MK(s->cbeg, s->ncells, "cell begin");
    MK(s->cend, s->ncells, "cell end");
    MK(s->tmp, n, "reorder scratch");
    MK(s->utmp, n, "reorder scratch");
    MK(s->chunk_real, s->nchunks, "chunk results");
    MK(s->chunk_first, s->nchunks, "chunk results");
    MK(s->chunk_code, s->nchunks, "chunk results");
    MK(s->nb_count, n, "neighbour counts");
    MK(s->nb_sum, n, "neighbour counts");
    MK(s->nb_sq, n, "neighbour counts");
    MK(s->params, 1, "the parameter block");
    if (m->verlet_list) {
        MK(s->vlist, n * sl_model_vlist_stride(m), "the Verlet list");
        MK(s->vcount, n, "the Verlet list counts");
        MK(s->chunk_u32, s->nchunks, "chunk results");
        for (int a = 0; a < m->dim; a++) MK(s->vref[a], n, "the Verlet list positions");
    }
    if (s->nb > 0) {
        MK(s->bfirst, s->nb + 1, "the body table");
        MK(s->slot, s->np, "the body particle slots");
        MK(s->r0x, s->np, "the body frame offsets");
        MK(s->r0y, s->np, "the body frame offsets");
        MK(s->r0z, s->np, "the body frame offsets");
        MK(s->bstate, s->nb * SL_BODY_STATE, "the body states");
        MK(s->bsums, s->nb * SL_BODY_SUMS, "the body sums");
    }
#undef MK
    unsigned char blob[sizeof(sl_params) + 64];
    size_t psize = sl_params_fill(m, blob);
    if (psize != sizeof(sl_params)) {
        snprintf(err, errlen, "CUDA backend: parameter block of %zu bytes, kernels expect %zu",
                 psize, sizeof(sl_params));
        return -1;
    }
    SL_CU(cudaMemcpy(s->params, blob, psize, cudaMemcpyHostToDevice), "the parameter block");
    int bits = 0;
    while (bits < 32 && ((size_t)1 << bits) < s->ncells) bits++;
    s->sort_end_bit = 32 + bits;
    s->sort_temp_bytes = 0;
    SL_CU(cub::DeviceRadixSort::SortPairs(NULL, s->sort_temp_bytes, s->key, s->key_sorted, s->perm,
                                          s->perm_sorted, (int)n, 0, s->sort_end_bit, s->stream),
          "the cell sort's scratch size");
    SL_CU(cudaMalloc(&s->sort_temp, s->sort_temp_bytes ? s->sort_temp_bytes : 1),
          "the cell sort's scratch");
    return 0;
}

static int open_device(custate *s, sl_backend *b, const sl_model *m, int device, char *err,
                       size_t errlen)
{
    char why[256];
    int count = sl_cuda_device_count(why, sizeof(why));
    if (count == 0) {
        snprintf(err, errlen, "CUDA: no device (%s): run on a machine with an NVIDIA GPU and "
                 "driver, or use --backend opencl or c", why);
        return -1;
    }
    s->device = device >= 0 ? device : 0;
    if (s->device >= count) {
        snprintf(err, errlen, "CUDA: there is no device %d (%d found; run 'sluice devices')",
                 s->device, count);
        return -1;
    }
    SL_CU(cudaSetDevice(s->device), "the device");
    cudaDeviceProp prop;
    SL_CU(cudaGetDeviceProperties(&prop, s->device), "the device properties");
    char name[128];
    snprintf(name, sizeof(name), "%.127s", prop.name);
    snprintf(b->device, sizeof(b->device), "CUDA device %d (%s, sm_%d%d, %d SMs), %s", s->device,
             name, prop.major, prop.minor, prop.multiProcessorCount,
             sizeof(REAL) == 8 ? "float64" : "float32");
    size_t free_b = 0, total_b = 0;
    SL_CU(cudaMemGetInfo(&free_b, &total_b), "the free device memory");
    double need = bytes_needed(s, m);
    free_b = (size_t)sl_fault_device_memory((double)free_b);
    if (need > (double)free_b) {
        snprintf(err, errlen, "CUDA: the scene needs about %.1f MiB of device memory, the device "
                 "has %.1f MiB free of %.1f MiB: use --backend c or a coarser numerics.dp",
                 need / 1048576.0, (double)free_b / 1048576.0, (double)total_b / 1048576.0);
        return -1;
    }
    SL_CU(cudaStreamCreate(&s->stream), "the stream");
    return 0;
}

extern "C" int SL_CNAME(sl_backend_cuda_create)(const sl_model *m, int device, sl_backend **out,
                                               char *err, size_t errlen)
{
    sl_backend *b = (sl_backend *)calloc(1, sizeof(*b));
    custate *s = (custate *)calloc(1, sizeof(*s));
    if (!b || !s) {
        free(b);
        free(s);
        snprintf(err, errlen, "CUDA backend: out of host memory");
        return -1;
    }
    b->ops = &cu_ops;
    b->impl = s;
    b->model = *m;
    b->real_size = sizeof(REAL);
    snprintf(b->name, sizeof(b->name), "cuda");
    s->n = m->n;
    s->ncells = (size_t)m->ncell[0] * m->ncell[1] * m->ncell[2];
    s->nchunks = (s->n + SL_CHUNK - 1) / SL_CHUNK;
    s->nb = m->nbodies > 0 ? (size_t)m->nbodies : 0;
    s->np = m->nbody_particles;
    const char *sync = getenv("SLUICE_CUDA_SYNC");
    s->sync_each = sync && strcmp(sync, "0") != 0;
    int rc = open_device(s, b, m, device, err, errlen);
    if (rc == 0) rc = alloc_buffers(s, m, err, errlen);
    if (rc == 0) pick_blocks(s);
    /* a failed query (or a failed create above) leaves a sticky last error that the next
     * launch would otherwise report as its own */
    cudaGetLastError();
    if (rc != 0) {
        if (s->stream || s->params) cu_destroy(b);
        else {
            free(s);
            free(b);
        }
        return -1;
    }
    *out = b;
    return 0;
}
