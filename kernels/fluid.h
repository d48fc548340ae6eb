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
 *    that stalls the convergence of viscous flows at fixed h/dp. SL_KC_PARTICLE (the default)
 *    scales particle a's whole sum by its own factor, which breaks the antisymmetry of pairs
 *    with different factors; SL_KC_PAIR scales each pair's term by the mean of its fluid
 *    particles' factors (k_laminar_factor, a pass before this one), which keeps it.
 *  - Rigid bodies (bodies.h): a body particle k takes the same pair terms from its fluid
 *    neighbours as a fluid particle would, f_k = -sum_a m ((p_k + p_a)/(rho_k rho_a) + Pi_ka)
 *    grad_k W + laminar, so m_k f_ka = -m_a f_ak (3.62) holds pair by pair and the body feels
 *    exactly the reaction of what it does to the fluid. Gravity and the body force act on the
 *    body as a whole (src/bodies.c). Its density follows continuity as a DBC wall's does (also
 *    under mDBC), and with a per-particle viscosity it takes 2 mu_a, the value the fluid
 *    particle a uses for it. With SL_KC_PARTICLE a fluid particle next to a body is not
 *    rescaled, so that the fluid-body exchange stays exact; SL_KC_PAIR needs no exception. */
#ifndef SL_FLUID_H
#define SL_FLUID_H
#include "cells.h"
#include "rheology.h"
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

/* P^H_ab / B, the hydrostatic pressure difference over the pair in units of B */
static INLINE REAL sl_hydrostatic_ratio(CONST sl_params *P, REAL dx, REAL dy, REAL dz)
{
    REAL ph = -P->rho0 * (P->gravity[0] * dx + P->gravity[1] * dy + P->gravity[2] * dz);
    return ph / P->tait_b;
}

/* hydrostatic part of rho_b - rho_a (Fourtakas et al. 2019) */
static INLINE REAL sl_hydrostatic_drho(CONST sl_params *P, REAL dx, REAL dy, REAL dz)
{
    return P->rho0 * sl_root7m1(sl_hydrostatic_ratio(P, dx, dy, dz));
}

/* Particle a's side of each of its pairs in k_fluid_forces */
typedef struct sl_force_a {
    REAL xa, ya, za, vxa, vya, vza, rhoa, pa, ca, mua, wvxa, wvya, wvza, inv_h, diff_coef, kca;
    int fluid_a, body_a, moves_a;
} sl_force_a;

/* What one pair adds to particle a's sums (sl_force_add): |mu_ab| to the largest, the continuity
 * term and the diffusion term (when diffuse), the pressure and artificial-viscosity acceleration,
 * and the laminar term with its second moment. With a per-particle viscosity, also what the pair
 * adds to fluid particle a's velocity gradient (g, with its first moment gmom: sl_strain_pair)
 * and viscosity gradient gm = V_b F (mu_b - mu_a) r_ab, for the transpose term. use = 0: a pair
 * of two non-fluid particles, which adds nothing. redo = 1: terms left to the branching
 * evaluation (sl_force_pair, eager = 0). */
typedef struct sl_force_terms {
    REAL amu, d1, d2, ax, ay, az, lx, ly, lz, mom;
    REAL g[9], gm[3], gmom;
    int use, diffuse, body_b, redo;
} sl_force_terms;

/* Accumulators of k_fluid_forces */
typedef struct sl_force_sums {
    REAL accx, accy, accz, dsum, visc_max, lvx, lvy, lvz, moment;
    REAL g[9], gm[3], gmom;     /* the transpose term (rheology only) */
    int near_body;
} sl_force_sums;

/* The terms of pair (a, j), with no sums, so that a batch of pairs can be evaluated in a
 * vectorised loop and summed afterwards in the pairs' order. delta, hydro and rheo are
 * CFG(use_delta), CFG(hydrostatic) and CFG(rheology), passed in so that the C backend can give a
 * loop constants. eager = 0 (OpenCL and CUDA, and the C backend's redo and overflow paths): a
 * term is computed only where it is used. eager = 1 (the
 * vectorised C loop, which cannot branch per pair): every term is computed and the used one
 * selected, with the same operations on the same values, so the same bits; the one expensive rare
 * case, a hydrostatic density difference beyond sl_root7m1's series, is marked redo instead. */
