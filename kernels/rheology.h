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

/* shear rate and effective dynamic viscosity of fluid particle i (walls get 0: a wall
 * neighbour takes the viscosity of the fluid particle it interacts with) */
static INLINE void k_strain_rate(uint i, CONST sl_params *P,
                                 GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                                 GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                 GLOBAL const REAL *wvx, GLOBAL const REAL *wvy,
                                 GLOBAL const REAL *wvz, GLOBAL const REAL *rho,
                                 GLOBAL const sl_u32 *kind,
                                 GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                 GLOBAL REAL *mu, GLOBAL REAL *gdot SL_NL_PARAM)
{
    if (kind[i] != SL_KIND_FLUID) {
        mu[i] = R(0.0);
        gdot[i] = R(0.0);
        SL_NL_SKIP(i);
        return;
    }
    const int three = CFG(dim) == 3;
    const int mdbc = CFG(walls) == SL_WALLS_MDBC;
    const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
    const REAL vxa = vx[i], vya = vy[i], vza = three ? vz[i] : R(0.0);
    const REAL m = P->mass, inv_h = R(1.0) / P->h;
    REAL gxx = R(0.0), gxy = R(0.0), gxz = R(0.0), gyx = R(0.0), gyy = R(0.0), gyz = R(0.0);
    REAL gzx = R(0.0), gzy = R(0.0), gzz = R(0.0), moment = R(0.0);
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;

    SL_FOR_EACH_LISTED_PAIR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, {
        const int wall = kind[j] != SL_KIND_FLUID;
        const REAL vbx = mdbc && wall ? wvx[j] : vx[j];
        const REAL vby = mdbc && wall ? wvy[j] : vy[j];
        const REAL vbz = three ? (mdbc && wall ? wvz[j] : vz[j]) : R(0.0);
        const REAL s = m / rho[j] * sl_kernel_f(P, sl_sqrt(r2) * inv_h);
        if (CFG(kernel_corr)) moment += s * r2;
        const REAL ux = s * (vbx - vxa), uy = s * (vby - vya), uz = s * (vbz - vza);
        gxx += ux * dx; gxy += ux * dy;
        gyx += uy * dx; gyy += uy * dy;
        if (three) {
            gxz += ux * dz; gyz += uy * dz;
            gzx += uz * dx; gzy += uz * dy; gzz += uz * dz;
        }
    })

    if (CFG(kernel_corr)) {
        /* sum V F r^2 = -dim for the continuous kernel (0.974 dim on the lattice at h/dp = 1.3):
         * without this the shear rate is 2.6 % low and a power-law flow 2.6 % slow */
        const REAL dimr = three ? R(3.0) : R(2.0);
        const REAL k = dimr / sl_max(-moment, R(0.8) * dimr);
        gxx *= k; gxy *= k; gxz *= k;
        gyx *= k; gyy *= k; gyz *= k;
        gzx *= k; gzy *= k; gzz *= k;
    }
    const REAL dxy = R(0.5) * (gxy + gyx);
    REAL dd = gxx * gxx + gyy * gyy + R(2.0) * dxy * dxy;
    if (three) {
        const REAL dxz = R(0.5) * (gxz + gzx), dyz = R(0.5) * (gyz + gzy);
        dd += gzz * gzz + R(2.0) * (dxz * dxz + dyz * dyz);
    }
    const REAL g = sl_sqrt(R(2.0) * dd);
    gdot[i] = g;
    mu[i] = sl_hbp_viscosity(P, g);
}

#endif
