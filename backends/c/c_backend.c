/* c_backend.c: the reference backend. Runs the kernel bodies of kernels/ as plain C loops over
 * the work-item index (OpenMP over i: every work-item writes only its own outputs).
 * Compiled twice, with REAL = float (suffix _f32) and REAL = double (suffix _f64). */
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include <math.h>
#include "sluice/backend.h"
/* the branch-free distance test of kernels/cells.h, in blocks of 64 candidates */
#define SL_PAIR_BLOCK 64
/* the force and strain-rate passes in two loops per chunk of hits: the pairs' terms (vectorised),
 * then their sums in order (kernels/cells.h SL_COLLECT_HITS, kernels/fluid.h, kernels/rheology.h) */
#define SL_PAIR_SPLIT
/* the stored neighbour list of kernels/cells.h: the strain-rate pass records, the force pass at
 * the same positions replays (same pairs, same order: the bytes of the other backends) */
#define SL_NEIGHBOUR_LIST
#include "cells.h"
#include "fluid.h"
#include "mdbc.h"
#include "rheology.h"
#include "integrate.h"
#include "shifting.h"
#include "bodies.h"
#include "reduce.h"
#include "staging.h"

#define SL_CAT2(a, b) a##_##b
#define SL_CAT(a, b) SL_CAT2(a, b)
#define SL_CNAME(name) SL_CAT(name, SL_CNAME_SUFFIX)


/* Light kernels (a few loads and stores per work-item) run on one thread below 8192 items,
 * where a parallel region costs more than it saves; heavy ones (a neighbour loop per item) go
 * parallel from 256 items. Each item writes only its own outputs, so the results do not depend
 * on the schedule (dynamic chunks of 64 for the heavy loops measured the same as static on the
 * 3D dam break: 36.3 vs 36.2 ms per step). */
#define SL_LOOP_WITH(n, PRAGMA, BODY)                                     \
    do {                                                                  \
        long n_ = (long)(n);                                              \
        _Pragma(PRAGMA)                                                   \
        for (long ii_ = 0; ii_ < n_; ii_++) {                             \
            uint i = (uint)ii_;                                           \
            BODY;                                                         \
        }                                                                 \
    } while (0)
#define SL_LOOP(n, BODY) \
    SL_LOOP_WITH(n, "omp parallel for schedule(static) if(n_ >= 8192)", BODY)
#define SL_LOOP_HEAVY(n, BODY) \
    SL_LOOP_WITH(n, "omp parallel for schedule(static) if(n_ >= 256)", BODY)

/* Flavours of the interaction loop (as GROMACS' nbnxm kernels): the switches that shape the
 * pair loop (dimension, kernel, viscosity model, wall model) are set to constants inside the
 * parallel region, so the compiler specialises each of the 16 copies and drops the code of the
 * modules a scene does not use. The other switches stay run-time branches. IEEE arithmetic with
 * contraction off is the same whether or not a switch is a constant, so the bytes do not change. */
#define SL_HEAVY_AS(s, DIM, KER, VISC, WALLS, BODY)                       \
    do {                                                                  \
        long n_ = (long)(s)->n;                                           \
        _Pragma("omp parallel if(n_ >= 256)")                             \
        {                                                                 \
            sl_params Pf_ = (s)->P;                                       \
            Pf_.dim = DIM;                                                \
            Pf_.kernel_kind = KER;                                        \
            Pf_.visc = VISC;                                              \
            Pf_.walls = WALLS;                                            \
            const sl_params *P = &Pf_;                                    \
            _Pragma("omp for schedule(static)")                           \
            for (long ii_ = 0; ii_ < n_; ii_++) {                         \
                uint i = (uint)ii_;                                       \
                BODY;                                                     \
            }                                                             \
        }                                                                 \
    } while (0)
#define SL_FLAVOUR_CASES_VW(base, s, DIM, KER, BODY)                                        \
    case base + 0: SL_HEAVY_AS(s, DIM, KER, SL_VISC_ARTIFICIAL, SL_WALLS_DBC, BODY); break;  \
    case base + 1: SL_HEAVY_AS(s, DIM, KER, SL_VISC_ARTIFICIAL, SL_WALLS_MDBC, BODY); break; \
    case base + 2: SL_HEAVY_AS(s, DIM, KER, SL_VISC_LAMINAR, SL_WALLS_DBC, BODY); break;     \
    case base + 3: SL_HEAVY_AS(s, DIM, KER, SL_VISC_LAMINAR, SL_WALLS_MDBC, BODY); break;