static SL_FLATTEN sl_force_terms sl_force_pair(CONST sl_params *P, const sl_force_a *A, sl_u32 j,
                                               REAL dx, REAL dy, REAL dz, REAL r2,
                                               GLOBAL const REAL *vx, GLOBAL const REAL *vy,
                                               GLOBAL const REAL *vz, GLOBAL const REAL *rho,
                                               GLOBAL const REAL *press, GLOBAL const sl_u32 *kind,
                                               GLOBAL const REAL *mueff, GLOBAL const REAL *wvx,
                                               GLOBAL const REAL *wvy, GLOBAL const REAL *wvz,
                                               GLOBAL const REAL *kc,
                                               const int delta, const int hydro, const int rheo,
                                               const int eager)
{
    const int three = CFG(dim) == 3;
    const int mdbc = CFG(walls) == SL_WALLS_MDBC;
    const REAL m = P->mass, h = P->h;
    const sl_u32 kj = kind[j];
    const int fluid_a = A->fluid_a, fluid_b = kj == SL_KIND_FLUID;
    sl_force_terms T;
    T.use = fluid_a | fluid_b;
    T.diffuse = delta & fluid_a & fluid_b;
    T.body_b = (CFG(bodies) != 0) & (kj >= (sl_u32)SL_KIND_BODY);
    T.redo = 0;
    const REAL vxj = vx[j], vyj = vy[j], vzj = three ? vz[j] : R(0.0);
    const REAL f = sl_kernel_f(P, sl_sqrt(r2) * A->inv_h);
    const REAL dvx = A->vxa - vxj, dvy = A->vya - vyj;
    const REAL dvz = three ? A->vza - vzj : R(0.0);
    const REAL vr = dvx * dx + dvy * dy + dvz * dz;
    const REAL rhob = rho[j];
    const REAL mu = h * vr / (r2 + P->eta2);
    T.amu = sl_fabs(mu);
    T.d1 = m * f * vr;
    T.d2 = R(0.0);
    if (delta && (eager || T.diffuse)) {
        REAL psi = rhob - A->rhoa;
        if (hydro) {
            if (eager) {
                /* sl_hydrostatic_drho with the series alone; beyond it, redo */
                const REAL xh = sl_hydrostatic_ratio(P, dx, dy, dz);
                T.redo = T.diffuse & !sl_root7m1_series_ok(xh);
                psi -= P->rho0 * sl_root7m1_series(xh);
            } else {
                psi -= sl_hydrostatic_drho(P, dx, dy, dz);
            }
        }
        T.d2 = A->diff_coef * psi * (-f * r2) / (r2 + P->eta2) * m / rhob;
    }
    T.ax = T.ay = T.az = T.lx = T.ly = T.lz = T.mom = R(0.0);
    if (rheo && (eager || fluid_a)) {
        /* the transpose term's gradients (fluid a only); a wall or body neighbour takes mu_a */
        const sl_strain_terms G = sl_strain_pair(P, j, dx, dy, dz, r2, A->vxa, A->vya, A->vza,
                                                 A->inv_h, vx, vy, vz, wvx, wvy, wvz, rho, kind);
        for (int c = 0; c < 9; c++) T.g[c] = G.g[c];
        T.gmom = G.mom;
        const REAL s = m / rhob * f * (fluid_b ? mueff[j] - A->mua : R(0.0));
        T.gm[0] = s * dx;
        T.gm[1] = s * dy;
        T.gm[2] = s * dz;
    } else {
        for (int c = 0; c < 9; c++) T.g[c] = R(0.0);
        T.gm[0] = T.gm[1] = T.gm[2] = T.gmom = R(0.0);
    }
    if (eager || A->moves_a) {
        REAL coef = (A->pa + press[j]) / (A->rhoa * rhob);
        if (CFG(visc) == SL_VISC_ARTIFICIAL) {
            const REAL cab = R(0.5) * (A->ca + sl_sound_speed(P, rhob));
            const REAL pi = P->alpha * cab * mu / (R(0.5) * (A->rhoa + rhob));
            coef = vr < R(0.0) ? coef - pi : coef;
        }
        const REAL s = -m * coef * f;
        T.ax = s * dx;
        T.ay = s * dy;
        T.az = s * dz;
        if (CFG(visc) == SL_VISC_LAMINAR) {
            REAL l;
            if (rheo) {
                const REAL mub = mueff[j];
                l = m * (fluid_a ? A->mua + (fluid_b ? mub : A->mua) : R(2.0) * mub) *
                    (f * r2) / (A->rhoa * rhob * (r2 + P->eta2));
            } else {
                l = m * R(4.0) * P->nu0 * (f * r2) / ((A->rhoa + rhob) * (r2 + P->eta2));
            }
            if (CFG(kernel_corr) == SL_KC_PAIR) {
                /* the mean of the pair's fluid factors: the same number on both sides */
                const REAL kb = kc[j];
                l *= fluid_a & fluid_b ? R(0.5) * (A->kca + kb) : (fluid_a ? A->kca : kb);
            }
            T.lx = l * dvx;
            T.ly = l * dvy;
            T.lz = l * dvz;
            if (mdbc) {
                /* a wall neighbour presents its no-slip velocity; a body particle a presents
                 * its own to a fluid neighbour (mdbc.h), so the exchange stays antisymmetric */
                const REAL wxj = wvx[j], wyj = wvy[j], wzj = three ? wvz[j] : R(0.0);
                const REAL wall_x = l * (A->vxa - wxj), wall_y = l * (A->vya - wyj);
                const REAL wall_z = three ? l * (A->vza - wzj) : R(0.0);
                const REAL body_x = l * (A->wvxa - vxj), body_y = l * (A->wvya - vyj);
                const REAL body_z = three ? l * (A->wvza - vzj) : R(0.0);
                T.lx = !fluid_b ? wall_x : (A->body_a ? body_x : T.lx);
                T.ly = !fluid_b ? wall_y : (A->body_a ? body_y : T.ly);
                T.lz = !fluid_b ? wall_z : (A->body_a ? body_z : T.lz);
            }
            if (eager | (CFG(kernel_corr) == SL_KC_PARTICLE))
                T.mom = m / rhob * f * r2 * r2 / (r2 + P->eta2);
        }
    }
    return T;
}

