/* rheology.h: Herschel-Bulkley-Papanastasiou (HBP) effective viscosity, thesis eq 3.17 and
 * section 3.2, written once for every backend.
 *
 *   gdot   = sqrt(2 D:D),  D = (grad v + grad v^T) / 2     (simple shear u = gdot y gives gdot)
 *   mu_eff = min(mu_max, k gdot^(n-1) + tau_y (1 - e^(-m gdot)) / gdot)
 *
 * The thesis writes tau_y / (2 gdot) for the yield term. That factor 1/2 is right only if its
 * gdot is the tensor rate |D_xy| = sqrt(D:D / 2) (half the engineering shear rate), and then its
 * power-law term would need (2 gdot)^(n-1). We use the engineering shear rate above with no 1/2,
 * so that the stress in simple shear is k gdot^n + tau_y (1 - e^(-m gdot)): Papanastasiou (1987)
 * and the Herschel-Bulkley profiles of docs/physics.md. At gdot -> 0 the yield term tends to
 * tau_y m (finite); k gdot^(n-1) diverges for n < 1, which the cap mu_max bounds.
 *
 * The velocity gradient is the standard SPH estimate
 *   (grad v)_a = sum_b (m / rho_b) (v_b - v_a) (x) grad_a W_ab
 * over fluid and wall neighbours; with mDBC a wall neighbour presents its no-slip velocity
 * (mdbc.h), with DBC its own (zero). With numerics.kernel_correction (the default) it is divided
 * by the discrete first moment -sum_b V_b F_ab r_ab^2 / dim, which is 1 for the continuous kernel
 * (a scalar form of the kernel-gradient correction of Bonet & Lok 1999). */
#ifndef SL_RHEOLOGY_H
#define SL_RHEOLOGY_H
#include "cells.h"
#include "sl_math.h"
#include "sph_kernel.h"

/* (1 - e^(-x)) / x for x >= 0 without cancellation: its alternating series below 0.5 (15
 * terms, first dropped below 2e-18), the direct form above */
static INLINE REAL sl_one_minus_exp_over(REAL x)
{
    if (x >= R(0.5)) return (R(1.0) - sl_exp(-x)) / x;
    REAL s = R(1.0);
    for (int k = 15; k >= 1; k--) s = R(1.0) - s * x / (REAL)(k + 1);
    return s;
}

static INLINE REAL sl_hbp_viscosity(CONST sl_params *P, REAL gdot)
{
    REAL power;
    if (P->hbp_n == R(1.0)) power = P->hbp_k;
    /* below 1e-30 (float denormals, which OpenCL 1.2 devices may flush) counts as at rest */
    else if (gdot > R(1e-30)) power = P->hbp_k * sl_pow(gdot, P->hbp_n - R(1.0));
    else power = P->hbp_n < R(1.0) ? P->hbp_mu_max : R(0.0);
    REAL yield = P->hbp_tau_y * P->hbp_m * sl_one_minus_exp_over(P->hbp_m * gdot);
    REAL mu = power + yield;
    return mu > P->hbp_mu_max ? P->hbp_mu_max : mu;
}

/* gdot = sqrt(2 D:D) of the velocity gradient G (row-major, G[3 r + c] = d v_r / d x_c) */
static INLINE REAL sl_shear_rate(const REAL *G, int three)
{
    const REAL dxy = R(0.5) * (G[1] + G[3]);
    REAL dd = G[0] * G[0] + G[4] * G[4] + R(2.0) * dxy * dxy;
    if (three) {
        const REAL dxz = R(0.5) * (G[2] + G[6]), dyz = R(0.5) * (G[5] + G[7]);
        dd += G[8] * G[8] + R(2.0) * (dxz * dxz + dyz * dyz);
    }
    return sl_sqrt(R(2.0) * dd);
}

/* What one pair adds to the velocity gradient of particle a, sum_b V_b (v_b - v_a) (x) grad W:
 * g[3 r + c] = V F (v_b - v_a)_r d_c (d = r_ab), and the kernel-correction moment V F r^2. No
 * sums, so that the C backend can evaluate a chunk of pairs in a vectorised loop. */
typedef struct sl_strain_terms {
    REAL g[9], mom;
} sl_strain_terms;

