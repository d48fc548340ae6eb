/* fluid.h: Newtonian weakly-compressible SPH, thesis chapter 3, written once for every backend.
 *
 *  EOS (3.16)        p = B ((rho/rho0)^7 - 1),  B = c0^2 rho0 / 7;  c = c0 (rho/rho0)^3
 *  continuity (3.13) drho_a/dt = sum_b m v_ab . grad_a W_ab  + delta-SPH diffusion
 *  momentum (3.6)    dv_a/dt = -sum_b m ((p_a + p_b)/(rho_a rho_b) + Pi_ab) grad_a W_ab + g + f
 *     with artificial viscosity Pi_ab (3.7), or laminar viscosity (3.8, Lo & Shao 2002)
 *  time-step limits (3.28, 3.29) per particle.
 *
 * Standard forms used where the thesis is ambiguous or misprinted (also in docs/physics.md):
 *  - Diffusion sign: the thesis writes 2 (rho_ba - rho^H_ab) r_ab.grad_a W / r^2, which is
 *    anti-diffusive with r_ab = r_a - r_b. We use Molteni & Colagrossi (2009) with the
 *    hydrostatic correction of Fourtakas et al. (2019):
 *      D_a += 2 delta h c0 sum_b (rho_b - rho_a - rho^H_ab) (-r_ab.grad_a W)/(r^2 + eta^2) m/rho_b
 *    over fluid-fluid pairs only (as DualSPHysics' "Fourtakas" option).
 *  - Eq 3.14 is garbled; the standard hydrostatic density difference is
 *      rho^H_ab = rho0 ((1 + P^H_ab / B)^(1/7) - 1),  P^H_ab = -rho0 g . r_ab  (= rho0 g z_ab, 3.15).
 *  - Eq 3.29 uses v_a; Monaghan & Kos (1999) use v_ab, as here, taken in absolute value.
 *  - DBC (3.4.1): boundary particles take the continuity equation from fluid neighbours only,
 *    never move, and never fall below rho0 (as DualSPHysics, so walls do not attract fluid).
 *  - mDBC (3.4.3, mdbc.h): wall densities come from their ghost nodes instead (no continuity
 *    for walls), and a wall presents its no-slip velocity to the viscous term.
 *  - Non-Newtonian (rheology.h): the laminar term with a per-particle viscosity is the form of
 *    Morris, Fox & Zhu (1997) with the arithmetic mean of the pair's dynamic viscosities,
 *      dv_a/dt += sum_b m (mu_a + mu_b) / (rho_a rho_b) (r_ab . grad_a W) / (r^2 + eta^2) v_ab,
 *    which for one viscosity is the Lo & Shao term above; a wall neighbour takes mu_a. The
 *    particle's time step also obeys dt <= C h^2 rho_a / mu_a (the viscous limit of 3.30 with
 *    the local viscosity, C = numerics.viscous_dt_coef).
 *  - numerics.kernel_correction: the laminar sum is divided by its discrete second moment
 *    -sum_b V_b F_ab r_ab^2 (r_ab^2 / (r_ab^2 + eta^2)) / dim (1 for the continuous kernel, 0.963
 *    for Wendland on a lattice at
 *    h/dp = 1.3), the scalar renormalisation of the SPH Laplacian (Brookshaw 1985; Fatehi &
 *    Manzari 2011 give the tensor form). It removes the resolution-independent 3.7 % deficit
 *    that stalls the convergence of viscous flows at fixed h/dp.
 *  - Rigid bodies (bodies.h): a body particle k takes the same pair terms from its fluid
 *    neighbours as a fluid particle would, f_k = -sum_a m ((p_k + p_a)/(rho_k rho_a) + Pi_ka)
 *    grad_k W + laminar, so m_k f_ka = -m_a f_ak (3.62) holds pair by pair and the body feels
 *    exactly the reaction of what it does to the fluid. Gravity and the body force act on the
 *    body as a whole (src/bodies.c). Its density follows continuity as a DBC wall's does (also
 *    under mDBC), and with a per-particle viscosity it takes 2 mu_a, the value the fluid
 *    particle a uses for it. The kernel-correction factor of the fluid particle is not applied
 *    to the body side (the only term where the pair is not exactly antisymmetric). */
#ifndef SL_FLUID_H
#define SL_FLUID_H
#include "cells.h"
#include "sl_math.h"
#include "sph_kernel.h"

