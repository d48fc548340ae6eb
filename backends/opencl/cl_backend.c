/* cl_backend.c: the OpenCL backend. Builds the programs of kernels/ (*.cl) for exactly the modules
 * of the model (-D flags), owns one cl_mem per field and enqueues the stage kernels. Nothing
 * here is vendor-specific: work-group sizes come from device queries and no extension is
 * needed except cl_khr_fp64 for float64 runs. Every OpenCL error is reported by name together
 * with the call and the kernel. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>
#include "sluice/backend.h"
#include "sluice/bodies.h"
#include "cells.h"
#include "staging.h"
#include "fault.h"


typedef struct { const char *name; const char *text; } sl_kernel_file;
extern const sl_kernel_file sl_kernel_files[];

enum { K_CELL_ZERO, K_CELL_COUNT, K_CHUNK_SUM, K_CHUNK_SCAN, K_CELL_START, K_CELL_SCATTER,
       K_CELL_SORT_IDS, K_GATHER_REAL, K_GATHER_U32, K_COUNT_NB, K_EOS, K_MDBC, K_STRAIN_RATE, K_FORCES, K_PREDICT, K_CORRECT, K_VERLET, K_MIN_CHUNK, K_HEALTH,
       K_BODY_SLOTS, K_BODY_SUM, K_BODY_PLACE, K_VLIST_BUILD, K_VLIST_DRIFT, K_MAX_U32, K_SHIFT_GRADIENT, K_SHIFT_DISPLACEMENT, K_SHIFT_DENSITY, K_SHIFT_APPLY, K_FLUID_SUM, K_LAMINAR_FACTOR, K_COUNT };
static const struct { const char *name; int program; } kernel_table[K_COUNT] = {
    {"cell_zero", 0}, {"cell_count", 0}, {"chunk_sum", 0}, {"chunk_scan", 0}, {"cell_start", 0},
    {"cell_scatter", 0}, {"cell_sort_ids", 0}, {"gather_real", 0}, {"gather_u32", 0},
    {"count_neighbours", 0}, {"eos", 1},
    {"mdbc", 1}, {"strain_rate", 1}, {"fluid_forces", 1}, {"sym_predict", 2}, {"sym_correct", 2}, {"verlet", 2},
    {"min_chunk", 3}, {"health_chunk", 3},
    {"body_slots", 2}, {"body_sum", 2}, {"body_place", 2},
    {"vlist_build", 0}, {"vlist_drift_chunk", 0}, {"max_u32_chunk", 3},
    {"shift_gradient", 2}, {"shift_displacement", 2}, {"shift_density", 2}, {"shift_apply", 2}, {"fluid_sum_chunk", 3},
    {"laminar_factor", 1},
};
static const char *program_files[4] = {"cells.cl", "fluid.cl", "integrate.cl", "reduce.cl"};

typedef struct clstate {
    cl_context ctx;
    cl_command_queue q;
    cl_device_id dev;
    cl_program prog[4];
    cl_kernel k[K_COUNT];
    size_t local[K_COUNT];
    size_t n, ncells, ncell_chunks, nchunks, rs;
    cl_mem params;
    cl_mem f[SL_F_COUNT], backup[SL_F_SORTED_COUNT], u[SL_U_COUNT], ubackup[SL_U_COUNT];
    cl_mem pcell, csum, perm, cbeg, cend, tmp, utmp, chunk_real, chunk_first, chunk_code;
    cl_mem nb_count, nb_sum, nb_sq;
    size_t nb, np;        /* rigid bodies and their particles */
    cl_mem bfirst, slot, r0[3], bstate, bsums;
    cl_mem vlist, vcount, vref[3], chunk_u32;   /* the Verlet list (model.verlet_list) */
    int vl_ok;            /* built since the last sort, upload, id/kind write, restore */
    int exact_div_sqrt;   /* device rounds float32 / and sqrt correctly (bit-comparable) */
} clstate;