static SL_FLATTEN sl_strain_terms sl_strain_pair(CONST sl_params *P, sl_u32 j, REAL dx, REAL dy,
                                                 REAL dz, REAL r2, REAL vxa, REAL vya, REAL vza,
                                                 REAL inv_h, GLOBAL const REAL *vx,
                                                 GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                                 GLOBAL const REAL *wvx, GLOBAL const REAL *wvy,
                                                 GLOBAL const REAL *wvz, GLOBAL const REAL *rho,
                                                 GLOBAL const sl_u32 *kind)
{
    const int three = CFG(dim) == 3;
    const int mdbc = CFG(walls) == SL_WALLS_MDBC;
    const int wall = kind[j] != SL_KIND_FLUID;
    REAL vbx = vx[j], vby = vy[j], vbz = three ? vz[j] : R(0.0);
    if (mdbc) {
        /* both loaded, one selected (a branch-free form of mdbc && wall ? wvx[j] : vx[j]) */
        const REAL wbx = wvx[j], wby = wvy[j], wbz = three ? wvz[j] : R(0.0);
        vbx = wall ? wbx : vbx;
        vby = wall ? wby : vby;
        vbz = wall ? wbz : vbz;
    }
    const REAL s = P->mass / rho[j] * sl_kernel_f(P, sl_sqrt(r2) * inv_h);
    sl_strain_terms T;
    T.mom = s * r2;
    const REAL ux = s * (vbx - vxa), uy = s * (vby - vya), uz = s * (vbz - vza);
    T.g[0] = ux * dx; T.g[1] = ux * dy; T.g[2] = ux * dz;
    T.g[3] = uy * dx; T.g[4] = uy * dy; T.g[5] = uy * dz;
    T.g[6] = uz * dx; T.g[7] = uz * dy; T.g[8] = uz * dz;
    return T;
}

/* the sums, in the original order of the pair loop */
#define SL_STRAIN_ADD(T)                                                                          \
    do {                                                                                          \
        if (CFG(kernel_corr)) moment += (T).mom;                                                  \
        gxx += (T).g[0]; gxy += (T).g[1];                                                         \
        gyx += (T).g[3]; gyy += (T).g[4];                                                         \
        if (three) {                                                                              \
            gxz += (T).g[2]; gyz += (T).g[5];                                                     \
            gzx += (T).g[6]; gzy += (T).g[7]; gzz += (T).g[8];                                    \
        }                                                                                         \
    } while (0)

#ifdef SL_PAIR_SPLIT
#define SL_STRAIN_CHUNK 128
typedef struct sl_strain_batch {
    REAL g[9][SL_STRAIN_CHUNK], mom[SL_STRAIN_CHUNK];
} sl_strain_batch;

static SL_FLATTEN void sl_strain_eval_batch(CONST sl_params *P, uint nb, const sl_u32 *hit,
                                            const REAL *hsx, const REAL *hsy, const REAL *hsz,
                                            REAL xa, REAL ya, REAL za, REAL vxa, REAL vya,
                                            REAL vza, REAL inv_h, const REAL *x, const REAL *y,
                                            const REAL *z, const REAL *vx, const REAL *vy,
                                            const REAL *vz, const REAL *wvx, const REAL *wvy,
                                            const REAL *wvz, const REAL *rho,
                                            const sl_u32 *kind, sl_strain_batch *TB)
{
    SL_SIMD
    for (uint k = 0; k < nb; k++) {
        const sl_u32 j = hit[k];
        const REAL sx = hsx[k], sy = hsy[k], sz = hsz[k];
        SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);
        const sl_strain_terms T = sl_strain_pair(P, j, dx, dy, dz, r2, vxa, vya, vza, inv_h, vx,
                                                 vy, vz, wvx, wvy, wvz, rho, kind);
        for (int c = 0; c < 9; c++) TB->g[c][k] = T.g[c];
        TB->mom[k] = T.mom;
    }
}
#endif

