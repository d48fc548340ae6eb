/* integrate.h: time integration, thesis section 3.3, for every particle kind.
 * Symplectic (3.24-3.27), in the form DualSPHysics runs it (the thesis' 3.26 reads v^{n+1/2} +
 * dt/2 F^{n+1/2}; the standard second-order position-Verlet kick uses v^n + dt F^{n+1/2}):
 *   predictor: r' = r + dt/2 v,  v' = v + dt/2 F,  rho' = rho + dt/2 D          (state at n saved)
 *   corrector: v1 = v^n + dt F',  r1 = r' + dt/2 v1,
 *              rho1 = rho^n (2 - e)/(2 + e), e = -(D'/rho') dt   (Monaghan 2005)
 * Verlet (3.21-3.23), with a plain Euler step every verlet_steps steps to bind the even and odd
 * sequences (Verlet 1967; DualSPHysics VerletSteps).
 * Fluid particles move; fixed boundary particles keep position and zero velocity and their
 * density never drops below rho0. Periodic axes wrap positions into [lo, lo + len).
 * Positions are advanced with compensated (Kahan) summation: c holds the part of each
 * displacement the working-precision position could not take, and it is added back on the next
 * step. Without it a float32 position 4 cm from the origin drops any half-step displacement
 * below 1.9e-9 m, so slow particles freeze while others move (a Newtonian channel's lattice
 * broke after 6e4 steps, bench/README.md "Long-run stability"). */
#ifndef SL_INTEGRATE_H
#define SL_INTEGRATE_H
#include "cells.h"

static INLINE REAL sl_wall_density(CONST sl_params *P, REAL rho)
{
    return rho < P->rho0 ? P->rho0 : rho;
}

/* x + d, with c the running compensation of x (Kahan): only + and -, so every backend agrees */
static INLINE REAL sl_add_compensated(REAL x, REAL d, GLOBAL REAL *c, uint i)
{
    REAL y = d - c[i];
    REAL t = x + y;
    c[i] = (t - x) - y;
    return t;
}

/* moves particle i by (dx, dy, dz) and wraps it into the periodic axes */
static INLINE void sl_move(uint i, CONST sl_params *P, GLOBAL REAL *x, GLOBAL REAL *y,
                           GLOBAL REAL *z, GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz,
                           REAL dx, REAL dy, REAL dz)
{
    REAL nx = sl_add_compensated(x[i], dx, cx, i), ny = sl_add_compensated(y[i], dy, cy, i);
    x[i] = CFG(periodic_x) ? sl_wrap(nx, P->lo[0], P->len[0]) : nx;
    y[i] = CFG(periodic_y) ? sl_wrap(ny, P->lo[1], P->len[1]) : ny;
    if (CFG(dim) == 3) {
        REAL nz = sl_add_compensated(z[i], dz, cz, i);
        z[i] = CFG(periodic_z) ? sl_wrap(nz, P->lo[2], P->len[2]) : nz;
    }
}

static INLINE void k_sym_predict(uint i, CONST sl_params *P, REAL dt,
                                 GLOBAL const sl_u32 *kind,
                                 GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z,
                                 GLOBAL REAL *vx, GLOBAL REAL *vy, GLOBAL REAL *vz, GLOBAL REAL *rho,
                                 GLOBAL const REAL *ax, GLOBAL const REAL *ay, GLOBAL const REAL *az,
                                 GLOBAL const REAL *drho,
                                 GLOBAL REAL *vx0, GLOBAL REAL *vy0, GLOBAL REAL *vz0,
                                 GLOBAL REAL *rho_n,
                                 GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz)
{
    const int three = CFG(dim) == 3;
    const REAL hdt = R(0.5) * dt;
    REAL r = rho[i];
    rho_n[i] = r;
    r = r + hdt * drho[i];
    if (kind[i] != SL_KIND_FLUID) {
        rho[i] = sl_wall_density(P, r);
        vx0[i] = R(0.0); vy0[i] = R(0.0);
        if (three) vz0[i] = R(0.0);
        return;
    }
    rho[i] = r;
    REAL ux = vx[i], uy = vy[i], uz = three ? vz[i] : R(0.0);
    vx0[i] = ux; vy0[i] = uy;
    if (three) vz0[i] = uz;
    vx[i] = ux + hdt * ax[i];
    vy[i] = uy + hdt * ay[i];
    if (three) vz[i] = uz + hdt * az[i];
    sl_move(i, P, x, y, z, cx, cy, cz, hdt * ux, hdt * uy, hdt * uz);
}