const char *sl_cl_error_name(cl_int e)
{
    switch (e) {
#define N(x) case x: return #x;
    N(CL_SUCCESS) N(CL_DEVICE_NOT_FOUND) N(CL_DEVICE_NOT_AVAILABLE) N(CL_COMPILER_NOT_AVAILABLE)
    N(CL_MEM_OBJECT_ALLOCATION_FAILURE) N(CL_OUT_OF_RESOURCES) N(CL_OUT_OF_HOST_MEMORY)
    N(CL_BUILD_PROGRAM_FAILURE) N(CL_INVALID_VALUE) N(CL_INVALID_DEVICE_TYPE)
    N(CL_INVALID_PLATFORM) N(CL_INVALID_DEVICE) N(CL_INVALID_CONTEXT) N(CL_INVALID_QUEUE_PROPERTIES)
    N(CL_INVALID_COMMAND_QUEUE) N(CL_INVALID_MEM_OBJECT) N(CL_INVALID_BINARY)
    N(CL_INVALID_BUILD_OPTIONS) N(CL_INVALID_PROGRAM) N(CL_INVALID_PROGRAM_EXECUTABLE)
    N(CL_INVALID_KERNEL_NAME) N(CL_INVALID_KERNEL) N(CL_INVALID_ARG_INDEX) N(CL_INVALID_ARG_VALUE)
    N(CL_INVALID_ARG_SIZE) N(CL_INVALID_KERNEL_ARGS) N(CL_INVALID_WORK_DIMENSION)
    N(CL_INVALID_WORK_GROUP_SIZE) N(CL_INVALID_WORK_ITEM_SIZE) N(CL_INVALID_GLOBAL_OFFSET)
    N(CL_INVALID_EVENT_WAIT_LIST) N(CL_INVALID_OPERATION) N(CL_INVALID_BUFFER_SIZE)
    N(CL_INVALID_GLOBAL_WORK_SIZE) N(CL_MISALIGNED_SUB_BUFFER_OFFSET)
    N(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
#undef N
    default: return "unknown OpenCL error";
    }
}

static int clfail(char *err, size_t len, cl_int e, const char *call, const char *what)
{
    snprintf(err, len, "OpenCL: %s failed for %s: %s (%d)", call, what, sl_cl_error_name(e), (int)e);
    return -1;
}
#define CLCHECK(call, what) do { cl_int e_ = (call); if (e_ != CL_SUCCESS) \
    return clfail(err, errlen, e_, #call, what); } while (0)

/* ---- program source: kernels/<file> with its #include "x.h" lines inlined once each ---- */

static const char *kernel_text(const char *name)
{
    for (int i = 0; sl_kernel_files[i].name; i++)
        if (strcmp(sl_kernel_files[i].name, name) == 0) return sl_kernel_files[i].text;
    return NULL;
}

typedef struct { char *buf; size_t len, cap; const char *seen[64]; int nseen; } srcbuf;

static int src_append(srcbuf *s, const char *t, size_t n)
{
    if (s->len + n + 1 > s->cap) {
        size_t cap = (s->len + n + 1) * 2;
        char *b = realloc(s->buf, cap);
        if (!b) return -1;
        s->buf = b;
        s->cap = cap;
    }
    memcpy(s->buf + s->len, t, n);
    s->len += n;
    s->buf[s->len] = 0;
    return 0;
}

static int src_inline(srcbuf *s, const char *name)
{
    for (int i = 0; i < s->nseen; i++)
        if (strcmp(s->seen[i], name) == 0) return 0;
    const char *t = kernel_text(name);
    if (!t || s->nseen == 64) return -1;
    for (int i = 0; sl_kernel_files[i].name; i++)   /* remember the table's copy of the name */
        if (strcmp(sl_kernel_files[i].name, name) == 0) s->seen[s->nseen++] = sl_kernel_files[i].name;
    while (*t) {
        const char *eol = strchr(t, '\n');
        size_t n = eol ? (size_t)(eol - t) + 1 : strlen(t);
        char inc[64];
        if (sscanf(t, "#include \"%63[^\"]\"", inc) == 1) {
            if (src_inline(s, inc) != 0) return -1;
        } else if (src_append(s, t, n) != 0) {
            return -1;
        }
        t += n;
    }
    return 0;
}

/* SLUICE_KERNEL_DUMP=DIR writes each assembled program source there, to read build errors */
static void dump_source(const char *name, const char *text)
{
    const char *dir = getenv("SLUICE_KERNEL_DUMP");
    if (!dir) return;
    char path[1024];
    snprintf(path, sizeof(path), "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int build_program(clstate *s, int p, const char *options, char *err, size_t errlen)
{
    srcbuf sb = {0};
    if (src_inline(&sb, program_files[p]) != 0) {
        free(sb.buf);
        snprintf(err, errlen, "OpenCL: kernel source %s (or a file it includes) is missing",
                 program_files[p]);
        return -1;
    }
    const char *text = sb.buf;
    dump_source(program_files[p], text);
    cl_int e;
    s->prog[p] = clCreateProgramWithSource(s->ctx, 1, &text, NULL, &e);
    free(sb.buf);
    if (e != CL_SUCCESS) return clfail(err, errlen, e, "clCreateProgramWithSource", program_files[p]);
    e = clBuildProgram(s->prog[p], 1, &s->dev, options, NULL, NULL);
    if (e != CL_SUCCESS) {
        size_t loglen = 0;
        clGetProgramBuildInfo(s->prog[p], s->dev, CL_PROGRAM_BUILD_LOG, 0, NULL, &loglen);
        char *log = calloc(loglen + 1, 1);
        if (log) clGetProgramBuildInfo(s->prog[p], s->dev, CL_PROGRAM_BUILD_LOG, loglen, log, NULL);
        snprintf(err, errlen, "OpenCL: building kernels/%s failed (%s) with options '%s':\n%s",
                 program_files[p], sl_cl_error_name(e), options, log ? log : "(no build log)");
        free(log);
        return -1;
    }
    return 0;
}

/* work-group size: the device's preferred multiple, grown up to 256 within the kernel's limit */
static int pick_local(clstate *s, int kid, char *err, size_t errlen)
{
    size_t maxwg = 1, mult = 1;
    cl_kernel k = s->k[kid];
    CLCHECK(clGetKernelWorkGroupInfo(k, s->dev, CL_KERNEL_WORK_GROUP_SIZE, sizeof(maxwg), &maxwg,
                                     NULL), kernel_table[kid].name);
    CLCHECK(clGetKernelWorkGroupInfo(k, s->dev, CL_KERNEL_PREFERRED_WORK_GROUP_SIZE_MULTIPLE,
                                     sizeof(mult), &mult, NULL), kernel_table[kid].name);
    if (mult == 0 || mult > maxwg) mult = 1;
    /* SLUICE_CL_LOCAL=N caps the size, for the bench's work-group experiments */
    const char *cap_env = getenv("SLUICE_CL_LOCAL");
    size_t cap = cap_env && atoi(cap_env) > 0 ? (size_t)atoi(cap_env) : 256;
    size_t l = mult;
    while (l * 2 <= maxwg && l * 2 <= cap) l *= 2;
    s->local[kid] = l;
    return 0;
}

static int build_all(clstate *s, const sl_model *m, char *err, size_t errlen)
{
    char defines[512], options[768];
    cl_device_fp_config fp = 0;
    CLCHECK(clGetDeviceInfo(s->dev, CL_DEVICE_SINGLE_FP_CONFIG, sizeof(fp), &fp, NULL),
            "the device's float32 rounding");
    s->exact_div_sqrt = (fp & CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT) != 0;
    sl_model_defines(m, defines, sizeof(defines));
    /* SLUICE_CL_OPTIONS: extra build options for experiments (and the build-error test) */
    const char *extra = getenv("SLUICE_CL_OPTIONS");
    /* CPU devices (PoCL) take the branch-free distance test of kernels/cells.h */
    cl_device_type type = 0;
    CLCHECK(clGetDeviceInfo(s->dev, CL_DEVICE_TYPE, sizeof(type), &type, NULL), "the device type");
    snprintf(options, sizeof(options), "-cl-std=CL1.2 %s%s%s%s%s",
             s->exact_div_sqrt ? "-cl-fp32-correctly-rounded-divide-sqrt " : "",
             (type & CL_DEVICE_TYPE_CPU) ? "-DSL_PAIR_BLOCK=64 " : "", defines,
             extra ? " " : "", extra ? extra : "");
    for (int p = 0; p < 4; p++)
        if (build_program(s, p, options, err, errlen) != 0) return -1;
    for (int k = 0; k < K_COUNT; k++) {
        cl_int e;
        s->k[k] = clCreateKernel(s->prog[kernel_table[k].program], kernel_table[k].name, &e);
        if (e != CL_SUCCESS) return clfail(err, errlen, e, "clCreateKernel", kernel_table[k].name);
        if (pick_local(s, k, err, errlen) != 0) return -1;
    }
    return 0;
}

/* ---- launches ---- */

typedef struct { size_t size; const void *value; } karg;
#define AMEM(m) ((karg){sizeof(cl_mem), (m) ? (const void *)&(m) : NULL})
#define AU32(v) ((karg){sizeof(cl_uint), &(v)})
#define AI32(v) ((karg){sizeof(cl_int), &(v)})

static int launch(clstate *s, int kid, size_t n, const karg *args, int nargs, char *err,
                  size_t errlen)
{
    for (int a = 0; a < nargs; a++) {
        cl_int e = clSetKernelArg(s->k[kid], (cl_uint)a, args[a].size, args[a].value);
        if (e != CL_SUCCESS) return clfail(err, errlen, e, "clSetKernelArg", kernel_table[kid].name);
    }
    if (n == 0) return 0;
    size_t l = s->local[kid];
    size_t g = (n + l - 1) / l * l;
    cl_int e = clEnqueueNDRangeKernel(s->q, s->k[kid], 1, NULL, &g, &l, 0, NULL, NULL);
    if (e == CL_SUCCESS && sl_fault_launch(kernel_table[kid].name)) {
        clfail(err, errlen, CL_OUT_OF_RESOURCES, "clEnqueueNDRangeKernel", kernel_table[kid].name);
        size_t used = strlen(err);
        snprintf(err + used, errlen - used, "%s", SL_FAULT_NOTE);
        return -1;
    }
    if (e != CL_SUCCESS) return clfail(err, errlen, e, "clEnqueueNDRangeKernel", kernel_table[kid].name);
    return 0;
}

static clstate *S(sl_backend *b) { return (clstate *)b->impl; }
static void release_mem(cl_mem *m) { if (*m) clReleaseMemObject(*m); *m = NULL; }
static size_t sl_nonzero(size_t bytes) { return bytes > 0 ? bytes : 8; }
static size_t sl_nonzero_count(size_t n) { return n > 0 ? n : 1; }


static int read_buf(clstate *s, cl_mem m, size_t bytes, void *dst, const char *what, char *err,
                    size_t errlen)
{
    CLCHECK(clEnqueueReadBuffer(s->q, m, CL_TRUE, 0, bytes, dst, 0, NULL, NULL), what);
    return 0;
}

static int write_buf(clstate *s, cl_mem m, size_t bytes, const void *src, const char *what,
                     char *err, size_t errlen)
{
    CLCHECK(clEnqueueWriteBuffer(s->q, m, CL_TRUE, 0, bytes, src, 0, NULL, NULL), what);
    return 0;
}

static int cl_upload(sl_backend *b, const sl_particles *pt, char *err, size_t errlen)
{
    S(b)->vl_ok = 0;
    return sl_stage_upload(b, pt, err, errlen);
}

static int cl_download(sl_backend *b, sl_particles *pt, char *err, size_t errlen)
{
    return sl_stage_download(b, pt, err, errlen);
}

static int cl_read_field(sl_backend *b, sl_field f, void *dst, char *err, size_t errlen)
{
    clstate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "OpenCL backend: field %s not allocated", sl_field_name(f));
        return -1;
    }
    return read_buf(s, s->f[f], s->n * s->rs, dst, sl_field_name(f), err, errlen);
}

static int cl_write_field(sl_backend *b, sl_field f, const void *src, char *err, size_t errlen)
{
    clstate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "OpenCL backend: field %s not allocated", sl_field_name(f));
        return -1;
    }
    return write_buf(s, s->f[f], s->n * s->rs, src, sl_field_name(f), err, errlen);
}

