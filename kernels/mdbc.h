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
 * 2 v_wall - v_g, with v_g the Shepard interpolation of the fluid velocity at g and v_wall = 0
 * for fixed walls. */
#ifndef SL_MDBC_H
#define SL_MDBC_H
#include "cells.h"
#include "integrate.h"
#include "sph_kernel.h"

/* Solves the n x n system A s = b (n <= 4, row-major a[16]) by Gaussian elimination with
 * partial pivoting, in a fixed order; returns the determinant (0 when singular). */
static INLINE REAL sl_solve_small(int n, REAL *a, REAL *b)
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
            REAL t = b[c]; b[c] = b[piv]; b[piv] = t;
            det = -det;
        }
        det = det * a[c * 4 + c];
        for (int r = c + 1; r < n; r++) {
            REAL l = a[r * 4 + c] / a[c * 4 + c];
            for (int k = c; k < n; k++) a[r * 4 + k] = a[r * 4 + k] - l * a[c * 4 + k];
            b[r] = b[r] - l * b[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        REAL s = b[r];
        for (int k = r + 1; k < n; k++) s = s - a[r * 4 + k] * b[k];
        b[r] = s / a[r * 4 + r];
    }
    return det;
}

/* density and no-slip velocity of wall particle i from its ghost node */
static INLINE void k_mdbc(uint i, CONST sl_params *P,
                          GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                          GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                          GLOBAL REAL *rho, GLOBAL const sl_u32 *kind,
                          GLOBAL const REAL *gox, GLOBAL const REAL *goy, GLOBAL const REAL *goz,
                          GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                          GLOBAL REAL *wvx, GLOBAL REAL *wvy, GLOBAL REAL *wvz)
{
    if (kind[i] == SL_KIND_FLUID) return;
    const int three = CFG(dim) == 3, n = three ? 4 : 3;
    const REAL ox = gox[i], oy = goy[i], oz = three ? goz[i] : R(0.0);
    REAL gx = x[i] + ox, gy = y[i] + oy, gz = three ? z[i] + oz : R(0.0);
    if (CFG(periodic_x)) gx = sl_wrap(gx, P->lo[0], P->len[0]);
    if (CFG(periodic_y)) gy = sl_wrap(gy, P->lo[1], P->len[1]);
    if (three && CFG(periodic_z)) gz = sl_wrap(gz, P->lo[2], P->len[2]);
    const REAL m = P->mass, inv_h = R(1.0) / P->h;
    REAL a[16], b[4];
    for (int k = 0; k < 16; k++) a[k] = R(0.0);
    for (int k = 0; k < 4; k++) b[k] = R(0.0);
    REAL ux = R(0.0), uy = R(0.0), uz = R(0.0);
    const int cx = sl_cell_coord(gx, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(gy, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(gz, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;

    SL_FOR_EACH_NEIGHBOUR(P, cx, cy, cz, cbeg, cend, {
        if (kind[j] != SL_KIND_FLUID) continue;
        /* d = g - x_j, so x_j - g = -d and dW/dg = F d */
        const REAL dx = gx - (x[j] + sx), dy = gy - (y[j] + sy);
        const REAL dz = three ? gz - (z[j] + sz) : R(0.0);
        const REAL r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= P->support2) continue;
        const REAL q = sl_sqrt(r2) * inv_h;
        const REAL vol = m / rho[j];
        const REAL w = vol * sl_kernel_w(P, q), f = vol * sl_kernel_f(P, q);
        const REAL d[3] = {dx, dy, dz};
        REAL row[4] = {w, f * dx, f * dy, f * dz};
        for (int r = 0; r < n; r++) {
            a[r * 4] += row[r];
            for (int c = 1; c < n; c++) a[r * 4 + c] -= d[c - 1] * row[r];
            b[r] += rho[j] * row[r];
        }
        ux += w * vx[j];
        uy += w * vy[j];
        if (three) uz += w * vz[j];
    })

    const REAL shepard = a[0];
    REAL rb = P->rho0, vgx = R(0.0), vgy = R(0.0), vgz = R(0.0);
    if (shepard > R(0.0)) {
        vgx = ux / shepard;
        vgy = uy / shepard;
        vgz = uz / shepard;
        rb = b[0] / shepard;
        REAL det = sl_solve_small(n, a, b);
        if (sl_fabs(det) >= P->mdbc_det_min)
            rb = b[0] - (ox * b[1] + oy * b[2] + (three ? oz * b[3] : R(0.0)));
    }
    rho[i] = sl_wall_density(P, rb);
    wvx[i] = -vgx;
    wvy[i] = -vgy;
    if (three) wvz[i] = -vgz;
}

#endif
