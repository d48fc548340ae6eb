/* test_util.h: shared helpers of the sluice tests (random valid particle sets, small models). */
#ifndef SL_TEST_UTIL_H
#define SL_TEST_UTIL_H
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "sluice/backend.h"
#include "sluice/scene.h"
#include "params.h"
#include "sph_kernel.h"

/* the checkout whose cases/ the tests read: SLUICE_SOURCE_DIR when set (a build run from
 * another path, as on the GPU machine), else the source folder of this build */
static inline const char *tu_source_dir(void)
{
    const char *d = getenv("SLUICE_SOURCE_DIR");
    return d && d[0] ? d : SL_TEST_SOURCE_DIR;
}

/* xorshift64*: reproducible random numbers, independent of libc */
static inline double tu_rand(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}

/* a model for a box [0, len)^dim of n particles of spacing dp */
static inline sl_model tu_model(int dim, const int periodic[3], double len, double dp, size_t n,
                                int kernel, int visc, int float64)
{
    sl_model m;
    memset(&m, 0, sizeof(m));
    m.dim = dim;
    m.kernel = kernel;
    m.visc = visc;
    m.float64 = float64;
    m.h = 1.3 * dp;
    m.support = 2.0 * m.h;
    m.kernel_norm = sl_kernel_norm_host(kernel, dim, m.h);
    m.eta2 = 0.01 * m.h * m.h;
    for (int a = 0; a < 3; a++) {
        m.periodic[a] = a < dim ? periodic[a] : 0;
        m.lo[a] = 0.0;
        m.len[a] = a < dim ? len : 1.0;
        m.ncell[a] = a < dim ? (int)floor(len / m.support) : 1;
        m.cell_size[a] = m.len[a] / m.ncell[a];
    }
    m.rho0 = 1000.0;
    m.c0 = 20.0;
    m.tait_b = m.c0 * m.c0 * m.rho0 / 7.0;
    m.mass = m.rho0 * pow(dp, dim);
    m.nu0 = 1e-3;
    m.alpha = 0.05;
    m.delta = 0.1;
    m.use_delta = 1;
    m.hydrostatic = 1;
    m.gravity[dim - 1] = -9.81;
    m.rho_tol = 0.05;
    m.cfl = 0.2;
    m.viscous_dt_coef = 0.125;
    m.n = n;
    return m;
}

/* the model's neighbour grid rebuilt with cells of edge >= 2h / reach (1: 2h, 2: h) */
static inline void tu_cells(sl_model *m, int reach)
{
    m->cell_reach = reach;
    for (int a = 0; a < m->dim; a++) {
        m->ncell[a] = (int)floor(m->len[a] * reach / (m->support + m->list_skin));
        m->cell_size[a] = m->len[a] / m->ncell[a];
    }
}

/* n random particles in the model's box: random positions, velocities of 1 m/s scale,
 * densities within 1% of rho0, one in five a boundary particle (at rest) */
static inline void tu_random_particles(const sl_model *m, sl_particles *pt, uint64_t seed)
{
    uint64_t s = seed * 0x9E3779B97F4A7C15ull + 1;
    sl_particles_init(pt, m->dim, m->n);
    for (size_t i = 0; i < m->n; i++) {
        double r[3] = {0, 0, 0};
        for (int a = 0; a < m->dim; a++) r[a] = m->lo[a] + tu_rand(&s) * m->len[a] * 0.999999;
        int kind = tu_rand(&s) < 0.2 ? SL_KIND_BOUNDARY : SL_KIND_FLUID;
        sl_particles_push(pt, r, m->rho0 * (1.0 + 0.02 * (tu_rand(&s) - 0.5)), kind);
        if (kind == SL_KIND_FLUID) {
            pt->vx[i] = tu_rand(&s) - 0.5;
            pt->vy[i] = tu_rand(&s) - 0.5;
            pt->vz[i] = m->dim == 3 ? tu_rand(&s) - 0.5 : 0.0;
        }
    }
    /* ids are a random permutation, so the sort has real work to do */
    for (size_t i = m->n - 1; i > 0; i--) {
        size_t j = (size_t)(tu_rand(&s) * (double)(i + 1));
        uint32_t t = pt->id[i];
        pt->id[i] = pt->id[j];
        pt->id[j] = t;
    }
}

/* a shear-thinning yield-stress fluid whose viscosity spans the cap and the power law at the
 * random velocity gradients of the tests (about 1/dp) */
static inline void tu_hbp_fluid(sl_model *m)
{
    m->rheology = 1;
    m->visc = SL_VISC_LAMINAR;
    m->hbp_k = 0.2;
    m->hbp_n = 0.6;
    m->hbp_tau_y = 3.0;
    m->hbp_m = 0.05;
    m->hbp_mu_max = 2.0;
}

/* the C backend for m holding the random particles of seed (also left in *pt); NULL, with the
 * reason printed, when it cannot be made */
static inline sl_backend *tu_c_backend_random(const sl_model *m, uint64_t seed, sl_particles *pt)
{
    sl_backend *b = NULL;
    char err[1024];
    tu_random_particles(m, pt, seed);
    if (sl_backend_c_create(m, &b, err, sizeof(err)) != 0 ||
        b->ops->upload(b, pt, err, sizeof(err)) != 0) {
        printf("# C backend: %s\n", err);
        if (b) b->ops->destroy(b);
        return NULL;
    }
    return b;
}

/* 1: an OpenCL device builds the kernels; 0: there is no device (the OpenCL tests skip);
 * -1: there is a device but the backend fails on it (a kernel build error): the tests fail */
static inline int tu_have_opencl(void)
{
#ifdef SLUICE_HAVE_OPENCL
    char err[2048];
    if (sl_opencl_device_count(err, sizeof(err)) == 0) {
        printf("# no OpenCL device: %s\n", err);
        return 0;
    }
    sl_model m = tu_model(2, (int[3]){0, 0, 0}, 1.0, 0.1, 4, 0, 0, 0);
    sl_backend *b = NULL;
    if (sl_backend_opencl_create(&m, -1, -1, &b, err, sizeof(err)) != 0) {
        fprintf(stderr, "an OpenCL device is present, but the backend fails on it: %s\n", err);
        return -1;
    }
    b->ops->destroy(b);
    return 1;
#else
    printf("# built without OpenCL\n");
    return 0;
#endif
}

#endif