#define SL_HEAVY_FLAVOURED(s, BODY)                                                          \
    do {                                                                                     \
        const sl_params *Q_ = &(s)->P;                                                       \
        switch ((Q_->dim == 3) * 8 + (Q_->kernel_kind == SL_KERNEL_CUBIC) * 4 +             \
                (Q_->visc == SL_VISC_LAMINAR) * 2 + (Q_->walls == SL_WALLS_MDBC)) {          \
            SL_FLAVOUR_CASES_VW(0, s, 2, SL_KERNEL_WENDLAND, BODY)                           \
            SL_FLAVOUR_CASES_VW(4, s, 2, SL_KERNEL_CUBIC, BODY)                              \
            SL_FLAVOUR_CASES_VW(8, s, 3, SL_KERNEL_WENDLAND, BODY)                           \
            SL_FLAVOUR_CASES_VW(12, s, 3, SL_KERNEL_CUBIC, BODY)                             \
        }                                                                                    \
    } while (0)

size_t SL_CNAME(sl_params_fill)(const sl_model *m, void *blob)
{
    sl_params P;
    memset(&P, 0, sizeof(P));
    P.h = (REAL)m->h;
    P.support = (REAL)m->support;
    P.support2 = (REAL)(m->support * m->support);
    P.kernel_norm = (REAL)m->kernel_norm;
    P.grad_norm = (REAL)(m->kernel_norm / (m->h * m->h));
    P.eta2 = (REAL)m->eta2;
    for (int a = 0; a < 3; a++) {
        P.lo[a] = (REAL)m->lo[a];
        P.len[a] = (REAL)m->len[a];
        P.cell_size[a] = (REAL)m->cell_size[a];
        P.inv_cell[a] = (REAL)(1.0 / m->cell_size[a]);
        P.gravity[a] = (REAL)m->gravity[a];
        P.body_force[a] = (REAL)m->body_force[a];
        P.ncell[a] = m->ncell[a];
    }
    P.rho0 = (REAL)m->rho0;
    P.c0 = (REAL)m->c0;
    P.tait_b = (REAL)m->tait_b;
    P.mass = (REAL)m->mass;
    P.nu0 = (REAL)m->nu0;
    P.alpha = (REAL)m->alpha;
    P.delta = (REAL)m->delta;
    P.rho_tol = (REAL)m->rho_tol;
    P.hbp_k = (REAL)m->hbp_k;
    P.hbp_n = (REAL)m->hbp_n;
    P.hbp_tau_y = (REAL)m->hbp_tau_y;
    P.hbp_m = (REAL)m->hbp_m;
    P.hbp_mu_max = (REAL)m->hbp_mu_max;
    P.visc_dt_over_cfl = (REAL)(m->viscous_dt_coef / m->cfl);
    P.mdbc_det_min = (REAL)m->mdbc_det_min;
    P.shift_coef = (REAL)m->shift_coef;
    P.shift_free_surface = (REAL)m->shift_free_surface;
    P.rheology = m->rheology;
    P.walls = m->walls;
    P.kernel_corr = m->kernel_corr;
    P.bodies = m->nbodies > 0;
    P.cell_reach = sl_model_cell_reach(m);
    P.verlet_list = m->verlet_list != 0;
    P.list_stride = (sl_i32)sl_model_vlist_stride(m);
    P.list_r2 = (REAL)((m->support + m->list_skin) * (m->support + m->list_skin));
    P.dim = m->dim;
    P.kernel_kind = m->kernel;
    P.visc = m->visc;
    P.use_delta = m->use_delta;
    P.hydrostatic = m->hydrostatic;
    P.periodic_x = m->periodic[0];
    P.periodic_y = m->periodic[1];
    P.periodic_z = m->periodic[2];
    P.n = (sl_i32)m->n;
    memcpy(blob, &P, sizeof(P));
    return sizeof(P);
}

typedef struct cstate {
    sl_params P;
    size_t n, ncells, nchunks;
    REAL *f[SL_F_COUNT];
    REAL *backup[SL_F_SORTED_COUNT];
    sl_u32 *u[SL_U_COUNT], *ubackup[SL_U_COUNT];
    sl_u64 *key;
    sl_u32 *perm, *cbeg, *cend, *utmp;
    REAL *tmp, *chunk_real;
    double *chunk_double;
    sl_i32 *chunk_first, *chunk_code;
    size_t nb, np;                  /* bodies and body particles */
    sl_u32 *bfirst, *slot;
    REAL *r0[3], *bstate, *bsums;
    sl_nlist nl;                    /* with rheology: recorded by c_rheology */
    int nl_ready;                   /* the list holds the current positions and order */
    sl_u32 *vlist, *vcount, *chunk_u32;   /* the Verlet list (model.verlet_list) */
    REAL *vref[3];                  /* positions at its build */
    int vl_ok;                      /* built since the last sort, upload, id/kind write, restore */
} cstate;