static INLINE void sl_force_add(CONST sl_params *P, sl_force_sums *S, int moves_a,
                                int transpose, const sl_force_terms *T)
{
    if (!T->use) return;
    if (transpose) {
        S->g[0] += T->g[0]; S->g[1] += T->g[1];
        S->g[3] += T->g[3]; S->g[4] += T->g[4];
        S->gm[0] += T->gm[0]; S->gm[1] += T->gm[1];
        if (CFG(dim) == 3) {
            S->g[2] += T->g[2]; S->g[5] += T->g[5];
            S->g[6] += T->g[6]; S->g[7] += T->g[7]; S->g[8] += T->g[8];
            S->gm[2] += T->gm[2];
        }
        if (CFG(kernel_corr)) S->gmom += T->gmom;
    }
    S->visc_max = sl_max(S->visc_max, T->amu);
    S->dsum += T->d1;
    if (T->diffuse) S->dsum += T->d2;
    if (!moves_a) return;
    S->accx += T->ax;
    S->accy += T->ay;
    S->accz += T->az;
    if (CFG(visc) != SL_VISC_LAMINAR) return;
    S->lvx += T->lx;
    S->lvy += T->ly;
    S->lvz += T->lz;
    if (T->body_b) S->near_body = 1;
    if (CFG(kernel_corr) == SL_KC_PARTICLE) S->moment += T->mom;
}