static INLINE void k_sym_correct(uint i, CONST sl_params *P, REAL dt,
                                 GLOBAL const sl_u32 *kind,
                                 GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z,
                                 GLOBAL REAL *vx, GLOBAL REAL *vy, GLOBAL REAL *vz, GLOBAL REAL *rho,
                                 GLOBAL const REAL *ax, GLOBAL const REAL *ay, GLOBAL const REAL *az,
                                 GLOBAL const REAL *drho,
                                 GLOBAL const REAL *vx0, GLOBAL const REAL *vy0,
                                 GLOBAL const REAL *vz0, GLOBAL const REAL *rho_n,
                                 GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz)
{
    const int three = CFG(dim) == 3;
    const REAL e = -(drho[i] / rho[i]) * dt;
    const REAL r = rho_n[i] * (R(2.0) - e) / (R(2.0) + e);
    if (kind[i] != SL_KIND_FLUID) {
        rho[i] = sl_wall_density(P, r);
        return;
    }
    rho[i] = r;
    const REAL hdt = R(0.5) * dt;
    REAL ux = vx0[i] + dt * ax[i], uy = vy0[i] + dt * ay[i];
    REAL uz = three ? vz0[i] + dt * az[i] : R(0.0);
    vx[i] = ux;
    vy[i] = uy;
    if (three) vz[i] = uz;
    sl_move(i, P, x, y, z, cx, cy, cz, hdt * ux, hdt * uy, hdt * uz);
}

/* Verlet: v_prev/rho_prev hold the values at step n-1 on entry and at step n on exit */
static INLINE void k_verlet(uint i, CONST sl_params *P, REAL dt, int euler,
                            GLOBAL const sl_u32 *kind,
                            GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z,
                            GLOBAL REAL *vx, GLOBAL REAL *vy, GLOBAL REAL *vz, GLOBAL REAL *rho,
                            GLOBAL const REAL *ax, GLOBAL const REAL *ay, GLOBAL const REAL *az,
                            GLOBAL const REAL *drho,
                            GLOBAL REAL *vxp, GLOBAL REAL *vyp, GLOBAL REAL *vzp,
                            GLOBAL REAL *rhop,
                            GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz)
{
    const int three = CFG(dim) == 3;
    const REAL r = rho[i];
    const REAL rnew = euler ? r + dt * drho[i] : rhop[i] + R(2.0) * dt * drho[i];
    rhop[i] = r;
    if (kind[i] != SL_KIND_FLUID) {
        rho[i] = sl_wall_density(P, rnew);
        return;
    }
    rho[i] = rnew;
    const REAL hdt2 = R(0.5) * dt * dt;
    const REAL ux = vx[i], uy = vy[i], uz = three ? vz[i] : R(0.0);
    const REAL fx = ax[i], fy = ay[i], fz = three ? az[i] : R(0.0);
    vx[i] = euler ? ux + dt * fx : vxp[i] + R(2.0) * dt * fx;
    vy[i] = euler ? uy + dt * fy : vyp[i] + R(2.0) * dt * fy;
    if (three) vz[i] = euler ? uz + dt * fz : vzp[i] + R(2.0) * dt * fz;
    vxp[i] = ux;
    vyp[i] = uy;
    if (three) vzp[i] = uz;
    sl_move(i, P, x, y, z, cx, cy, cz, dt * ux + hdt2 * fx, dt * uy + hdt2 * fy,
            dt * uz + hdt2 * fz);
}

#endif