static cstate *S(sl_backend *b) { return (cstate *)b->impl; }

static int fail(char *err, size_t len, const char *what)
{
    snprintf(err, len, "C backend: %s", what);
    return -1;
}

static int c_upload(sl_backend *b, const sl_particles *pt, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    s->vl_ok = 0;
    if (pt->n != s->n) return fail(err, errlen, "upload: particle count differs from the model");
    const double *src[SL_F_SORTED_COUNT];
    sl_stage_upload_sources(pt, src);
    for (int f = 0; f < SL_F_SORTED_COUNT; f++) {
        if (!s->f[f] || !src[f]) continue;
        for (size_t i = 0; i < s->n; i++) s->f[f][i] = (REAL)src[f][i];
    }
    for (size_t i = 0; i < s->n; i++) {
        s->u[SL_U_ID][i] = pt->id[i];
        s->u[SL_U_KIND][i] = (sl_u32)pt->kind[i];
    }
    return 0;
}

static int c_download(sl_backend *b, sl_particles *pt, char *err, size_t errlen)
{
    cstate *s = S(b);
    if (sl_particles_resize(pt, s->n) != 0) return fail(err, errlen, "download: out of memory");
    double *dst[11] = {pt->x, pt->y, pt->z, pt->vx, pt->vy, pt->vz, pt->rho, pt->p,
                       pt->gox, pt->goy, pt->goz};
    const sl_field from[11] = {SL_F_X, SL_F_Y, SL_F_Z, SL_F_VX, SL_F_VY, SL_F_VZ, SL_F_RHO, SL_F_P,
                               SL_F_GOX, SL_F_GOY, SL_F_GOZ};
    for (int k = 0; k < 11; k++)
        for (size_t i = 0; i < s->n; i++) dst[k][i] = s->f[from[k]] ? (double)s->f[from[k]][i] : 0.0;
    for (size_t i = 0; i < s->n; i++) {
        pt->id[i] = s->u[SL_U_ID][i];
        pt->kind[i] = (int32_t)s->u[SL_U_KIND][i];
    }
    return 0;
}

static int c_read_field(sl_backend *b, sl_field f, void *dst, char *err, size_t errlen)
{
    cstate *s = S(b);
    if (!s->f[f]) return fail(err, errlen, "read_field: field not allocated for this model");
    memcpy(dst, s->f[f], s->n * sizeof(REAL));
    return 0;
}

static int c_write_field(sl_backend *b, sl_field f, const void *src, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    if (!s->f[f]) return fail(err, errlen, "write_field: field not allocated for this model");
    memcpy(s->f[f], src, s->n * sizeof(REAL));
    return 0;
}

static int c_read_ufield(sl_backend *b, sl_ufield f, uint32_t *dst, char *err, size_t errlen)
{
    memcpy(dst, S(b)->u[f], S(b)->n * sizeof(sl_u32));
    return 0;
}

static int c_write_ufield(sl_backend *b, sl_ufield f, const uint32_t *src, char *err, size_t errlen)
{
    S(b)->vl_ok = 0;
    memcpy(S(b)->u[f], src, S(b)->n * sizeof(sl_u32));
    return 0;
}

static void swap_real(REAL **a, REAL **b) { REAL *t = *a; *a = *b; *b = t; }
static void swap_u32(sl_u32 **a, sl_u32 **b) { sl_u32 *t = *a; *a = *b; *b = t; }

/* The order (cell, id) is unique, so any correct sort gives the same permutation as the other
 * backends (OpenCL: the same counting sort with atomics, kernels/cells.h; CUDA: a radix sort).
 * Here: a serial counting sort by cell, then an insertion sort by id inside each cell (a few
 * dozen particles). Fills perm and the cell tables (an empty cell: begin = end = its place). */