static int cl_read_ufield(sl_backend *b, sl_ufield f, uint32_t *dst, char *err, size_t errlen)
{
    clstate *s = S(b);
    return read_buf(s, s->u[f], s->n * 4, dst, f == SL_U_ID ? "id" : "kind", err, errlen);
}

static int cl_write_ufield(sl_backend *b, sl_ufield f, const uint32_t *src, char *err, size_t errlen)
{
    clstate *s = S(b);
    s->vl_ok = 0;
    return write_buf(s, s->u[f], s->n * 4, src, f == SL_U_ID ? "id" : "kind", err, errlen);
}

static void swap_mem(cl_mem *a, cl_mem *b) { cl_mem t = *a; *a = *b; *b = t; }

static int cl_sort(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n, nc = (cl_uint)s->ncells, nk = (cl_uint)s->ncell_chunks;
    s->vl_ok = 0;
    karg zero[] = {AU32(nc), AMEM(s->cend)};
    karg count[] = {AMEM(s->params), AU32(n), AMEM(s->f[SL_F_X]), AMEM(s->f[SL_F_Y]),
                    AMEM(s->f[SL_F_Z]), AMEM(s->pcell), AMEM(s->cend)};
    karg sum[] = {AU32(nk), AU32(nc), AMEM(s->cend), AMEM(s->csum)};
    karg scan[] = {AU32(nk), AMEM(s->csum)};
    karg start[] = {AU32(nk), AU32(nc), AMEM(s->csum), AMEM(s->cbeg), AMEM(s->cend)};
    karg scatter[] = {AU32(n), AMEM(s->pcell), AMEM(s->cend), AMEM(s->perm)};
    karg ids[] = {AU32(nc), AMEM(s->cbeg), AMEM(s->cend), AMEM(s->u[SL_U_ID]), AMEM(s->perm)};
    if (launch(s, K_CELL_ZERO, nc, zero, 2, err, errlen) ||
        launch(s, K_CELL_COUNT, n, count, 7, err, errlen) ||
        launch(s, K_CHUNK_SUM, nk, sum, 4, err, errlen) ||
        launch(s, K_CHUNK_SCAN, 1, scan, 2, err, errlen) ||
        launch(s, K_CELL_START, nk, start, 5, err, errlen) ||
        launch(s, K_CELL_SCATTER, n, scatter, 4, err, errlen) ||
        launch(s, K_CELL_SORT_IDS, nc, ids, 5, err, errlen))
        return -1;
    for (int f = 0; f < SL_F_SORTED_COUNT; f++) {
        if (!s->f[f]) continue;
        karg a[] = {AU32(n), AMEM(s->perm), AMEM(s->f[f]), AMEM(s->tmp)};
        if (launch(s, K_GATHER_REAL, n, a, 4, err, errlen)) return -1;
        swap_mem(&s->f[f], &s->tmp);
    }
    for (int f = 0; f < SL_U_COUNT; f++) {
        karg a[] = {AU32(n), AMEM(s->perm), AMEM(s->u[f]), AMEM(s->utmp)};
        if (launch(s, K_GATHER_U32, n, a, 4, err, errlen)) return -1;
        swap_mem(&s->u[f], &s->utmp);
    }
    return 0;
}

/* a pass of a model with a Verlet list needs one built since the last sort */
static int list_ready(sl_backend *b, const char *pass, char *err, size_t errlen)
{
    if (!b->model.verlet_list || S(b)->vl_ok) return 1;
    snprintf(err, errlen, "OpenCL backend: %s: the Verlet list is not built (list_build after "
             "sort)", pass);
    return 0;
}

static int cl_eos(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n;
    karg a[] = {AMEM(s->params), AU32(n), AMEM(s->f[SL_F_RHO]), AMEM(s->f[SL_F_P])};
    return launch(s, K_EOS, n, a, 4, err, errlen);
}

/* absent fields (NULL) are passed as NULL buffers, which OpenCL allows; the kernels do not
 * touch them (their module is compiled out) */
static int cl_walls(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    if (b->model.walls != SL_WALLS_MDBC) return 0;
    if (!list_ready(b, "walls", err, errlen)) return -1;
    cl_uint n = (cl_uint)s->n;
    cl_mem *f = s->f;
    karg a[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                AMEM(f[SL_F_VX]), AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]), AMEM(f[SL_F_RHO]),
                AMEM(s->u[SL_U_KIND]), AMEM(f[SL_F_GOX]), AMEM(f[SL_F_GOY]), AMEM(f[SL_F_GOZ]),
                AMEM(s->bstate), AMEM(s->cbeg), AMEM(s->cend), AMEM(s->vlist), AMEM(s->vcount),
                AMEM(f[SL_F_WVX]), AMEM(f[SL_F_WVY]), AMEM(f[SL_F_WVZ])};
    return launch(s, K_MDBC, n, a, 21, err, errlen);
}

static int cl_rheology(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    if (!b->model.rheology) return 0;
    if (!list_ready(b, "rheology", err, errlen)) return -1;
    cl_uint n = (cl_uint)s->n;
    cl_mem *f = s->f;
    karg a[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                AMEM(f[SL_F_VX]), AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]), AMEM(f[SL_F_WVX]),
                AMEM(f[SL_F_WVY]), AMEM(f[SL_F_WVZ]), AMEM(f[SL_F_RHO]), AMEM(s->u[SL_U_KIND]),
                AMEM(s->cbeg), AMEM(s->cend), AMEM(s->vlist), AMEM(s->vcount), AMEM(f[SL_F_MU]),
                AMEM(f[SL_F_GDOT])};
    return launch(s, K_STRAIN_RATE, n, a, 19, err, errlen);
}