/* The viscosity at a rigid body's surface, for its torque correction (src/bodies.c, docs/bodies.md
 * "Torque"): body particle i's velocity gradient from its fluid neighbours alone, with its own
 * mDBC no-slip velocity (mdbc.h; under DBC its rigid one) as the value at its position. The
 * one-sided sum A = sum_b V_b F (v_b - v_a) (x) r_ab is G M with the tensor moment
 * M = sum_b V_b F r_ab (x) r_ab, which is far from isotropic there (a particle dp below the
 * surface: -M_nn = 0.50, -M_tt = 0.25 on the lattice at h = 1.3 dp), so G = A M^-1, the full
 * correction of Bonet & Lok (1999), not the scalar one of the fluid. Only the surface layer gets
 * a viscosity: a particle whose fluid moment -tr M / dim is at least 0.2 (one dp below the
 * surface 0.37, two dp 0.06); deeper ones keep 0, and so does every wall particle. */
static SL_FLATTEN void sl_body_surface_viscosity(uint i, CONST sl_params *P,
                                 GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                                 GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                 GLOBAL const REAL *wvx, GLOBAL const REAL *wvy,
                                 GLOBAL const REAL *wvz, GLOBAL const REAL *rho,
                                 GLOBAL const sl_u32 *kind,
                                 GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                 GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                                 GLOBAL REAL *mu, GLOBAL REAL *gdot)
{
    const int three = CFG(dim) == 3;
    const int mdbc = CFG(walls) == SL_WALLS_MDBC;
    const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
    const REAL vxa = mdbc ? wvx[i] : vx[i], vya = mdbc ? wvy[i] : vy[i];
    const REAL vza = three ? (mdbc ? wvz[i] : vz[i]) : R(0.0);
    const REAL inv_h = R(1.0) / P->h;
    REAL A[9], M[9];
    for (int c = 0; c < 9; c++) A[c] = M[c] = R(0.0);
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, {
        if (kind[j] == (sl_u32)SL_KIND_FLUID) {
            const sl_strain_terms T = sl_strain_pair(P, j, dx, dy, dz, r2, vxa, vya, vza, inv_h,
                                                     vx, vy, vz, wvx, wvy, wvz, rho, kind);
            const REAL s = P->mass / rho[j] * sl_kernel_f(P, sl_sqrt(r2) * inv_h);
            const REAL d[3] = {dx, dy, dz};
            for (int c = 0; c < 9; c++) A[c] += T.g[c];
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++) M[3 * r + c] += s * d[r] * d[c];
        }
    })
    const REAL dimr = three ? R(3.0) : R(2.0);
    if (!(-(M[0] + M[4] + M[8]) >= R(0.2) * dimr)) return;
    /* Minv = M^-1 (2D: the xy block) */
    REAL Minv[9];
    for (int c = 0; c < 9; c++) Minv[c] = R(0.0);
    if (three) {
        Minv[0] = M[4] * M[8] - M[5] * M[7];
        Minv[1] = M[2] * M[7] - M[1] * M[8];
        Minv[2] = M[1] * M[5] - M[2] * M[4];
        Minv[3] = M[5] * M[6] - M[3] * M[8];
        Minv[4] = M[0] * M[8] - M[2] * M[6];
        Minv[5] = M[2] * M[3] - M[0] * M[5];
        Minv[6] = M[3] * M[7] - M[4] * M[6];
        Minv[7] = M[1] * M[6] - M[0] * M[7];
        Minv[8] = M[0] * M[4] - M[1] * M[3];
        const REAL det = M[0] * Minv[0] + M[1] * Minv[3] + M[2] * Minv[6];
        for (int c = 0; c < 9; c++) Minv[c] /= det;
    } else {
        const REAL det = M[0] * M[4] - M[1] * M[3];
        Minv[0] = M[4] / det;
        Minv[1] = -M[1] / det;
        Minv[3] = -M[3] / det;
        Minv[4] = M[0] / det;
    }
    REAL G[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            G[3 * r + c] = A[3 * r] * Minv[c] + A[3 * r + 1] * Minv[3 + c] + A[3 * r + 2] * Minv[6 + c];
    const REAL g = sl_shear_rate(G, three);
    gdot[i] = g;
    mu[i] = sl_hbp_viscosity(P, g);
}

/* shear rate and effective dynamic viscosity of fluid particle i; a body particle's from
 * sl_body_surface_viscosity, a wall's 0 (a wall or body neighbour takes the viscosity of the
 * fluid particle it interacts with, fluid.h) */