static void sort_cells_then_ids(cstate *s)
{
    const sl_u64 *key = s->key;
    sl_u32 *perm = s->perm, *cbeg = s->cbeg, *cend = s->cend;
    size_t n = s->n, nc = s->ncells;
    memset(cbeg, 0, nc * sizeof(*cbeg));
    for (size_t i = 0; i < n; i++) cbeg[key[i] >> 32]++;
    sl_u32 off = 0;
    for (size_t c = 0; c < nc; c++) {
        cend[c] = off;
        off += cbeg[c];
    }
    for (size_t i = 0; i < n; i++) perm[cend[key[i] >> 32]++] = (sl_u32)i;
    for (size_t c = 0; c < nc; c++) {
        cbeg[c] = cend[c] - cbeg[c];
        for (sl_u32 j = cbeg[c] + 1; j < cend[c]; j++) {
            sl_u32 p = perm[j], k = j;
            sl_u64 kp = key[p];
            while (k > cbeg[c] && key[perm[k - 1]] > kp) {
                perm[k] = perm[k - 1];
                k--;
            }
            perm[k] = p;
        }
    }
}

static int c_sort(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    s->vl_ok = 0;
    const sl_params *P = &s->P;
    uint n = (uint)s->n;
    REAL **f = s->f;
    sl_u64 *key = s->key;
    sl_u32 *perm = s->perm;
    SL_LOOP(n, k_cell_keys(i, P, n, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], s->u[SL_U_ID], key, perm));
    sort_cells_then_ids(s);
    for (int a = 0; a < SL_F_SORTED_COUNT; a++) {
        if (!f[a]) continue;
        REAL *src = f[a], *dst = s->tmp;
        SL_LOOP(n, k_gather_real(i, perm, src, dst));
        swap_real(&f[a], &s->tmp);
    }
    for (int a = 0; a < SL_U_COUNT; a++) {
        sl_u32 *src = s->u[a], *dst = s->utmp;
        SL_LOOP(n, k_gather_u32(i, perm, src, dst));
        swap_u32(&s->u[a], &s->utmp);
    }
    return 0;
}

/* a pass of a model with a Verlet list needs one built since the last sort */
static int list_ready(cstate *s, const char *pass, char *err, size_t errlen)
{
    if (!s->P.verlet_list || s->vl_ok) return 1;
    snprintf(err, errlen, "C backend: %s: the Verlet list is not built (list_build after sort)",
             pass);
    return 0;
}

static int c_eos(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    const sl_params *P = &s->P;
    REAL *rho = s->f[SL_F_RHO], *p = s->f[SL_F_P];
    SL_LOOP(s->n, k_eos(i, P, rho, p));
    return 0;
}

static int c_walls(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    const sl_params *P = &s->P;
    REAL **f = s->f;
    if (P->walls != SL_WALLS_MDBC) return 0;
    if (!list_ready(s, "walls", err, errlen)) return -1;
    SL_LOOP_HEAVY(s->n, k_mdbc(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX], f[SL_F_VY],
                               f[SL_F_VZ], f[SL_F_RHO], s->u[SL_U_KIND], f[SL_F_GOX], f[SL_F_GOY],
                               f[SL_F_GOZ], s->bstate, s->cbeg, s->cend, s->vlist, s->vcount,
                               f[SL_F_WVX], f[SL_F_WVY], f[SL_F_WVZ]));
    return 0;
}

static int c_rheology(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    REAL **f = s->f;
    if (!s->P.rheology) return 0;
    if (!list_ready(s, "rheology", err, errlen)) return -1;
    s->nl.mode = SL_NL_RECORD;
    const sl_nlist *nl = s->P.verlet_list ? NULL : &s->nl;
    SL_HEAVY_FLAVOURED(s, k_strain_rate(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX],
                                        f[SL_F_VY], f[SL_F_VZ], f[SL_F_WVX], f[SL_F_WVY],
                                        f[SL_F_WVZ], f[SL_F_RHO], s->u[SL_U_KIND], s->cbeg,
                                        s->cend, s->vlist, s->vcount, f[SL_F_MU], f[SL_F_GDOT]
                                        SL_NL_ARG(nl)));
    s->nl_ready = nl != NULL;
    return 0;
}

static int c_forces(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    REAL **f = s->f;
    if (!list_ready(s, "forces", err, errlen)) return -1;
    if (s->P.kernel_corr == SL_KC_PAIR) {
        /* the factors first; this pass records the hits unless the strain-rate pass has */
        const int record = !s->P.rheology && !s->P.verlet_list;
        if (record) s->nl.mode = SL_NL_RECORD;
        const sl_nlist *rl = record ? &s->nl : NULL;
        SL_HEAVY_FLAVOURED(s, k_laminar_factor(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_RHO],
                                               s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist,
                                               s->vcount, f[SL_F_KC] SL_NL_ARG(rl)));
        if (record) s->nl_ready = 1;
    }
    s->nl.mode = SL_NL_REPLAY;
    const sl_nlist *nl = s->nl_ready ? &s->nl : NULL;
    s->nl_ready = 0;   /* one replay per recording */
    SL_HEAVY_FLAVOURED(s, k_fluid_forces(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX], f[SL_F_VY],
                                 f[SL_F_VZ], f[SL_F_RHO], f[SL_F_P], s->u[SL_U_KIND], s->cbeg,
                                 s->cend, s->vlist, s->vcount, f[SL_F_MU], f[SL_F_WVX],
                                 f[SL_F_WVY], f[SL_F_WVZ], f[SL_F_KC],
                                 f[SL_F_AX], f[SL_F_AY], f[SL_F_AZ], f[SL_F_DRHO], f[SL_F_DTP]
                                 SL_NL_ARG(nl)));
    return 0;
}