static int cl_forces(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    if (!list_ready(b, "forces", err, errlen)) return -1;
    cl_uint n = (cl_uint)s->n;
    cl_mem *f = s->f;
    if (b->model.kernel_corr == SL_KC_PAIR) {
        karg k[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                    AMEM(f[SL_F_RHO]), AMEM(s->u[SL_U_KIND]), AMEM(s->cbeg), AMEM(s->cend),
                    AMEM(s->vlist), AMEM(s->vcount), AMEM(f[SL_F_KC])};
        if (launch(s, K_LAMINAR_FACTOR, n, k, 12, err, errlen) != 0) return -1;
    }
    karg a[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                AMEM(f[SL_F_VX]), AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]), AMEM(f[SL_F_RHO]),
                AMEM(f[SL_F_P]), AMEM(s->u[SL_U_KIND]), AMEM(s->cbeg), AMEM(s->cend),
                AMEM(s->vlist), AMEM(s->vcount), AMEM(f[SL_F_MU]), AMEM(f[SL_F_WVX]),
                AMEM(f[SL_F_WVY]), AMEM(f[SL_F_WVZ]), AMEM(f[SL_F_KC]), AMEM(f[SL_F_AX]),
                AMEM(f[SL_F_AY]), AMEM(f[SL_F_AZ]), AMEM(f[SL_F_DRHO]), AMEM(f[SL_F_DTP])};
    return launch(s, K_FORCES, n, a, 25, err, errlen);
}

/* the chunk results of a reduction (chunk_real, written by kernel `what`) combined on the host
 * in chunk order */
static int combine_chunks(clstate *s, cl_uint nch, double (*combine)(const double *, size_t),
                          double *out, const char *what, char *err, size_t errlen)
{
    double *v = calloc(nch, sizeof(double));
    void *raw = calloc(nch, s->rs);
    int rc = (!v || !raw) ? -1 : read_buf(s, s->chunk_real, nch * s->rs, raw, what, err, errlen);
    if (!v || !raw) snprintf(err, errlen, "OpenCL backend: %s: out of host memory", what);
    if (rc == 0) {
        sl_stage_from_real(v, raw, nch, s->rs);
        *out = combine(v, nch);
    }
    free(v);
    free(raw);
    return rc;
}

static int cl_min_dtp(sl_backend *b, double *dt, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n, nch = (cl_uint)s->nchunks, chunk = SL_CHUNK;
    karg a[] = {AU32(nch), AU32(n), AU32(chunk), AMEM(s->f[SL_F_DTP]), AMEM(s->chunk_real)};
    if (launch(s, K_MIN_CHUNK, nch, a, 5, err, errlen)) return -1;
    return combine_chunks(s, nch, sl_combine_min, dt, "min_chunk", err, errlen);
}

static int cl_fluid_sum(sl_backend *b, sl_field f, double *sum, char *err, size_t errlen)
{
    clstate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "OpenCL backend: fluid_sum: field %s is not held", sl_field_name(f));
        return -1;
    }
    cl_uint n = (cl_uint)s->n, nch = (cl_uint)s->nchunks, chunk = SL_CHUNK;
    karg a[] = {AU32(nch), AU32(n), AU32(chunk), AMEM(s->u[SL_U_KIND]), AMEM(s->f[f]),
                AMEM(s->chunk_real)};
    if (launch(s, K_FLUID_SUM, nch, a, 6, err, errlen)) return -1;
    return combine_chunks(s, nch, sl_combine_sum, sum, "fluid_sum_chunk", err, errlen);
}

/* the parameter block again, from the model with its new body force */
static int cl_set_body_force(sl_backend *b, const double force[3], char *err, size_t errlen)
{
    clstate *s = S(b);
    unsigned char blob[sizeof(double) * 64];
    for (int a = 0; a < 3; a++) b->model.body_force[a] = force[a];
    size_t psize = sl_params_fill(&b->model, blob);
    return write_buf(s, s->params, psize, blob, "parameter block", err, errlen);
}

static int integrate(sl_backend *b, int kid, double dt, int euler, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n;
    cl_int eu = euler;
    float dtf = (float)dt;
    karg rdt = s->rs == 8 ? (karg){sizeof(double), &dt} : (karg){sizeof(float), &dtf};
    cl_mem *f = s->f;
    karg a[24] = {AMEM(s->params), AU32(n), rdt};
    int k = 3;
    if (kid == K_VERLET) a[k++] = AI32(eu);
    karg rest[] = {AMEM(s->u[SL_U_KIND]), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                   AMEM(f[SL_F_VX]), AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]), AMEM(f[SL_F_RHO]),
                   AMEM(f[SL_F_AX]), AMEM(f[SL_F_AY]), AMEM(f[SL_F_AZ]), AMEM(f[SL_F_DRHO]),
                   AMEM(f[SL_F_VX0]), AMEM(f[SL_F_VY0]), AMEM(f[SL_F_VZ0]), AMEM(f[SL_F_RHO0]),
                   AMEM(f[SL_F_CX]), AMEM(f[SL_F_CY]), AMEM(f[SL_F_CZ])};
    for (int r = 0; r < 19; r++) a[k++] = rest[r];
    return launch(s, kid, n, a, k, err, errlen);
}

static int cl_sym_predict(sl_backend *b, double dt, char *err, size_t errlen)
{
    return integrate(b, K_PREDICT, dt, 0, err, errlen);
}

static int cl_sym_correct(sl_backend *b, double dt, char *err, size_t errlen)
{
    return integrate(b, K_CORRECT, dt, 0, err, errlen);
}

static int cl_verlet(sl_backend *b, double dt, int euler, char *err, size_t errlen)
{
    return integrate(b, K_VERLET, dt, euler, err, errlen);
}

static int cl_shift_prepare(sl_backend *b, double dt, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_mem *f = s->f;
    if (!f[SL_F_GCX]) {
        snprintf(err, errlen, "OpenCL backend: shift_prepare: the model does not shift");
        return -1;
    }
    if (!list_ready(b, "shift_prepare", err, errlen)) return -1;
    cl_uint n = (cl_uint)s->n;
    float dtf = (float)dt;
    karg rdt = s->rs == 8 ? (karg){sizeof(double), &dt} : (karg){sizeof(float), &dtf};
    karg g[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                AMEM(f[SL_F_RHO]), AMEM(s->u[SL_U_KIND]), AMEM(s->cbeg), AMEM(s->cend),
                AMEM(s->vlist), AMEM(s->vcount), AMEM(f[SL_F_GCX]), AMEM(f[SL_F_GCY]),
                AMEM(f[SL_F_GCZ])};
    karg d[] = {AMEM(s->params), AU32(n), rdt, AMEM(s->u[SL_U_KIND]), AMEM(f[SL_F_VX]),
                AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]), AMEM(f[SL_F_GCX]), AMEM(f[SL_F_GCY]),
                AMEM(f[SL_F_GCZ])};
    karg r[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                AMEM(s->u[SL_U_KIND]), AMEM(s->cbeg), AMEM(s->cend), AMEM(s->vlist),
                AMEM(s->vcount), AMEM(f[SL_F_GCX]), AMEM(f[SL_F_GCY]), AMEM(f[SL_F_GCZ]),
                AMEM(f[SL_F_SDRHO])};
    return launch(s, K_SHIFT_GRADIENT, n, g, 14, err, errlen) ||
           launch(s, K_SHIFT_DISPLACEMENT, n, d, 10, err, errlen) ||
           launch(s, K_SHIFT_DENSITY, n, r, 14, err, errlen) ? -1 : 0;
}