#ifdef SL_PAIR_SPLIT
/* the terms of up to SL_FORCE_CHUNK hits (SL_COLLECT_HITS), one array per term */
#define SL_FORCE_CHUNK 128
typedef struct sl_force_batch {
    REAL amu[SL_FORCE_CHUNK], d1[SL_FORCE_CHUNK], d2[SL_FORCE_CHUNK];
    REAL ax[SL_FORCE_CHUNK], ay[SL_FORCE_CHUNK], az[SL_FORCE_CHUNK];
    REAL lx[SL_FORCE_CHUNK], ly[SL_FORCE_CHUNK], lz[SL_FORCE_CHUNK], mom[SL_FORCE_CHUNK];
    REAL g[9][SL_FORCE_CHUNK], gm[3][SL_FORCE_CHUNK], gmom[SL_FORCE_CHUNK];  /* rheology only */
    int flags[SL_FORCE_CHUNK];   /* use | diffuse << 1 | body_b << 2 | redo << 3 */
} sl_force_batch;

/* one vectorised loop over the batch, with delta, hydro and rheo constants */
#define SL_FORCE_BATCH_LOOP(DELTA, HYDRO, RHEO)                                                  \
    SL_SIMD                                                                                       \
    for (uint k = 0; k < nb; k++) {                                                               \
        const sl_u32 j = hit[k];                                                                  \
        const REAL sx = hsx[k], sy = hsy[k], sz = hsz[k];                                         \
        SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                              \
        const sl_force_terms T = sl_force_pair(P, &a, j, dx, dy, dz, r2, vx, vy, vz, rho, press,  \
                                               kind, mueff, wvx, wvy, wvz, kc, DELTA, HYDRO,     \
                                               RHEO, 1);                                          \
        TB->amu[k] = T.amu;                                                                       \
        TB->d1[k] = T.d1;                                                                         \
        TB->d2[k] = T.d2;                                                                         \
        TB->ax[k] = T.ax;                                                                         \
        TB->ay[k] = T.ay;                                                                         \
        TB->az[k] = T.az;                                                                         \
        TB->lx[k] = T.lx;                                                                         \
        TB->ly[k] = T.ly;                                                                         \
        TB->lz[k] = T.lz;                                                                         \
        TB->mom[k] = T.mom;                                                                       \
        if (RHEO) {                                                                               \
            for (int c = 0; c < 9; c++) TB->g[c][k] = T.g[c];                                     \
            for (int c = 0; c < 3; c++) TB->gm[c][k] = T.gm[c];                                   \
            TB->gmom[k] = T.gmom;                                                                 \
        }                                                                                         \
        TB->flags[k] = T.use | T.diffuse << 1 | T.body_b << 2 | T.redo << 3;                      \
    }

static SL_FLATTEN void sl_force_eval_batch(CONST sl_params *P, const sl_force_a *A, uint nb,
                                           const sl_u32 *hit, const REAL *hsx, const REAL *hsy,
                                           const REAL *hsz, const REAL *x, const REAL *y,
                                           const REAL *z, const REAL *vx, const REAL *vy,
                                           const REAL *vz, const REAL *rho, const REAL *press,
                                           const sl_u32 *kind, const REAL *mueff,
                                           const REAL *wvx, const REAL *wvy, const REAL *wvz,
                                           const REAL *kc, sl_force_batch *TB)
{
    const sl_force_a a = *A;
    const REAL xa = a.xa, ya = a.ya, za = a.za;
    /* rheology needs the laminar term (src/scene.c), so artificial-viscosity flavours fold it */
    const int rheo = CFG(visc) == SL_VISC_LAMINAR && CFG(rheology);
    if (!CFG(use_delta)) {
        if (rheo) { SL_FORCE_BATCH_LOOP(0, 0, 1) } else { SL_FORCE_BATCH_LOOP(0, 0, 0) }
    } else if (!CFG(hydrostatic)) {
        if (rheo) { SL_FORCE_BATCH_LOOP(1, 0, 1) } else { SL_FORCE_BATCH_LOOP(1, 0, 0) }
    } else {
        if (rheo) { SL_FORCE_BATCH_LOOP(1, 1, 1) } else { SL_FORCE_BATCH_LOOP(1, 1, 0) }
    }
}
#endif

/* numerics.kernel_correction: pair. The laminar factor of fluid particle i,
 * k_i = dim / max(-m_i, 0.8 dim) with the second moment m_i = sum_b V_b F_ib r^2 r^2/(r^2 + eta^2)
 * over all its neighbours, for the force pass that follows, which scales each pair's laminar term
 * by the mean of the factors of the pair's fluid particles: one number on both sides, so the
 * viscous exchange stays exactly antisymmetric (the factor of SL_KC_PARTICLE, applied to each
 * particle's whole sum, is not). Other particles get 1 and take no part. */