static INLINE REAL sl_tait_pressure(CONST sl_params *P, REAL rho)
{
    REAL r = rho / P->rho0;
    REAL r3 = r * r * r;
    return P->tait_b * (r3 * r3 * r - R(1.0));
}

static INLINE REAL sl_sound_speed(CONST sl_params *P, REAL rho)
{
    REAL r = rho / P->rho0;
    return P->c0 * r * r * r;
}

static INLINE void k_eos(uint i, CONST sl_params *P, GLOBAL const REAL *rho, GLOBAL REAL *p)
{
    p[i] = sl_tait_pressure(P, rho[i]);
}

/* hydrostatic part of rho_b - rho_a (Fourtakas et al. 2019) */
static INLINE REAL sl_hydrostatic_drho(CONST sl_params *P, REAL dx, REAL dy, REAL dz)
{
    REAL ph = -P->rho0 * (P->gravity[0] * dx + P->gravity[1] * dy + P->gravity[2] * dz);
    return P->rho0 * sl_root7m1(ph / P->tait_b);
}

/* All interactions of particle a: density rate, acceleration (fluid only; gravity and body
 * force included), and the particle's time-step limit min(dt_f, dt_cv) before the CFL factor. */
static INLINE void k_fluid_forces(uint i, CONST sl_params *P,
                                  GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                                  GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                  GLOBAL const REAL *rho, GLOBAL const REAL *press,
                                  GLOBAL const sl_u32 *kind,
                                  GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                  GLOBAL const REAL *mueff, GLOBAL const REAL *wvx,
                                  GLOBAL const REAL *wvy, GLOBAL const REAL *wvz,
                                  GLOBAL REAL *ax, GLOBAL REAL *ay, GLOBAL REAL *az,
                                  GLOBAL REAL *drho, GLOBAL REAL *dtp SL_NL_PARAM)
{
    const int three = CFG(dim) == 3;
    const int fluid_a = kind[i] == SL_KIND_FLUID;
    const int body_a = CFG(bodies) && kind[i] >= (sl_u32)SL_KIND_BODY;
    const int moves_a = fluid_a || body_a;     /* takes the momentum equation */
    const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
    const REAL vxa = vx[i], vya = vy[i], vza = three ? vz[i] : R(0.0);
    const REAL rhoa = rho[i], pa = press[i], ca = sl_sound_speed(P, rhoa);
    const REAL mua = CFG(rheology) ? mueff[i] : R(0.0);
    const int mdbc = CFG(walls) == SL_WALLS_MDBC;
    const REAL m = P->mass, h = P->h, inv_h = R(1.0) / P->h;
    const REAL diff_coef = R(2.0) * P->delta * h * P->c0;
    REAL accx = R(0.0), accy = R(0.0), accz = R(0.0), dsum = R(0.0), visc_max = R(0.0);
    REAL lvx = R(0.0), lvy = R(0.0), lvz = R(0.0), moment = R(0.0);   /* laminar term */
    /* a fluid particle next to a body takes no kernel correction: the body particle's side
     * of each pair is not rescaled, so the exchange stays antisymmetric (docs/bodies.md) */
    int near_body = 0;
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    /* An mDBC wall takes nothing from this loop (its density comes from mdbc.h), and its
     * sound-speed limit h / (c0 + max_b |mu_ab|) is never the smallest: each of its pairs is also
     * in the loop of the fluid particle b, whose own limit is no larger. It reports h / c0. */
    /* Nor does a wall or body particle with no fluid in its stencil cells: the loop would skip
     * every pair (fluid_a = fluid_b = 0), leaving zero sums, visc_max = 0 and so the same
     * outputs. Most DBC wall particles of a tank sit far from the liquid. */
    if ((mdbc && !moves_a) ||
        (!fluid_a && !sl_fluid_in_stencil(P, cx, cy, cz, kind, cbeg, cend))) {
        ax[i] = R(0.0);
        ay[i] = R(0.0);
        if (three) az[i] = R(0.0);
        drho[i] = R(0.0);
        dtp[i] = h / P->c0;
        return;
    }

    SL_FOR_EACH_LISTED_PAIR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, {
        const int fluid_b = kind[j] == SL_KIND_FLUID;
        if (!fluid_a && !fluid_b) continue;
        const REAL f = sl_kernel_f(P, sl_sqrt(r2) * inv_h);
        const REAL dvx = vxa - vx[j], dvy = vya - vy[j];
        const REAL dvz = three ? vza - vz[j] : R(0.0);
        const REAL vr = dvx * dx + dvy * dy + dvz * dz;
        const REAL rhob = rho[j];
        const REAL mu = h * vr / (r2 + P->eta2);
        visc_max = sl_max(visc_max, sl_fabs(mu));
        dsum += m * f * vr;
        if (CFG(use_delta) && fluid_a && fluid_b) {
            REAL psi = rhob - rhoa;
            if (CFG(hydrostatic)) psi -= sl_hydrostatic_drho(P, dx, dy, dz);
            dsum += diff_coef * psi * (-f * r2) / (r2 + P->eta2) * m / rhob;
        }
        if (moves_a) {
            REAL coef = (pa + press[j]) / (rhoa * rhob);
            if (CFG(visc) == SL_VISC_ARTIFICIAL && vr < R(0.0)) {
                REAL cab = R(0.5) * (ca + sl_sound_speed(P, rhob));
                coef -= P->alpha * cab * mu / (R(0.5) * (rhoa + rhob));
            }
            REAL s = -m * coef * f;
            accx += s * dx;
            accy += s * dy;
            accz += s * dz;
            if (CFG(visc) == SL_VISC_LAMINAR) {
                REAL l;
                if (CFG(rheology))
                    l = m * (fluid_a ? mua + (fluid_b ? mueff[j] : mua) : R(2.0) * mueff[j]) *
                        (f * r2) / (rhoa * rhob * (r2 + P->eta2));
                else
                    l = m * R(4.0) * P->nu0 * (f * r2) / ((rhoa + rhob) * (r2 + P->eta2));
                REAL tx, ty, tz = R(0.0);
                if (mdbc && !fluid_b) {
                    tx = l * (vxa - wvx[j]);
                    ty = l * (vya - wvy[j]);
                    if (three) tz = l * (vza - wvz[j]);
                } else if (mdbc && body_a) {
                    /* the body side of the same pair: its no-slip velocity (mdbc.h), so the
                     * exchange stays antisymmetric */
                    tx = l * (wvx[i] - vx[j]);
                    ty = l * (wvy[i] - vy[j]);
                    if (three) tz = l * (wvz[i] - vz[j]);
                } else {
                    tx = l * dvx;
                    ty = l * dvy;
                    tz = l * dvz;
                }
                lvx += tx;
                lvy += ty;
                lvz += tz;
                if (CFG(bodies) && kind[j] >= (sl_u32)SL_KIND_BODY) near_body = 1;
                if (CFG(kernel_corr)) moment += m / rhob * f * r2 * r2 / (r2 + P->eta2);
            }
        }
    })

    REAL dt_cv = h / (P->c0 + visc_max);
    if (CFG(visc) == SL_VISC_LAMINAR) {
        if (CFG(kernel_corr) && fluid_a && !(CFG(bodies) && near_body)) {
            /* the second moment sum V F r^2 is -dim for an exact Laplacian; near free surfaces
             * (truncated support) the factor is held at 1.25 */
            const REAL dimr = three ? R(3.0) : R(2.0);
            const REAL k = dimr / sl_max(-moment, R(0.8) * dimr);
            lvx *= k;
            lvy *= k;
            lvz *= k;
        }
        accx += lvx;
        accy += lvy;
        accz += lvz;
    }
    if (fluid_a) {
        accx += P->gravity[0] + P->body_force[0];
        accy += P->gravity[1] + P->body_force[1];
        accz += P->gravity[2] + P->body_force[2];
        REAL fmag = sl_sqrt(accx * accx + accy * accy + accz * accz);
        REAL dt_f = fmag > R(0.0) ? sl_sqrt(h / fmag) : dt_cv;
        REAL dta = sl_min(dt_f, dt_cv);
        if (CFG(rheology)) dta = sl_min(dta, P->visc_dt_over_cfl * h * h * rhoa / mua);
        dtp[i] = dta;
    } else {
        if (!body_a) accx = accy = accz = R(0.0);
        dtp[i] = dt_cv;
    }
    ax[i] = accx;
    ay[i] = accy;
    if (three) az[i] = accz;
    drho[i] = dsum;
}

#endif