static int c_min_dtp(sl_backend *b, double *dt, char *err, size_t errlen)
{
    cstate *s = S(b);
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    REAL *v = s->f[SL_F_DTP], *out = s->chunk_real;
    SL_LOOP_HEAVY(nch, k_min_chunk(i, n, SL_CHUNK, v, out));
    double *d = s->chunk_double;
    for (uint c = 0; c < nch; c++) d[c] = (double)out[c];
    *dt = sl_combine_min(d, nch);
    return 0;
}

/* the arguments every integration kernel body takes after dt, in kernels/integrate.h order */
#define SL_INTEGRATION_FIELDS(s, f)                                                             \
    (s)->u[SL_U_KIND], f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ],     \
        f[SL_F_RHO], f[SL_F_AX], f[SL_F_AY], f[SL_F_AZ], f[SL_F_DRHO], f[SL_F_VX0], f[SL_F_VY0], \
        f[SL_F_VZ0], f[SL_F_RHO0], f[SL_F_CX], f[SL_F_CY], f[SL_F_CZ]

static int c_sym_predict(sl_backend *b, double dt, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    const sl_params *P = &s->P;
    REAL **f = s->f, rdt = (REAL)dt;
    SL_LOOP(s->n, k_sym_predict(i, P, rdt, SL_INTEGRATION_FIELDS(s, f)));
    return 0;
}

static int c_sym_correct(sl_backend *b, double dt, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    const sl_params *P = &s->P;
    REAL **f = s->f, rdt = (REAL)dt;
    SL_LOOP(s->n, k_sym_correct(i, P, rdt, SL_INTEGRATION_FIELDS(s, f)));
    return 0;
}

static int c_verlet(sl_backend *b, double dt, int euler, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    const sl_params *P = &s->P;
    REAL **f = s->f, rdt = (REAL)dt;
    SL_LOOP(s->n, k_verlet(i, P, rdt, euler, SL_INTEGRATION_FIELDS(s, f)));
    return 0;
}

static int c_shift_prepare(sl_backend *b, double dt, char *err, size_t errlen)
{
    cstate *s = S(b);
    REAL **f = s->f, rdt = (REAL)dt;
    if (!f[SL_F_GCX]) return fail(err, errlen, "shift_prepare: the model does not shift");
    if (!list_ready(s, "shift_prepare", err, errlen)) return -1;
    SL_HEAVY_FLAVOURED(s, k_shift_gradient(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_RHO],
                                           s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist,
                                           s->vcount, f[SL_F_GCX], f[SL_F_GCY], f[SL_F_GCZ]));
    const sl_params *P = &s->P;
    SL_LOOP(s->n, k_shift_displacement(i, P, rdt, s->u[SL_U_KIND], f[SL_F_VX], f[SL_F_VY],
                                       f[SL_F_VZ], f[SL_F_GCX], f[SL_F_GCY], f[SL_F_GCZ]));
    SL_HEAVY_FLAVOURED(s, k_shift_density(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
                                          s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount,
                                          f[SL_F_GCX], f[SL_F_GCY], f[SL_F_GCZ], f[SL_F_SDRHO]));
    return 0;
}

static int c_shift_apply(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    const sl_params *P = &s->P;
    REAL **f = s->f;
    if (!f[SL_F_GCX]) return fail(err, errlen, "shift_apply: the model does not shift");
    SL_LOOP(s->n, k_shift_apply(i, P, s->u[SL_U_KIND], f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
                                f[SL_F_RHO], f[SL_F_GCX], f[SL_F_GCY], f[SL_F_GCZ],
                                f[SL_F_SDRHO], f[SL_F_CX], f[SL_F_CY], f[SL_F_CZ]));
    return 0;
}