static INLINE REAL sl_laminar_moment_term(CONST sl_params *P, REAL inv_h, REAL rhob, REAL r2)
{
    const REAL f = sl_kernel_f(P, sl_sqrt(r2) * inv_h);
    return P->mass / rhob * f * r2 * r2 / (r2 + P->eta2);
}

static SL_FLATTEN void k_laminar_factor(uint i, CONST sl_params *P, GLOBAL const REAL *x,
                                        GLOBAL const REAL *y, GLOBAL const REAL *z,
                                        GLOBAL const REAL *rho, GLOBAL const sl_u32 *kind,
                                        GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                        GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                                        GLOBAL REAL *kc SL_NL_PARAM)
{
    if (kind[i] != SL_KIND_FLUID) {
        kc[i] = R(1.0);
        SL_NL_SKIP(i);
        return;
    }
    const int three = CFG(dim) == 3;
    const REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
    const REAL inv_h = R(1.0) / P->h;
    REAL moment = R(0.0);
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
#ifdef SL_PAIR_SPLIT
    /* the C backend: the hits collected (and recorded for the force pass when no strain-rate
     * pass records them), their terms in a vectorised loop per chunk, summed in the hits' order */
    SL_COLLECT_RECORDED_HITS(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                             hit_, hsx_, hsy_, hsz_, nb_);
    if (nb_ != SL_HIT_FULL) {
        for (uint c0_ = 0; c0_ < nb_; c0_ += SL_FORCE_CHUNK) {
            const uint nc_ = nb_ - c0_ < SL_FORCE_CHUNK ? nb_ - c0_ : SL_FORCE_CHUNK;
            REAL t_[SL_FORCE_CHUNK];
            SL_SIMD
            for (uint k = 0; k < nc_; k++) {
                const sl_u32 j = hit_[c0_ + k];
                const REAL sx = hsx_[c0_ + k], sy = hsy_[c0_ + k], sz = hsz_[c0_ + k];
                SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);
                t_[k] = sl_laminar_moment_term(P, inv_h, rho[j], r2);
            }
            for (uint k = 0; k < nc_; k++) moment += t_[k];
        }
    } else {
        SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                              { moment += sl_laminar_moment_term(P, inv_h, rho[j], r2); })
    }
#else
    SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                          { moment += sl_laminar_moment_term(P, inv_h, rho[j], r2); })
#endif
    const REAL dimr = three ? R(3.0) : R(2.0);
    kc[i] = dimr / sl_max(-moment, R(0.8) * dimr);
}

/* All interactions of particle a: density rate, acceleration (fluid only; gravity and body
 * force included), and the particle's time-step limit min(dt_f, dt_cv) before the CFL factor. */