static int cl_shift_apply(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_mem *f = s->f;
    if (!f[SL_F_GCX]) {
        snprintf(err, errlen, "OpenCL backend: shift_apply: the model does not shift");
        return -1;
    }
    cl_uint n = (cl_uint)s->n;
    karg a[] = {AMEM(s->params), AU32(n), AMEM(s->u[SL_U_KIND]), AMEM(f[SL_F_X]),
                AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]), AMEM(f[SL_F_RHO]), AMEM(f[SL_F_GCX]),
                AMEM(f[SL_F_GCY]), AMEM(f[SL_F_GCZ]), AMEM(f[SL_F_SDRHO]), AMEM(f[SL_F_CX]),
                AMEM(f[SL_F_CY]), AMEM(f[SL_F_CZ])};
    return launch(s, K_SHIFT_APPLY, n, a, 14, err, errlen);
}

static int cl_health(sl_backend *b, sl_health *h, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n, nch = (cl_uint)s->nchunks, chunk = SL_CHUNK;
    cl_mem *f = s->f;
    karg a[] = {AMEM(s->params), AU32(nch), AU32(n), AU32(chunk), AMEM(s->u[SL_U_KIND]),
                AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]), AMEM(f[SL_F_VX]),
                AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]), AMEM(f[SL_F_RHO]), AMEM(s->chunk_first),
                AMEM(s->chunk_code), AMEM(s->chunk_real)};
    if (launch(s, K_HEALTH, nch, a, 15, err, errlen)) return -1;
    int32_t *first = malloc(nch * 4), *code = malloc(nch * 4);
    void *raw = malloc(nch * s->rs);
    double *dev = malloc(nch * sizeof(double));
    int rc = (!first || !code || !raw || !dev) ? -1 : 0;
    if (rc == 0) rc = read_buf(s, s->chunk_first, nch * 4, first, "health_chunk", err, errlen);
    if (rc == 0) rc = read_buf(s, s->chunk_code, nch * 4, code, "health_chunk", err, errlen);
    if (rc == 0) rc = read_buf(s, s->chunk_real, nch * s->rs, raw, "health_chunk", err, errlen);
    if (rc == 0) {
        sl_stage_from_real(dev, raw, nch, s->rs);
        sl_stage_health(h, first, code, dev, nch);
    }
    free(first); free(code); free(raw); free(dev);
    return rc;
}

static int copy_state(clstate *s, int to_backup, char *err, size_t errlen)
{
    for (int f = 0; f < SL_F_SORTED_COUNT + SL_U_COUNT; f++) {
        int real = f < SL_F_SORTED_COUNT;
        cl_mem live = real ? s->f[f] : s->u[f - SL_F_SORTED_COUNT];
        cl_mem bak = real ? s->backup[f] : s->ubackup[f - SL_F_SORTED_COUNT];
        if (!live) continue;
        size_t bytes = s->n * (real ? s->rs : 4);
        CLCHECK(clEnqueueCopyBuffer(s->q, to_backup ? live : bak, to_backup ? bak : live, 0, 0,
                                    bytes, 0, NULL, NULL), "state backup");
    }
    return 0;
}

static int cl_backup(sl_backend *b, char *err, size_t errlen) { return copy_state(S(b), 1, err, errlen); }
static int cl_restore(sl_backend *b, char *err, size_t errlen)
{
    S(b)->vl_ok = 0;
    return copy_state(S(b), 0, err, errlen);
}

static int cl_count_neighbours(sl_backend *b, uint32_t *count, uint32_t *idsum, uint32_t *idsq,
                               char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n;
    cl_mem *f = s->f;
    if (!list_ready(b, "count_neighbours", err, errlen)) return -1;
    karg a[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                AMEM(s->u[SL_U_ID]), AMEM(s->u[SL_U_KIND]), AMEM(s->cbeg), AMEM(s->cend),
                AMEM(s->vlist), AMEM(s->vcount), AMEM(s->nb_count), AMEM(s->nb_sum),
                AMEM(s->nb_sq)};
    if (launch(s, K_COUNT_NB, n, a, 14, err, errlen)) return -1;
    if (read_buf(s, s->nb_count, n * 4, count, "count_neighbours", err, errlen)) return -1;
    if (read_buf(s, s->nb_sum, n * 4, idsum, "count_neighbours", err, errlen)) return -1;
    return read_buf(s, s->nb_sq, n * 4, idsq, "count_neighbours", err, errlen);
}

static int cl_list_drift(sl_backend *b, double *d2, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n, nch = (cl_uint)s->nchunks, chunk = SL_CHUNK;
    cl_mem *f = s->f;
    if (!s->vl_ok) {
        *d2 = INFINITY;
        return 0;
    }
    karg a[] = {AMEM(s->params), AU32(nch), AU32(n), AU32(chunk), AMEM(f[SL_F_X]),
                AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]), AMEM(s->vref[0]), AMEM(s->vref[1]),
                AMEM(s->vref[2]), AMEM(s->chunk_real)};
    if (launch(s, K_VLIST_DRIFT, nch, a, 11, err, errlen)) return -1;
    return combine_chunks(s, nch, sl_combine_max, d2, "vlist_drift_chunk", err, errlen);
}

static int cl_list_reference(sl_backend *b, int a, void *dst, int *valid, char *err,
                             size_t errlen)
{
    clstate *s = S(b);
    *valid = s->vl_ok && a < b->model.dim;
    return *valid ? read_buf(s, s->vref[a], s->n * s->rs, dst, "Verlet list positions", err,
                             errlen)
                  : 0;
}

/* the longest list of the last build */
static int longest_list(clstate *s, size_t *need, char *err, size_t errlen)
{
    cl_uint n = (cl_uint)s->n, nch = (cl_uint)s->nchunks, chunk = SL_CHUNK;
    karg a[] = {AU32(nch), AU32(n), AU32(chunk), AMEM(s->vcount), AMEM(s->chunk_u32)};
    if (launch(s, K_MAX_U32, nch, a, 5, err, errlen)) return -1;
    cl_uint *v = calloc(nch, sizeof(cl_uint));
    int rc = v ? read_buf(s, s->chunk_u32, nch * 4, v, "max_u32_chunk", err, errlen) : -1;
    if (!v) snprintf(err, errlen, "OpenCL backend: out of host memory");
    *need = 0;
    for (cl_uint c = 0; rc == 0 && c < nch; c++) *need = v[c] > *need ? v[c] : *need;
    free(v);
    return rc;
}

/* a longer stride: a new list buffer and the parameter block that carries the stride */
static int grow_list(sl_backend *b, size_t stride, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_int e;
    unsigned char blob[sizeof(double) * 64];
    release_mem(&s->vlist);
    s->vlist = clCreateBuffer(s->ctx, CL_MEM_READ_WRITE, s->n * stride * 4 + 4, NULL, &e);
    if (e != CL_SUCCESS) {
        clfail(err, errlen, e, "clCreateBuffer", "the grown Verlet list");
        size_t used = strlen(err);
        snprintf(err + used, errlen - used, " (%zu entries per particle, %.1f MiB: a denser "
                 "liquid than the lattice; a smaller numerics.list_skin_over_h or "
                 "numerics.neighbour_list: cells needs less)", stride,
                 (double)s->n * stride * 4 / 1048576.0);
        return -1;
    }
    b->model.list_stride = stride;
    size_t psize = sl_params_fill(&b->model, blob);
    return write_buf(s, s->params, psize, blob, "parameter block", err, errlen);
}