static int c_health(sl_backend *b, sl_health *h, char *err, size_t errlen)
{
    cstate *s = S(b);
    const sl_params *P = &s->P;
    REAL **f = s->f;
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    sl_i32 *first = s->chunk_first, *code = s->chunk_code;
    REAL *dev = s->chunk_real;
    SL_LOOP_HEAVY(nch, k_health_chunk(i, P, n, SL_CHUNK, s->u[SL_U_KIND], f[SL_F_X], f[SL_F_Y],
                                f[SL_F_Z], f[SL_F_VX], f[SL_F_VY], f[SL_F_VZ], f[SL_F_RHO],
                                first, code, dev));
    for (uint c = 0; c < nch; c++) s->chunk_double[c] = (double)dev[c];
    sl_stage_health(h, first, code, s->chunk_double, nch);
    return 0;
}

static int c_backup(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    for (int a = 0; a < SL_F_SORTED_COUNT; a++)
        if (s->f[a]) memcpy(s->backup[a], s->f[a], s->n * sizeof(REAL));
    for (int a = 0; a < SL_U_COUNT; a++) memcpy(s->ubackup[a], s->u[a], s->n * sizeof(sl_u32));
    return 0;
}

static int c_restore(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    s->vl_ok = 0;
    for (int a = 0; a < SL_F_SORTED_COUNT; a++)
        if (s->f[a]) memcpy(s->f[a], s->backup[a], s->n * sizeof(REAL));
    for (int a = 0; a < SL_U_COUNT; a++) memcpy(s->u[a], s->ubackup[a], s->n * sizeof(sl_u32));
    return 0;
}

static int c_count_neighbours(sl_backend *b, uint32_t *count, uint32_t *idsum, uint32_t *idsq,
                              char *err, size_t errlen)
{
    cstate *s = S(b);
    const sl_params *P = &s->P;
    REAL **f = s->f;
    if (!list_ready(s, "count_neighbours", err, errlen)) return -1;
    SL_LOOP_HEAVY(s->n, k_count_neighbours(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], s->u[SL_U_ID],
                                     s->u[SL_U_KIND], s->cbeg, s->cend, s->vlist, s->vcount,
                                     count, idsum, idsq));
    return 0;
}

static int c_list_drift(sl_backend *b, double *d2, char *err, size_t errlen)
{
    cstate *s = S(b);
    const sl_params *P = &s->P;
    REAL **f = s->f, *out = s->chunk_real;
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    if (!s->vl_ok) {
        *d2 = INFINITY;
        return 0;
    }
    SL_LOOP(nch, k_vlist_drift_chunk(i, P, n, SL_CHUNK, f[SL_F_X], f[SL_F_Y], f[SL_F_Z],
                                     s->vref[0], s->vref[1], s->vref[2], out));
    for (uint c = 0; c < nch; c++) s->chunk_double[c] = (double)out[c];
    *d2 = sl_combine_max(s->chunk_double, nch);
    return 0;
}

static int c_list_reference(sl_backend *b, int a, void *dst, int *valid, char *err,
                            size_t errlen)
{
    cstate *s = S(b);
    *valid = s->vl_ok && a < s->P.dim;
    if (*valid) memcpy(dst, s->vref[a], s->n * sizeof(REAL));
    return 0;
}

static sl_u32 c_longest_list(cstate *s)
{
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    sl_u32 *out = s->chunk_u32, m = 0;
    SL_LOOP(nch, k_max_u32_chunk(i, n, SL_CHUNK, s->vcount, out));
    for (uint c = 0; c < nch; c++) m = out[c] > m ? out[c] : m;
    return m;
}

static int c_list_build(sl_backend *b, char *err, size_t errlen)
{
    cstate *s = S(b);
    REAL **f = s->f;
    if (!s->P.verlet_list) return fail(err, errlen, "list_build: the model keeps no Verlet list");
    for (;;) {
        const sl_params *P = &s->P;
        SL_LOOP_HEAVY(s->n, k_vlist_build(i, P, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], s->u[SL_U_KIND],
                                          f[SL_F_GOX], f[SL_F_GOY], f[SL_F_GOZ], s->cbeg,
                                          s->cend, s->vlist, s->vcount, s->vref[0], s->vref[1],
                                          s->vref[2]));
        size_t need = c_longest_list(s), stride = sl_vlist_grow(need, (size_t)s->P.list_stride);
        if (stride == (size_t)s->P.list_stride) break;
        sl_u32 *grown = realloc(s->vlist, s->n * stride * sizeof(sl_u32) + sizeof(sl_u32));
        if (!grown) return fail(err, errlen, "list_build: out of memory growing the Verlet list");
        s->vlist = grown;
        s->P.list_stride = (sl_i32)stride;
        b->model.list_stride = stride;
    }
    s->vl_ok = 1;
    return 0;
}