static SL_FLATTEN void k_fluid_forces(uint i, CONST sl_params *P,
                                  GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                                  GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                                  GLOBAL const REAL *rho, GLOBAL const REAL *press,
                                  GLOBAL const sl_u32 *kind,
                                  GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                  GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                                  GLOBAL const REAL *mueff, GLOBAL const REAL *wvx,
                                  GLOBAL const REAL *wvy, GLOBAL const REAL *wvz,
                                  GLOBAL const REAL *kc,
                                  GLOBAL REAL *ax, GLOBAL REAL *ay, GLOBAL REAL *az,
                                  GLOBAL REAL *drho, GLOBAL REAL *dtp SL_NL_PARAM)
{
    const int three = CFG(dim) == 3;
    const int mdbc = CFG(walls) == SL_WALLS_MDBC;
    const REAL h = P->h;
    sl_force_a A;
    A.fluid_a = kind[i] == SL_KIND_FLUID;
    A.body_a = CFG(bodies) && kind[i] >= (sl_u32)SL_KIND_BODY;
    A.moves_a = A.fluid_a || A.body_a;     /* takes the momentum equation */
    A.xa = x[i];
    A.ya = y[i];
    A.za = three ? z[i] : R(0.0);
    A.vxa = vx[i];
    A.vya = vy[i];
    A.vza = three ? vz[i] : R(0.0);
    A.rhoa = rho[i];
    A.pa = press[i];
    A.ca = sl_sound_speed(P, A.rhoa);
    A.mua = CFG(rheology) ? mueff[i] : R(0.0);
    A.wvxa = mdbc && A.body_a ? wvx[i] : R(0.0);
    A.wvya = mdbc && A.body_a ? wvy[i] : R(0.0);
    A.wvza = (mdbc & A.body_a & three) ? wvz[i] : R(0.0);
    A.inv_h = R(1.0) / P->h;
    A.diff_coef = R(2.0) * P->delta * h * P->c0;
    A.kca = (CFG(kernel_corr) == SL_KC_PAIR) & A.fluid_a ? kc[i] : R(1.0);
    const REAL xa = A.xa, ya = A.ya, za = A.za;
    /* a fluid particle next to a body takes no kernel correction: the body particle's side
     * of each pair is not rescaled, so the exchange stays antisymmetric (docs/bodies.md) */
    sl_force_sums S;
    S.accx = S.accy = S.accz = S.dsum = S.visc_max = R(0.0);
    S.lvx = S.lvy = S.lvz = S.moment = R(0.0);   /* laminar term */
    S.near_body = 0;
    for (int c = 0; c < 9; c++) S.g[c] = R(0.0);
    S.gm[0] = S.gm[1] = S.gm[2] = S.gmom = R(0.0);
    /* the transpose term of a per-particle viscosity, on fluid particles */
    const int transpose = (CFG(visc) == SL_VISC_LAMINAR) & (CFG(rheology) != 0) & A.fluid_a;
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    /* An mDBC wall takes nothing from this loop (its density comes from mdbc.h), and its
     * sound-speed limit h / (c0 + max_b |mu_ab|) is never the smallest: each of its pairs is also
     * in the loop of the fluid particle b, whose own limit is no larger. It reports h / c0. */
    /* Nor does a wall or body particle with no fluid in its stencil cells: the loop would skip
     * every pair (fluid_a = fluid_b = 0), leaving zero sums, visc_max = 0 and so the same
     * outputs. Most DBC wall particles of a tank sit far from the liquid. */
    /* (With a Verlet list, such a particle's list holds its fluid neighbours: it is empty.) */
    if ((mdbc && !A.moves_a) ||
        (!A.fluid_a && (CFG(verlet_list) ? vcount[i] == 0
                                         : !sl_fluid_in_stencil(P, cx, cy, cz, kind, cbeg, cend)))) {
        ax[i] = R(0.0);
        ay[i] = R(0.0);
        if (three) az[i] = R(0.0);
        drho[i] = R(0.0);
        dtp[i] = h / P->c0;
        return;
    }

    /* one pair, evaluated where it is used and summed (OpenCL, CUDA) */
#define SL_FORCE_ONE_PAIR                                                                         \
    if (!A.fluid_a && kind[j] != (sl_u32)SL_KIND_FLUID) continue;                                 \
    const sl_force_terms T = sl_force_pair(P, &A, j, dx, dy, dz, r2, vx, vy, vz, rho, press, kind, \
                                           mueff, wvx, wvy, wvz, kc, CFG(use_delta) != 0,         \
                                           CFG(hydrostatic), CFG(rheology), 0);                   \
    sl_force_add(P, &S, A.moves_a, transpose, &T);
#ifdef SL_PAIR_SPLIT
    /* the C backend: the terms of a chunk of hits in a loop the compiler vectorises, then their
     * sums in the hits' order; the operations and their order are those of the pair loop, which
     * OpenCL and CUDA run (and this backend where the hits overflow the buffer, SL_HIT_FULL) */
    SL_COLLECT_LISTED_HITS(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, hit_,
                           hsx_, hsy_, hsz_, nb_);
    if (nb_ != SL_HIT_FULL) {
        for (uint c0_ = 0; c0_ < nb_; c0_ += SL_FORCE_CHUNK) {
            const uint nc_ = nb_ - c0_ < SL_FORCE_CHUNK ? nb_ - c0_ : SL_FORCE_CHUNK;
            sl_force_batch TB;
            sl_force_eval_batch(P, &A, nc_, hit_ + c0_, hsx_ + c0_, hsy_ + c0_, hsz_ + c0_, x, y,
                                z, vx, vy, vz, rho, press, kind, mueff, wvx, wvy, wvz, kc, &TB);
            for (uint k_ = 0; k_ < nc_; k_++) {
                sl_force_terms T;
                if (TB.flags[k_] & 8) {
                    const sl_u32 j = hit_[c0_ + k_];
                    const REAL sx = hsx_[c0_ + k_], sy = hsy_[c0_ + k_], sz = hsz_[c0_ + k_];
                    SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);
                    T = sl_force_pair(P, &A, j, dx, dy, dz, r2, vx, vy, vz, rho, press, kind,
                                      mueff, wvx, wvy, wvz, kc, CFG(use_delta) != 0,
                                      CFG(hydrostatic), CFG(rheology), 0);
                } else {
                    T.amu = TB.amu[k_];
                    T.d1 = TB.d1[k_];
                    T.d2 = TB.d2[k_];
                    T.ax = TB.ax[k_];
                    T.ay = TB.ay[k_];
                    T.az = TB.az[k_];
                    T.lx = TB.lx[k_];
                    T.ly = TB.ly[k_];
                    T.lz = TB.lz[k_];
                    T.mom = TB.mom[k_];
                    if (transpose) {
                        for (int c = 0; c < 9; c++) T.g[c] = TB.g[c][k_];
                        for (int c = 0; c < 3; c++) T.gm[c] = TB.gm[c][k_];
                        T.gmom = TB.gmom[k_];
                    }
                    T.use = TB.flags[k_] & 1;
                    T.diffuse = (TB.flags[k_] >> 1) & 1;
                    T.body_b = (TB.flags[k_] >> 2) & 1;
                }
                sl_force_add(P, &S, A.moves_a, transpose, &T);
            }
        }
    } else {
        SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                              { SL_FORCE_ONE_PAIR })
    }