static int cl_list_build(sl_backend *b, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint n = (cl_uint)s->n;
    cl_mem *f = s->f;
    if (!b->model.verlet_list) {
        snprintf(err, errlen, "OpenCL backend: list_build: the model keeps no Verlet list");
        return -1;
    }
    for (;;) {
        karg a[] = {AMEM(s->params), AU32(n), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]), AMEM(f[SL_F_Z]),
                    AMEM(s->u[SL_U_KIND]), AMEM(f[SL_F_GOX]), AMEM(f[SL_F_GOY]),
                    AMEM(f[SL_F_GOZ]), AMEM(s->cbeg), AMEM(s->cend), AMEM(s->vlist),
                    AMEM(s->vcount), AMEM(s->vref[0]), AMEM(s->vref[1]), AMEM(s->vref[2])};
        size_t need, stride = sl_model_vlist_stride(&b->model);
        if (launch(s, K_VLIST_BUILD, n, a, 16, err, errlen) ||
            longest_list(s, &need, err, errlen))
            return -1;
        size_t grown = sl_vlist_grow(need, stride);
        if (grown == stride) break;
        if (grow_list(b, grown, err, errlen) != 0) return -1;
    }
    s->vl_ok = 1;
    return 0;
}

static int cl_bodies_upload(sl_backend *b, const uint32_t *first, const double *r0, char *err,
                            size_t errlen)
{
    clstate *s = S(b);
    void *raw = malloc(sl_nonzero_count(s->np) * s->rs);
    double *comp = malloc(sl_nonzero_count(s->np) * sizeof(double));
    int rc = raw && comp ? write_buf(s, s->bfirst, (s->nb + 1) * 4, first, "body table", err, errlen) : -1;
    for (int a = 0; rc == 0 && a < 3; a++) {
        for (size_t k = 0; k < s->np; k++) comp[k] = r0[3 * k + a];
        sl_stage_to_real(raw, comp, s->np, s->rs);
        rc = write_buf(s, s->r0[a], s->np * s->rs, raw, "body offsets", err, errlen);
    }
    if (!raw || !comp) snprintf(err, errlen, "OpenCL backend: out of host memory");
    free(raw);
    free(comp);
    return rc;
}

static int body_slots(clstate *s, char *err, size_t errlen)
{
    cl_uint n = (cl_uint)s->n, id0 = (cl_uint)(s->n - s->np);
    karg a[] = {AU32(n), AU32(id0), AMEM(s->u[SL_U_KIND]), AMEM(s->u[SL_U_ID]), AMEM(s->slot)};
    return launch(s, K_BODY_SLOTS, n, a, 5, err, errlen);
}

static int cl_body_place(sl_backend *b, const double *state, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint np = (cl_uint)s->np;
    cl_mem *f = s->f;
    void *raw = malloc(s->nb * SL_BODY_STATE * s->rs);
    if (!raw) {
        snprintf(err, errlen, "OpenCL backend: out of host memory");
        return -1;
    }
    sl_stage_to_real(raw, state, s->nb * SL_BODY_STATE, s->rs);
    int rc = write_buf(s, s->bstate, s->nb * SL_BODY_STATE * s->rs, raw, "body state", err, errlen);
    free(raw);
    karg a[] = {AMEM(s->params), AU32(np), AMEM(s->slot), AMEM(s->u[SL_U_KIND]), AMEM(s->r0[0]),
                AMEM(s->r0[1]), AMEM(s->r0[2]), AMEM(s->bstate), AMEM(f[SL_F_X]), AMEM(f[SL_F_Y]),
                AMEM(f[SL_F_Z]), AMEM(f[SL_F_VX]), AMEM(f[SL_F_VY]), AMEM(f[SL_F_VZ]),
                AMEM(f[SL_F_CX]), AMEM(f[SL_F_CY]), AMEM(f[SL_F_CZ]), AMEM(f[SL_F_GOX]),
                AMEM(f[SL_F_GOY]), AMEM(f[SL_F_GOZ])};
    if (rc == 0) rc = body_slots(s, err, errlen);
    return rc == 0 ? launch(s, K_BODY_PLACE, np, a, 20, err, errlen) : -1;
}

static int cl_body_sums(sl_backend *b, double *sums, char *err, size_t errlen)
{
    clstate *s = S(b);
    cl_uint nb = (cl_uint)s->nb;
    cl_mem *f = s->f;
    karg a[] = {AMEM(s->params), AU32(nb), AMEM(s->bfirst), AMEM(s->slot), AMEM(s->r0[0]),
                AMEM(s->r0[1]), AMEM(s->r0[2]), AMEM(s->bstate), AMEM(f[SL_F_AX]),
                AMEM(f[SL_F_AY]), AMEM(f[SL_F_AZ]), AMEM(f[SL_F_MU]), AMEM(s->bsums)};
    if (body_slots(s, err, errlen) || launch(s, K_BODY_SUM, nb, a, 13, err, errlen)) return -1;
    void *raw = malloc(s->nb * SL_BODY_SUMS * s->rs);
    int rc = raw ? read_buf(s, s->bsums, s->nb * SL_BODY_SUMS * s->rs, raw, "body_sum", err, errlen) : -1;
    if (rc == 0) sl_stage_from_real(sums, raw, s->nb * SL_BODY_SUMS, s->rs);
    if (!raw) snprintf(err, errlen, "OpenCL backend: out of host memory");
    free(raw);
    return rc;
}

static int cl_finish(sl_backend *b, char *err, size_t errlen)
{
    CLCHECK(clFinish(S(b)->q), "the command queue");
    return 0;
}

static void cl_destroy(sl_backend *b)
{
    if (!b) return;
    clstate *s = S(b);
    if (s) {
        if (s->q) clFinish(s->q);
        for (int f = 0; f < SL_F_COUNT; f++) release_mem(&s->f[f]);
        for (int f = 0; f < SL_F_SORTED_COUNT; f++) release_mem(&s->backup[f]);
        for (int f = 0; f < SL_U_COUNT; f++) { release_mem(&s->u[f]); release_mem(&s->ubackup[f]); }
        cl_mem *misc[] = {&s->params, &s->pcell, &s->csum, &s->perm, &s->cbeg, &s->cend, &s->tmp, &s->utmp,
                          &s->chunk_real, &s->chunk_first, &s->chunk_code, &s->nb_count,
                          &s->nb_sum, &s->nb_sq, &s->bfirst, &s->slot, &s->r0[0], &s->r0[1],
                          &s->r0[2], &s->bstate, &s->bsums, &s->vlist, &s->vcount,
                          &s->vref[0], &s->vref[1], &s->vref[2], &s->chunk_u32};
        for (size_t i = 0; i < sizeof(misc) / sizeof(misc[0]); i++) release_mem(misc[i]);
        for (int k = 0; k < K_COUNT; k++) if (s->k[k]) clReleaseKernel(s->k[k]);
        for (int p = 0; p < 4; p++) if (s->prog[p]) clReleaseProgram(s->prog[p]);
        if (s->q) clReleaseCommandQueue(s->q);
        if (s->ctx) clReleaseContext(s->ctx);
        free(s);
    }
    free(b);
}