static int c_bodies_upload(sl_backend *b, const uint32_t *first, const double *r0, char *err,
                           size_t errlen)
{
    cstate *s = S(b);
    for (size_t k = 0; k <= s->nb; k++) s->bfirst[k] = first[k];
    for (size_t k = 0; k < s->np; k++)
        for (int a = 0; a < 3; a++) s->r0[a][k] = (REAL)r0[3 * k + a];
    return 0;
}

static void c_body_slots(cstate *s)
{
    const sl_u32 id0 = (sl_u32)(s->n - s->np);
    sl_u32 *kind = s->u[SL_U_KIND], *id = s->u[SL_U_ID], *slot = s->slot;
    SL_LOOP(s->n, k_body_slots(i, id0, kind, id, slot));
}

static int c_body_place(sl_backend *b, const double *state, char *err, size_t errlen)
{
    cstate *s = S(b);
    s->nl_ready = 0;
    const sl_params *P = &s->P;
    REAL **f = s->f;
    for (size_t k = 0; k < s->nb * SL_BODY_STATE; k++) s->bstate[k] = (REAL)state[k];
    c_body_slots(s);
    SL_LOOP(s->np, k_body_place(i, P, s->slot, s->u[SL_U_KIND], s->r0[0], s->r0[1], s->r0[2],
                                s->bstate, f[SL_F_X], f[SL_F_Y], f[SL_F_Z], f[SL_F_VX],
                                f[SL_F_VY], f[SL_F_VZ], f[SL_F_CX], f[SL_F_CY], f[SL_F_CZ],
                                f[SL_F_GOX], f[SL_F_GOY], f[SL_F_GOZ]));
    return 0;
}

static int c_body_sums(sl_backend *b, double *sums, char *err, size_t errlen)
{
    cstate *s = S(b);
    const sl_params *P = &s->P;
    REAL **f = s->f;
    c_body_slots(s);
    SL_LOOP(s->nb, k_body_sum(i, P, s->bfirst, s->slot, s->r0[0], s->r0[1], s->r0[2], s->bstate,
                              f[SL_F_AX], f[SL_F_AY], f[SL_F_AZ], f[SL_F_MU], s->bsums));
    for (size_t k = 0; k < s->nb * SL_BODY_SUMS; k++) sums[k] = (double)s->bsums[k];
    return 0;
}

static int c_fluid_sum(sl_backend *b, sl_field f, double *sum, char *err, size_t errlen)
{
    cstate *s = S(b);
    if (!s->f[f]) {
        snprintf(err, errlen, "C backend: fluid_sum: field %s is not held", sl_field_name(f));
        return -1;
    }
    uint n = (uint)s->n, nch = (uint)s->nchunks;
    const sl_u32 *kind = s->u[SL_U_KIND];
    const REAL *v = s->f[f];
    REAL *out = s->chunk_real;
    SL_LOOP_HEAVY(nch, k_fluid_sum_chunk(i, n, SL_CHUNK, kind, v, out));
    double *d = s->chunk_double;
    for (uint c = 0; c < nch; c++) d[c] = (double)out[c];
    *sum = sl_combine_sum(d, nch);
    return 0;
}

static int c_set_body_force(sl_backend *b, const double force[3], char *err, size_t errlen)
{
    cstate *s = S(b);
    for (int a = 0; a < 3; a++) {
        b->model.body_force[a] = force[a];
        s->P.body_force[a] = (REAL)force[a];
    }
    return 0;
}

static int c_finish(sl_backend *b, char *err, size_t errlen) { return 0; }

static void c_destroy(sl_backend *b)
{
    if (!b) return;
    cstate *s = S(b);
    if (s) {
        for (int a = 0; a < SL_F_COUNT; a++) free(s->f[a]);
        for (int a = 0; a < SL_F_SORTED_COUNT; a++) free(s->backup[a]);
        for (int a = 0; a < SL_U_COUNT; a++) {
            free(s->u[a]);
            free(s->ubackup[a]);
        }
        free(s->key); free(s->perm); free(s->cbeg); free(s->cend); free(s->utmp);
        free(s->nl.j); free(s->nl.img); free(s->nl.count);
        free(s->vlist); free(s->vcount); free(s->chunk_u32);
        for (int a = 0; a < 3; a++) free(s->vref[a]);
        free(s->tmp); free(s->chunk_real); free(s->chunk_double); free(s->chunk_first); free(s->chunk_code);
        free(s->bfirst); free(s->slot); free(s->bstate); free(s->bsums);
        for (int a = 0; a < 3; a++) free(s->r0[a]);
        free(s);
    }
    free(b);
}