static SL_FLATTEN void k_strain_rate(uint i, CONST sl_params *P,
                                 GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                                 GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                 GLOBAL const REAL *wvx, GLOBAL const REAL *wvy,
                                 GLOBAL const REAL *wvz, GLOBAL const REAL *rho,
                                 GLOBAL const sl_u32 *kind,
                                 GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                 GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                                 GLOBAL REAL *mu, GLOBAL REAL *gdot SL_NL_PARAM)
{
    if (kind[i] != SL_KIND_FLUID) {
        mu[i] = R(0.0);
        gdot[i] = R(0.0);
        SL_NL_SKIP(i);
        if (CFG(bodies) && kind[i] >= (sl_u32)SL_KIND_BODY)
            sl_body_surface_viscosity(i, P, x, y, z, vx, vy, vz, wvx, wvy, wvz, rho, kind, cbeg,
                                      cend, vlist, vcount, mu, gdot);
        return;
    }
    const int three = CFG(dim) == 3;
    const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
    const REAL vxa = vx[i], vya = vy[i], vza = three ? vz[i] : R(0.0);
    const REAL inv_h = R(1.0) / P->h;
    REAL gxx = R(0.0), gxy = R(0.0), gxz = R(0.0), gyx = R(0.0), gyy = R(0.0), gyz = R(0.0);
    REAL gzx = R(0.0), gzy = R(0.0), gzz = R(0.0), moment = R(0.0);
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;

    /* one pair, evaluated and summed (OpenCL, CUDA) */
#define SL_STRAIN_ONE_PAIR                                                                        \
    const sl_strain_terms T = sl_strain_pair(P, j, dx, dy, dz, r2, vxa, vya, vza, inv_h, vx, vy,  \
                                             vz, wvx, wvy, wvz, rho, kind);                       \
    SL_STRAIN_ADD(T);
#ifdef SL_PAIR_SPLIT
    /* the C backend: the hits collected (and recorded for the force pass), their terms in a
     * vectorised loop per chunk, then the sums in the hits' order: the operations of the pair
     * loop below, in its order (kernels/fluid.h does the same for the forces) */
    SL_COLLECT_RECORDED_HITS(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                             hit_, hsx_, hsy_, hsz_, nb_);
    if (nb_ != SL_HIT_FULL) {
        for (uint c0_ = 0; c0_ < nb_; c0_ += SL_STRAIN_CHUNK) {
            const uint nc_ = nb_ - c0_ < SL_STRAIN_CHUNK ? nb_ - c0_ : SL_STRAIN_CHUNK;
            sl_strain_batch TB;
            sl_strain_eval_batch(P, nc_, hit_ + c0_, hsx_ + c0_, hsy_ + c0_, hsz_ + c0_, xa, ya,
                                 za, vxa, vya, vza, inv_h, x, y, z, vx, vy, vz, wvx, wvy, wvz,
                                 rho, kind, &TB);
            for (uint k_ = 0; k_ < nc_; k_++) {
                sl_strain_terms T;
                for (int c = 0; c < 9; c++) T.g[c] = TB.g[c][k_];
                T.mom = TB.mom[k_];
                SL_STRAIN_ADD(T);
            }
        }
    } else {
        SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                              { SL_STRAIN_ONE_PAIR })
    }
#else
    SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                          { SL_STRAIN_ONE_PAIR })
#endif
#undef SL_STRAIN_ONE_PAIR

    if (CFG(kernel_corr)) {
        /* sum V F r^2 = -dim for the continuous kernel (0.974 dim on the lattice at h/dp = 1.3):
         * without this the shear rate is 2.6 % low and a power-law flow 2.6 % slow */
        const REAL dimr = three ? R(3.0) : R(2.0);
        const REAL k = dimr / sl_max(-moment, R(0.8) * dimr);
        gxx *= k; gxy *= k; gxz *= k;
        gyx *= k; gyy *= k; gyz *= k;
        gzx *= k; gzy *= k; gzz *= k;
    }
    const REAL G[9] = {gxx, gxy, gxz, gyx, gyy, gyz, gzx, gzy, gzz};
    const REAL g = sl_shear_rate(G, three);
    gdot[i] = g;
    mu[i] = sl_hbp_viscosity(P, g);
}

#endif