static const sl_backend_ops cl_ops = {
    cl_upload, cl_download, cl_read_field, cl_write_field, cl_read_ufield, cl_write_ufield,
    cl_sort, cl_walls, cl_eos, cl_rheology, cl_forces, cl_min_dtp, cl_sym_predict, cl_sym_correct, cl_verlet, cl_health,
    cl_backup, cl_restore, cl_count_neighbours, cl_finish, cl_destroy,
    cl_bodies_upload, cl_body_place, cl_body_sums, cl_list_drift, cl_list_build,
    cl_list_reference, cl_shift_prepare, cl_shift_apply, cl_fluid_sum, cl_set_body_force,
};

/* ---- devices ---- */

static int get_devices(cl_platform_id **plats, cl_uint *nplat, char *err, size_t errlen)
{
    cl_int e = clGetPlatformIDs(0, NULL, nplat);
    if (e != CL_SUCCESS || *nplat == 0) {
        snprintf(err, errlen, "OpenCL: no platform found (%s): install an OpenCL driver (e.g. "
                 "pocl-opencl-icd, see tools/install-deps.sh) or use --backend c",
                 e == CL_SUCCESS ? "none installed" : sl_cl_error_name(e));
        return -1;
    }
    *plats = calloc(*nplat, sizeof(cl_platform_id));
    if (!*plats) return -1;
    e = clGetPlatformIDs(*nplat, *plats, NULL);
    if (e != CL_SUCCESS) {
        free(*plats);
        *plats = NULL;
        return clfail(err, errlen, e, "clGetPlatformIDs", "the platform list");
    }
    return 0;
}

static int pick_device(int platform, int device, cl_device_id *out, char *desc, size_t desclen,
                       char *err, size_t errlen)
{
    cl_platform_id *plats = NULL;
    cl_uint nplat = 0;
    if (get_devices(&plats, &nplat, err, errlen) != 0) return -1;
    int found = -1;
    for (cl_uint p = 0; p < nplat && found < 0; p++) {
        if (platform >= 0 && (cl_uint)platform != p) continue;
        cl_uint nd = 0;
        if (clGetDeviceIDs(plats[p], CL_DEVICE_TYPE_ALL, 0, NULL, &nd) != CL_SUCCESS || nd == 0) continue;
        cl_device_id *devs = calloc(nd, sizeof(cl_device_id));
        if (!devs || clGetDeviceIDs(plats[p], CL_DEVICE_TYPE_ALL, nd, devs, NULL) != CL_SUCCESS) {
            free(devs);
            continue;
        }
        int d = device >= 0 ? device : 0;
        cl_bool avail = CL_FALSE;
        if ((cl_uint)d < nd)
            clGetDeviceInfo(devs[d], CL_DEVICE_AVAILABLE, sizeof(avail), &avail, NULL);
        if ((cl_uint)d < nd && !avail) {
            snprintf(err, errlen, "OpenCL: device %d of platform %u is not available", d, p);
            free(devs);
            free(plats);
            return -1;
        }
        if ((cl_uint)d < nd) {
            *out = devs[d];
            char pname[128] = "", dname[128] = "";
            clGetPlatformInfo(plats[p], CL_PLATFORM_NAME, sizeof(pname), pname, NULL);
            clGetDeviceInfo(devs[d], CL_DEVICE_NAME, sizeof(dname), dname, NULL);
            snprintf(desc, desclen, "OpenCL platform %u (%s) device %d (%s)", p, pname, d, dname);
            found = 0;
        }
        free(devs);
    }
    free(plats);
    if (found < 0 && platform >= 0 && (cl_uint)platform >= nplat)
        snprintf(err, errlen, "OpenCL: there is no platform %d (%u found; run 'sluice devices')",
                 platform, nplat);
    else if (found < 0)
        snprintf(err, errlen, "OpenCL: no device %d on platform %d (run 'sluice devices' to list them)",
                 device < 0 ? 0 : device, platform < 0 ? 0 : platform);
    return found;
}

int sl_opencl_list_devices(void)
{
    char err[256];
    cl_platform_id *plats = NULL;
    cl_uint nplat = 0;
    if (get_devices(&plats, &nplat, err, sizeof(err)) != 0) {
        printf("%s\n", err);
        return 0;
    }
    int total = 0;
    for (cl_uint p = 0; p < nplat; p++) {
        char name[256] = "", ver[256] = "";
        clGetPlatformInfo(plats[p], CL_PLATFORM_NAME, sizeof(name), name, NULL);
        clGetPlatformInfo(plats[p], CL_PLATFORM_VERSION, sizeof(ver), ver, NULL);
        printf("platform %u: %s (%s)\n", p, name, ver);
        cl_uint nd = 0;
        if (clGetDeviceIDs(plats[p], CL_DEVICE_TYPE_ALL, 0, NULL, &nd) != CL_SUCCESS) nd = 0;
        cl_device_id *devs = calloc(nd ? nd : 1, sizeof(cl_device_id));
        if (nd) clGetDeviceIDs(plats[p], CL_DEVICE_TYPE_ALL, nd, devs, NULL);
        for (cl_uint d = 0; d < nd; d++) {
            char dn[256] = "", ext[8192] = "";
            cl_ulong mem = 0;
            cl_uint cu = 0;
            clGetDeviceInfo(devs[d], CL_DEVICE_NAME, sizeof(dn), dn, NULL);
            clGetDeviceInfo(devs[d], CL_DEVICE_GLOBAL_MEM_SIZE, sizeof(mem), &mem, NULL);
            clGetDeviceInfo(devs[d], CL_DEVICE_MAX_COMPUTE_UNITS, sizeof(cu), &cu, NULL);
            clGetDeviceInfo(devs[d], CL_DEVICE_EXTENSIONS, sizeof(ext), ext, NULL);
            printf("  device %u: %s, %u compute units, %.1f GiB, float64 %s\n", d, dn, cu,
                   (double)mem / (1024.0 * 1024.0 * 1024.0), strstr(ext, "cl_khr_fp64") ? "yes" : "no");
            total++;
        }
        free(devs);
    }
    free(plats);
    return total;
}

int sl_opencl_device_count(char *why, size_t whylen)
{
    cl_platform_id *plats = NULL;
    cl_uint nplat = 0;
    if (get_devices(&plats, &nplat, why, whylen) != 0) return 0;
    int total = 0;
    for (cl_uint p = 0; p < nplat; p++) {
        cl_uint nd = 0;
        if (clGetDeviceIDs(plats[p], CL_DEVICE_TYPE_ALL, 0, NULL, &nd) == CL_SUCCESS) total += (int)nd;
    }
    free(plats);
    if (total == 0) snprintf(why, whylen, "%u OpenCL platform(s), none with a device", nplat);
    return total;
}


