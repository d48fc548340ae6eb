/* mdbc.h: modified dynamic boundary condition (English et al. 2022; thesis 3.4.3), written once
 * for every backend.
 *
 * Each wall particle b carries its ghost offset o_b (src/setup.c, from the geometry): the ghost
 * node g = x_b + o_b is x_b mirrored across the wall interface (half a spacing outside the first
 * wall layer) along the wall normal, or through the interface corner / the curved interface of a
 * pipe. At g the fluid density and its gradient come from the first-order consistent
 * interpolation of Liu & Liu (2006), the 3x3 (2D) or 4x4 (3D) system of eq 3.31:
 *
 *   sum_j V_j [ W      (x_j - g) W     ] [ rho_g      ]   [ sum_j V_j rho_j W      ]
 *   sum_j V_j [ dW/dg  (x_j - g) dW/dg ] [ grad rho_g ] = [ sum_j V_j rho_j dW/dg  ]
 *
 * over fluid neighbours j of g, V_j = m / rho_j. Then rho_b = rho_g + (x_b - g) . grad rho_g.
 * Where |det A| < mdbc_det_min (too few fluid neighbours to fix a gradient) the zeroth-order
 * Shepard value rho_g = sum V rho W / sum V W is used; with no fluid neighbour at all, rho0.
 * As with DBC, rho_b never drops below rho0, so walls do not pull fluid (docs/physics.md).
 *
 * No-slip: the wall presents to the viscous term and to the velocity gradient the velocity
 * 2 v_wall - v_g, with v_g the fluid velocity at g from the same first-order system (columns
 * for vx, vy, vz beside rho; Shepard where the system is ill-conditioned) and v_wall = 0 for
 * fixed walls. A Shepard v_g alone is biased towards the interior next to a wall (the ghost's
 * support is cut by it), which adds wall friction: 2.4 % low flow rate at 20 particles across
 * the Newtonian channel.
 * Body particles take part in the same way with their ghost offsets (kernels/bodies.h: mirrored
 * across the body's analytic surface, rotating with it): they show 2 v_s - v_g, with v_s the
 * body's rigid velocity at the surface point s = x_b + o_b / 2 between particle and ghost,
 * v_s = v_b + Omega x o_b / 2, and keep their continuity density. (2 v_b - v_g, the particle's
 * own velocity in place of v_s, shows the liquid a surface turning slower than the body by
 * Omega times the depth: a torque-free circle then spun 1.8 x half the shear rate at 5.7 dp in
 * Stokes flow; docs/bodies.md.) A cluster's particles (no analytic surface) show v_rigid. */
#ifndef SL_MDBC_H
#define SL_MDBC_H
#include "bodies.h"
#include "cells.h"
#include "integrate.h"
#include "sph_kernel.h"

/* Solves the n x n system A S = B (n <= 4, row-major a[16]) for nrhs right-hand sides (the
 * columns of b[16], row-major, b[r * 4 + k]) by Gaussian elimination with partial pivoting in a
 * fixed order; returns the determinant (0 when singular: then b is left unsolved). */
static INLINE REAL sl_solve_small(int n, int nrhs, REAL *a, REAL *b)
{
    REAL det = R(1.0);
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (sl_fabs(a[r * 4 + c]) > sl_fabs(a[piv * 4 + c])) piv = r;
        if (a[piv * 4 + c] == R(0.0)) return R(0.0);
        if (piv != c) {
            for (int k = 0; k < n; k++) {
                REAL t = a[c * 4 + k]; a[c * 4 + k] = a[piv * 4 + k]; a[piv * 4 + k] = t;
            }
            for (int k = 0; k < nrhs; k++) {
                REAL t = b[c * 4 + k]; b[c * 4 + k] = b[piv * 4 + k]; b[piv * 4 + k] = t;
            }
            det = -det;
        }
        det = det * a[c * 4 + c];
        for (int r = c + 1; r < n; r++) {
            REAL l = a[r * 4 + c] / a[c * 4 + c];
            for (int k = c; k < n; k++) a[r * 4 + k] = a[r * 4 + k] - l * a[c * 4 + k];
            for (int k = 0; k < nrhs; k++) b[r * 4 + k] = b[r * 4 + k] - l * b[c * 4 + k];
        }
    }
    for (int r = n - 1; r >= 0; r--)
        for (int k = 0; k < nrhs; k++) {
            REAL s = b[r * 4 + k];
            for (int c = r + 1; c < n; c++) s = s - a[r * 4 + c] * b[c * 4 + k];
            b[r * 4 + k] = s / a[r * 4 + r];
        }
    return det;
}