#else
    SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount,
                          { SL_FORCE_ONE_PAIR })
#endif
#undef SL_FORCE_ONE_PAIR

    REAL accx = S.accx, accy = S.accy, accz = S.accz, lvx = S.lvx, lvy = S.lvy, lvz = S.lvz;
    const REAL rhoa = A.rhoa, mua = A.mua;
    const int fluid_a = A.fluid_a, body_a = A.body_a;
    REAL dt_cv = h / (P->c0 + S.visc_max);
    if (CFG(visc) == SL_VISC_LAMINAR) {
        if ((CFG(kernel_corr) == SL_KC_PARTICLE) & fluid_a & !((CFG(bodies) != 0) & S.near_body)) {
            /* the second moment sum V F r^2 is -dim for an exact Laplacian; near free surfaces
             * (truncated support) the factor is held at 1.25 */
            const REAL dimr = three ? R(3.0) : R(2.0);
            const REAL k = dimr / sl_max(-S.moment, R(0.8) * dimr);
            lvx *= k;
            lvy *= k;
            lvz *= k;
        }
        accx += lvx;
        accy += lvy;
        accz += lvz;
    }
    if (transpose) {
        /* (grad v)^T . grad mu / rho_a, both gradients with the first-moment correction */
        REAL k = R(1.0);
        if (CFG(kernel_corr)) {
            const REAL dimr = three ? R(3.0) : R(2.0);
            k = dimr / sl_max(-S.gmom, R(0.8) * dimr);
        }
        const REAL kk = k * k / rhoa;
        accx += (S.gm[0] * S.g[0] + S.gm[1] * S.g[3] + S.gm[2] * S.g[6]) * kk;
        accy += (S.gm[0] * S.g[1] + S.gm[1] * S.g[4] + S.gm[2] * S.g[7]) * kk;
        if (three) accz += (S.gm[0] * S.g[2] + S.gm[1] * S.g[5] + S.gm[2] * S.g[8]) * kk;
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
    drho[i] = S.dsum;
}

#endif