static int alloc_buffers(clstate *s, const sl_model *m, char *err, size_t errlen)
{
    cl_int e = CL_SUCCESS;
    size_t rs = s->rs;
#define MK(dst, bytes, what) do { dst = clCreateBuffer(s->ctx, CL_MEM_READ_WRITE, sl_nonzero(bytes), NULL, &e); \
    if (e != CL_SUCCESS) return clfail(err, errlen, e, "clCreateBuffer", what); } while (0)
    /* every field starts at zero, as the C backend's calloc: a stage that writes only some
     * particles (mDBC walls, the viscosity of fluid) leaves the rest equal on both */
    const cl_uint zero[2] = {0, 0};
    for (int f = 0; f < SL_F_COUNT; f++)
        if (sl_field_present(m, (sl_field)f)) {
            MK(s->f[f], s->n * rs, sl_field_name((sl_field)f));
            e = clEnqueueFillBuffer(s->q, s->f[f], zero, rs, 0, sl_nonzero(s->n * rs) / rs * rs, 0, NULL, NULL);
            if (e != CL_SUCCESS) return clfail(err, errlen, e, "clEnqueueFillBuffer", sl_field_name((sl_field)f));
        }
    for (int f = 0; f < SL_F_SORTED_COUNT; f++)
        if (s->f[f]) MK(s->backup[f], s->n * rs, "state backup");
    for (int f = 0; f < SL_U_COUNT; f++) {
        MK(s->u[f], s->n * 4, "id/kind");
        MK(s->ubackup[f], s->n * 4, "id/kind backup");
    }
    MK(s->pcell, s->n * 4, "particle cells");
    MK(s->csum, s->ncell_chunks * 4, "cell count chunk sums");
    MK(s->perm, s->n * 4, "sort permutation");
    MK(s->cbeg, s->ncells * 4, "cell begin");
    MK(s->cend, s->ncells * 4, "cell end");
    MK(s->tmp, s->n * rs, "reorder scratch");
    MK(s->utmp, s->n * 4, "reorder scratch");
    MK(s->chunk_real, s->nchunks * rs, "chunk results");
    MK(s->chunk_first, s->nchunks * 4, "chunk results");
    MK(s->chunk_code, s->nchunks * 4, "chunk results");
    MK(s->nb_count, s->n * 4, "neighbour counts");
    MK(s->nb_sum, s->n * 4, "neighbour counts");
    MK(s->nb_sq, s->n * 4, "neighbour counts");
    if (m->verlet_list) {
        MK(s->vlist, s->n * sl_model_vlist_stride(m) * 4, "Verlet list");
        MK(s->vcount, s->n * 4, "Verlet list counts");
        e = clEnqueueFillBuffer(s->q, s->vcount, zero, 4, 0, sl_nonzero(s->n * 4) / 4 * 4, 0,
                                NULL, NULL);
        if (e != CL_SUCCESS) return clfail(err, errlen, e, "clEnqueueFillBuffer", "Verlet list counts");
        MK(s->chunk_u32, s->nchunks * 4, "chunk results");
        for (int a = 0; a < m->dim; a++) MK(s->vref[a], s->n * rs, "Verlet list positions");
    }
    if (s->nb > 0) {
        MK(s->bfirst, (s->nb + 1) * 4, "body table");
        MK(s->slot, s->np * 4, "body slots");
        for (int a = 0; a < 3; a++) MK(s->r0[a], s->np * rs, "body offsets");
        MK(s->bstate, s->nb * SL_BODY_STATE * rs, "body state");
        MK(s->bsums, s->nb * SL_BODY_SUMS * rs, "body sums");
    }
#undef MK
    unsigned char blob[sizeof(double) * 64];
    size_t psize = sl_params_fill(m, blob);
    s->params = clCreateBuffer(s->ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, psize, blob, &e);
    if (e != CL_SUCCESS) return clfail(err, errlen, e, "clCreateBuffer", "parameter block");
    return 0;
}

static int check_device(clstate *s, const sl_model *m, char *err, size_t errlen)
{
    char ext[8192] = "";
    cl_ulong mem = 0, maxalloc = 0;
    CLCHECK(clGetDeviceInfo(s->dev, CL_DEVICE_EXTENSIONS, sizeof(ext), ext, NULL), "the device extensions");
    CLCHECK(clGetDeviceInfo(s->dev, CL_DEVICE_GLOBAL_MEM_SIZE, sizeof(mem), &mem, NULL), "the device memory");
    CLCHECK(clGetDeviceInfo(s->dev, CL_DEVICE_MAX_MEM_ALLOC_SIZE, sizeof(maxalloc), &maxalloc, NULL),
            "the device's largest buffer");
    if (m->float64 && !strstr(ext, "cl_khr_fp64")) {
        snprintf(err, errlen, "OpenCL: the device has no cl_khr_fp64, so numerics.precision: "
                 "float64 cannot run on it (use float32 or --backend c)");
        return -1;
    }
    double need = (double)s->n * (SL_F_COUNT + SL_F_SORTED_COUNT) * s->rs + (double)s->n * 56 +
                  (double)s->ncells * 8 + (double)s->n * sl_model_vlist_bytes_per_particle(m);
    mem = (cl_ulong)sl_fault_device_memory((double)mem);
    double list = (double)s->n * (double)sl_model_vlist_stride(m) * 4.0;
    if (need > (double)mem || (double)s->n * s->rs > (double)maxalloc || list > (double)maxalloc) {
        snprintf(err, errlen, "OpenCL: the scene needs about %.1f MiB of device memory, the device "
                 "has %.1f MiB (largest buffer %.1f MiB): use --backend c or a coarser numerics.dp",
                 need / 1048576.0, (double)mem / 1048576.0, (double)maxalloc / 1048576.0);
        return -1;
    }
    return 0;
}

int sl_backend_opencl_create(const sl_model *m, int platform, int device, sl_backend **out,
                             char *err, size_t errlen)
{
    sl_backend *b = calloc(1, sizeof(*b));
    clstate *s = calloc(1, sizeof(*s));
    if (!b || !s) {
        free(b); free(s);
        snprintf(err, errlen, "OpenCL backend: out of host memory");
        return -1;
    }
    b->ops = &cl_ops;
    b->impl = s;
    b->model = *m;
    s->rs = b->real_size = m->float64 ? 8 : 4;
    snprintf(b->name, sizeof(b->name), "opencl");
    s->n = m->n;
    s->ncells = (size_t)m->ncell[0] * m->ncell[1] * m->ncell[2];
    s->nchunks = (s->n + SL_CHUNK - 1) / SL_CHUNK;
    s->ncell_chunks = (s->ncells + SL_SCAN_CHUNK - 1) / SL_SCAN_CHUNK;
    s->nb = (size_t)m->nbodies;
    s->np = m->nbody_particles;
    cl_int e;
    int rc = pick_device(platform, device, &s->dev, b->device, sizeof(b->device), err, errlen);
    if (rc == 0) rc = check_device(s, m, err, errlen);
    if (rc == 0) {
        s->ctx = clCreateContext(NULL, 1, &s->dev, NULL, NULL, &e);
        if (e != CL_SUCCESS) rc = clfail(err, errlen, e, "clCreateContext", b->device);
    }
    if (rc == 0) {
        s->q = clCreateCommandQueue(s->ctx, s->dev, 0, &e);
        if (e != CL_SUCCESS) rc = clfail(err, errlen, e, "clCreateCommandQueue", b->device);
    }
    if (rc == 0) rc = build_all(s, m, err, errlen);
    if (rc == 0 && !s->exact_div_sqrt && !m->float64) {
        size_t used = strlen(b->device);
        snprintf(b->device + used, sizeof(b->device) - used, " [no correctly rounded float32 "
                 "divide/sqrt: results may differ from the C backend in the last bit]");
    }
    if (rc == 0) rc = alloc_buffers(s, m, err, errlen);
    if (rc != 0) {
        cl_destroy(b);
        return -1;
    }
    *out = b;
    return 0;
}