/* density and no-slip velocity of wall particle i from its ghost node */
static INLINE void k_mdbc(uint i, CONST sl_params *P,
                          GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                          GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                          GLOBAL REAL *rho, GLOBAL const sl_u32 *kind,
                          GLOBAL const REAL *gox, GLOBAL const REAL *goy, GLOBAL const REAL *goz,
                          GLOBAL const REAL *bstate,
                          GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                          GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                          GLOBAL REAL *wvx, GLOBAL REAL *wvy, GLOBAL REAL *wvz)
{
    if (kind[i] == SL_KIND_FLUID) return;
    const int three = CFG(dim) == 3, n = three ? 4 : 3;
    const REAL ox = gox[i], oy = goy[i], oz = three ? goz[i] : R(0.0);
    /* a body particle keeps its continuity density; with a ghost (analytic shapes) it shows
     * the no-slip velocity 2 v_s - v_g, else its rigid velocity */
    const int body = CFG(bodies) && kind[i] >= (sl_u32)SL_KIND_BODY;
    if (body & (ox == R(0.0)) & (oy == R(0.0)) & (oz == R(0.0))) {
        wvx[i] = vx[i];
        wvy[i] = vy[i];
        if (three) wvz[i] = vz[i];
        return;
    }
    REAL gx, gy, gz;
    sl_ghost_node(P, x[i], y[i], three ? z[i] : R(0.0), ox, oy, oz, &gx, &gy, &gz);
    const REAL m = P->mass, inv_h = R(1.0) / P->h;
    /* columns of b: rho, vx, vy (, vz in 3D): n of them, as many as unknowns */
    REAL a[16], b[16];
    for (int k = 0; k < 16; k++) {
        a[k] = R(0.0);
        b[k] = R(0.0);
    }
    const int cx = sl_cell_coord(gx, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(gy, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(gz, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;

    /* d = g - x_j, so x_j - g = -d and dW/dg = F d */
#define SL_MDBC_ONE_PAIR                                                                          \
    {                                                                                             \
        if (kind[j] != SL_KIND_FLUID) continue;                                                   \
        const REAL q = sl_sqrt(r2) * inv_h;                                                       \
        const REAL vol = m / rho[j];                                                              \
        const REAL w = vol * sl_kernel_w(P, q), f = vol * sl_kernel_f(P, q);                      \
        const REAL d[3] = {dx, dy, dz};                                                           \
        REAL row[4] = {w, f * dx, f * dy, f * dz};                                                \
        const REAL val[4] = {rho[j], vx[j], vy[j], three ? vz[j] : R(0.0)};                       \
        for (int r = 0; r < n; r++) {                                                             \
            a[r * 4] += row[r];                                                                   \
            for (int c = 1; c < n; c++) a[r * 4 + c] -= d[c - 1] * row[r];                        \
            for (int k = 0; k < n; k++) b[r * 4 + k] += val[k] * row[r];                          \
        }                                                                                         \
    }
    /* with a Verlet list, a fixed wall's ghost has its own (k_vlist_build); a body particle's
     * ghost turns with the body, so it walks the cells of the last build */
    if (CFG(verlet_list)) {
        if (!body) {
            SL_FOR_EACH_LISTED_PAIR(P, i, gx, gy, gz, x, y, z, vlist, vcount, SL_MDBC_ONE_PAIR)
        } else {
            SL_FOR_EACH_STALE_PAIR(P, gx, gy, gz, cx, cy, cz, x, y, z, cbeg, cend, SL_MDBC_ONE_PAIR)
        }
    } else {
        SL_FOR_EACH_PAIR(P, SL_NO_SELF, gx, gy, gz, cx, cy, cz, x, y, z, cbeg, cend,
                         SL_MDBC_ONE_PAIR)
    }
#undef SL_MDBC_ONE_PAIR

    const REAL shepard = a[0];
    REAL rb = P->rho0, vgx = R(0.0), vgy = R(0.0), vgz = R(0.0);
    if (shepard > R(0.0)) {
        rb = b[0] / shepard;
        vgx = b[1] / shepard;
        vgy = b[2] / shepard;
        vgz = three ? b[3] / shepard : R(0.0);
        REAL det = sl_solve_small(n, n, a, b);
        if (sl_fabs(det) >= P->mdbc_det_min) {
            /* row 0 holds the values at g, rows 1.. their gradients */
            rb = b[0] - (ox * b[4] + oy * b[8] + (three ? oz * b[12] : R(0.0)));
            vgx = b[1];
            vgy = b[2];
            vgz = three ? b[3] : R(0.0);
        }
    }
    if (body) {
        /* 2 v_s = 2 v_b + Omega x o_b; the state's angular velocity is the one body_place gave
         * v_b (bodies.h) */
        GLOBAL const REAL *w = bstate + SL_BODY_STATE * (kind[i] - (sl_u32)SL_KIND_BODY) + 6;
        wvx[i] = R(2.0) * vx[i] + (w[1] * oz - w[2] * oy) - vgx;
        wvy[i] = R(2.0) * vy[i] + (w[2] * ox - w[0] * oz) - vgy;
        if (three) wvz[i] = R(2.0) * vz[i] + (w[0] * oy - w[1] * ox) - vgz;
        return;
    }
    rho[i] = sl_wall_density(P, rb);
    wvx[i] = -vgx;
    wvy[i] = -vgy;
    if (three) wvz[i] = -vgz;
}

#endif