static const sl_backend_ops c_ops = {
    c_upload, c_download, c_read_field, c_write_field, c_read_ufield, c_write_ufield,
    c_sort, c_walls, c_eos, c_rheology, c_forces, c_min_dtp, c_sym_predict, c_sym_correct, c_verlet, c_health,
    c_backup, c_restore, c_count_neighbours, c_finish, c_destroy,
    c_bodies_upload, c_body_place, c_body_sums, c_list_drift, c_list_build, c_list_reference,
    c_shift_prepare, c_shift_apply, c_fluid_sum, c_set_body_force,
};

static int alloc_all(cstate *s, const sl_model *m)
{
    int ok = 1;
#define ALLOC(ptr, count) do { ptr = calloc((count) > 0 ? (count) : 1, sizeof(*(ptr))); ok = ok && ptr; } while (0)
    for (int a = 0; a < SL_F_COUNT; a++)
        if (sl_field_present(m, (sl_field)a)) ALLOC(s->f[a], s->n);
    for (int a = 0; a < SL_F_SORTED_COUNT; a++)
        if (s->f[a]) ALLOC(s->backup[a], s->n);
    for (int a = 0; a < SL_U_COUNT; a++) {
        ALLOC(s->u[a], s->n);
        ALLOC(s->ubackup[a], s->n);
    }
    ALLOC(s->key, s->n); ALLOC(s->perm, s->n);
    ALLOC(s->cbeg, s->ncells); ALLOC(s->cend, s->ncells);
    ALLOC(s->utmp, s->n); ALLOC(s->tmp, s->n);
    ALLOC(s->chunk_real, s->nchunks); ALLOC(s->chunk_double, s->nchunks); ALLOC(s->chunk_first, s->nchunks);
    ALLOC(s->chunk_code, s->nchunks);
    if (m->verlet_list) {
        ALLOC(s->vlist, s->n * sl_model_vlist_stride(m));
        ALLOC(s->vcount, s->n);
        ALLOC(s->chunk_u32, s->nchunks);
        for (int a = 0; a < m->dim; a++) ALLOC(s->vref[a], s->n);
    }
    if ((m->rheology || m->kernel_corr == SL_KC_PAIR) && !m->verlet_list) {
        s->nl.stride = (sl_u32)sl_model_nlist_stride(m);
        ALLOC(s->nl.j, s->n * s->nl.stride);
        ALLOC(s->nl.count, s->n);
        if (m->periodic[0] || m->periodic[1] || m->periodic[2]) ALLOC(s->nl.img, s->n * s->nl.stride);
    }
    if (s->nb > 0) {
        ALLOC(s->bfirst, s->nb + 1); ALLOC(s->slot, s->np);
        ALLOC(s->bstate, s->nb * SL_BODY_STATE); ALLOC(s->bsums, s->nb * SL_BODY_SUMS);
        for (int a = 0; a < 3; a++) ALLOC(s->r0[a], s->np);
    }
#undef ALLOC
    return ok ? 0 : -1;
}

int SL_CNAME(sl_backend_c_create)(const sl_model *m, sl_backend **out, char *err, size_t errlen)
{
    sl_backend *b = calloc(1, sizeof(*b));
    cstate *s = calloc(1, sizeof(*s));
    if (!b || !s) {
        free(b); free(s);
        return fail(err, errlen, "out of memory");
    }
    b->ops = &c_ops;
    b->impl = s;
    b->model = *m;
    b->real_size = sizeof(REAL);
    snprintf(b->name, sizeof(b->name), "c");
    snprintf(b->device, sizeof(b->device), "%s, C loops, %s, %d OpenMP threads",
             sl_host_cpu_name(), sizeof(REAL) == 8 ? "float64" : "float32", sl_openmp_threads());
    SL_CNAME(sl_params_fill)(m, &s->P);
    s->n = m->n;
    s->ncells = (size_t)m->ncell[0] * m->ncell[1] * m->ncell[2];
    s->nchunks = (s->n + SL_CHUNK - 1) / SL_CHUNK;
    s->nb = (size_t)m->nbodies;
    s->np = m->nbody_particles;
    if (alloc_all(s, m) != 0) {
        c_destroy(b);
        snprintf(err, errlen, "C backend: cannot allocate buffers for %zu particles", m->n);
        return -1;
    }
    *out = b;
    return 0;
}
