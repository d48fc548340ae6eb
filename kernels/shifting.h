/* shifting.h: particle shifting (numerics.shifting), written once for every backend.
 *
 * The thesis cites particle shifting (Xu et al. 2009) as the way SPH keeps its particles from
 * clustering; DualSPHysics, which the thesis ran, uses the Fickian form of Lind et al. (2012)
 * with the velocity-scaled coefficient of Skillen et al. (2013):
 *
 *   delta r_a = -A h |v_a| dt grad C_a,   grad C_a = sum_b V_b grad_a W_ab,   V_b = m / rho_b,
 *
 * summed over every neighbour (fluid, wall and body particles, so that a wall repels the shift
 * as it repels the fluid). A is numerics.shifting (1-6 in the literature; 2 in DualSPHysics).
 * The shift moves a fluid particle down its concentration gradient, towards where particles are
 * sparse, which keeps the distribution near the lattice that SPH's operators are accurate on.
 * A fluid particle's density takes the change the shift makes to its summation density
 * (k_shift_density); boundary particles (walls, bodies) take none (see k_shift_density). The
 * velocity is not corrected (as DualSPHysics): the
 * shift is small, O(A |v| dt), and its Taylor correction would need the velocity gradient.
 *
 * Free surface: where the support is cut, grad C points out of the liquid and a shift would
 * pull the particle off it. The divergence of position, div r_a = -sum_b V_b r_ab . grad_a W_ab
 * (= dim inside the liquid), finds those particles: below numerics.shifting_free_surface they
 * are not shifted (Lind et al. 2012 shift them along the surface only; we do not shift them).
 *
 * grad C, the shift (with the velocity there) and its density change are taken at the mid-step
 * rates of the symplectic scheme (the first rates of Verlet), at the positions the forces saw
 * and with their neighbour search; the shift and the density change are applied after the
 * corrector (src/sim.c). */
#ifndef SL_SHIFTING_H
#define SL_SHIFTING_H
#include "cells.h"
#include "integrate.h"
#include "sph_kernel.h"

/* grad C of fluid particle i (zero where i is not fluid, or sits at a free surface) */
static INLINE void k_shift_gradient(uint i, CONST sl_params *P,
                                    GLOBAL const REAL *x, GLOBAL const REAL *y,
                                    GLOBAL const REAL *z, GLOBAL const REAL *rho,
                                    GLOBAL const sl_u32 *kind,
                                    GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                    GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                                    GLOBAL REAL *gcx, GLOBAL REAL *gcy, GLOBAL REAL *gcz)
{
    const int three = CFG(dim) == 3;
    REAL gsx = R(0.0), gsy = R(0.0), gsz = R(0.0), div = R(0.0);
    if (kind[i] == SL_KIND_FLUID) {
        const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
        const REAL m = P->mass, inv_h = R(1.0) / P->h;
        const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
        const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
        const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
        SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, {
            const REAL f = m / rho[j] * sl_kernel_f(P, sl_sqrt(r2) * inv_h);
            gsx += f * dx;
            gsy += f * dy;
            gsz += f * dz;
            div -= f * r2;
        })
        if (div < P->shift_free_surface) gsx = gsy = gsz = R(0.0);
    }
    gcx[i] = gsx;
    gcy[i] = gsy;
    if (three) gcz[i] = gsz;
}

/* grad C of particle i becomes its shift -A h |v_i| dt grad C_i (zero where i is not fluid) */
static INLINE void k_shift_displacement(uint i, CONST sl_params *P, REAL dt,
                                        GLOBAL const sl_u32 *kind, GLOBAL const REAL *vx,
                                        GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                        GLOBAL REAL *gcx, GLOBAL REAL *gcy, GLOBAL REAL *gcz)
{
    const int three = CFG(dim) == 3;
    if (kind[i] != SL_KIND_FLUID) return;
    const REAL ux = vx[i], uy = vy[i], uz = three ? vz[i] : R(0.0);
    const REAL s = -P->shift_coef * P->h * sl_sqrt(ux * ux + uy * uy + uz * uz) * dt;
    gcx[i] = s * gcx[i];
    gcy[i] = s * gcy[i];
    if (three) gcz[i] = s * gcz[i];
}

/* The density change the shifts make to a fluid particle's summation density, to first order:
 *   drho_a = sum_b m (delta r_a - delta r_b) . grad_a W_ab
 * (the continuity equation with the shift as the velocity, times dt; delta r_b = 0 for wall and
 * body neighbours), so that a particle's density follows its summation density through the
 * shift as it does through the flow. Without it the shift spreads the particles without
 * lowering their densities, continuity raises them again as the flow clumps the particles, and
 * the mean density ratchets up (docs/physics.md).
 * Boundary particles take no shift density change (zero here). A DBC wall's or a body's
 * continuity density is its pressure against the liquid: when it rises, the liquid is pushed off
 * and continuity brings it back down. With the shift's change added that restoring loop is
 * cancelled: the shift moves the liquid back into the gap the pressure opened, which raises the
 * boundary density again by as much as the liquid's retreat lowered it. The boundary densities
 * then only random-walk upwards (they never drop below rho0), and next to a moving body that
 * made the liquid 1 dp off its surface compress until runs failed
 * (bench/results/migration_2d/README.md, "Box length"). An mDBC wall takes its density from its
 * ghost node anyway. */
static INLINE void k_shift_density(uint i, CONST sl_params *P,
                                   GLOBAL const REAL *x, GLOBAL const REAL *y,
                                   GLOBAL const REAL *z, GLOBAL const sl_u32 *kind,
                                   GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                   GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                                   GLOBAL const REAL *gcx, GLOBAL const REAL *gcy,
                                   GLOBAL const REAL *gcz, GLOBAL REAL *sdrho)
{
    const int three = CFG(dim) == 3;
    REAL d = R(0.0);
    if (kind[i] == SL_KIND_FLUID) {
        const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
        const REAL m = P->mass, inv_h = R(1.0) / P->h;
        const REAL sxa = gcx[i], sya = gcy[i], sza = three ? gcz[i] : R(0.0);
        const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
        const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
        const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
        SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, {
            const int fluid_b = kind[j] == SL_KIND_FLUID;
            const REAL f = m * sl_kernel_f(P, sl_sqrt(r2) * inv_h);
            const REAL ex = sxa - (fluid_b ? gcx[j] : R(0.0));
            const REAL ey = sya - (fluid_b ? gcy[j] : R(0.0));
            const REAL ez = three ? sza - (fluid_b ? gcz[j] : R(0.0)) : R(0.0);
            d += f * (ex * dx + ey * dy + ez * dz);
        })
    }
    sdrho[i] = d;
}

/* fluid particle i takes its shift (compensated, wrapped as sl_move does) and the density change
 * of k_shift_density; boundary particles are left as they are */
static INLINE void k_shift_apply(uint i, CONST sl_params *P, GLOBAL const sl_u32 *kind,
                                 GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z, GLOBAL REAL *rho,
                                 GLOBAL const REAL *gcx, GLOBAL const REAL *gcy,
                                 GLOBAL const REAL *gcz, GLOBAL const REAL *sdrho,
                                 GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz)
{
    const int three = CFG(dim) == 3;
    if (kind[i] != SL_KIND_FLUID) return;
    rho[i] = rho[i] + sdrho[i];
    sl_move(i, P, x, y, z, cx, cy, cz, gcx[i], gcy[i], three ? gcz[i] : R(0.0));
}

#endif
