/* bodies.h: the particle side of rigid bodies (thesis 3.6, eqs 3.61-3.65), for every backend.
 *  body_slots: where each body particle sits after the sort (slot[id - id0] = index).
 *  body_sum:   one work-item per body adds the fluid force on its particles, m_k f_k (3.61-3.63,
 *              f_k from fluid.h), and their torque (r_k - R0) x m_k f_k (3.64), in the order of
 *              the particles' ids: a fixed order, no atomics, the same bytes on every backend.
 *              The lever arm is the rotated body-frame offset, so a body across a periodic
 *              boundary needs no unwrapping. With a per-particle viscosity it also sums the
 *              surface layer's viscosities and counts them (rheology.h), for the mean the
 *              torque correction uses (src/bodies.c); without, those two sums are 0.
 *  body_place: every body particle at R0 + Q r0 with velocity V + Omega x (Q r0) (3.65); its
 *              position compensation is cleared (the body's centre is kept in double on the
 *              host, src/bodies.c); with mDBC its ghost offset, Q times the body-frame
 *              mirror across the analytic surface (sl_body_ghost).
 * The per-body state (SL_BODY_STATE reals: centre, velocity, angular velocity, rotation matrix
 * row-major) is written by the host before body_place and body_sum. */
#ifndef SL_BODIES_H
#define SL_BODIES_H
#include "integrate.h"

#define SL_BODY_STATE 22
#define SL_BODY_SUMS 8

/* the lever arm Q r0 of body particle k (Q: the rotation matrix, row-major) */
static INLINE void sl_body_arm(GLOBAL const REAL *Q, REAL bx, REAL by, REAL bz, REAL *dx,
                               REAL *dy, REAL *dz)
{
    *dx = Q[0] * bx + Q[1] * by + Q[2] * bz;
    *dy = Q[3] * bx + Q[4] * by + Q[5] * bz;
    *dz = Q[6] * bx + Q[7] * by + Q[8] * bz;
}

static INLINE void k_body_slots(uint i, uint id0, GLOBAL const sl_u32 *kind,
                                GLOBAL const sl_u32 *id, GLOBAL sl_u32 *slot)
{
    if (kind[i] >= (sl_u32)SL_KIND_BODY) slot[id[i] - id0] = i;
}

static INLINE void k_body_sum(uint b, CONST sl_params *P, GLOBAL const sl_u32 *first,
                              GLOBAL const sl_u32 *slot, GLOBAL const REAL *r0x,
                              GLOBAL const REAL *r0y, GLOBAL const REAL *r0z,
                              GLOBAL const REAL *state, GLOBAL const REAL *ax,
                              GLOBAL const REAL *ay, GLOBAL const REAL *az,
                              GLOBAL const REAL *mu, GLOBAL REAL *sums)
{
    const int three = CFG(dim) == 3;
    const REAL m = P->mass;
    GLOBAL const REAL *Q = state + SL_BODY_STATE * b + 9;
    REAL fx = R(0.0), fy = R(0.0), fz = R(0.0), tx = R(0.0), ty = R(0.0), tz = R(0.0);
    REAL mu_sum = R(0.0), mu_count = R(0.0);
    for (uint k = first[b]; k < first[b + 1]; k++) {
        const uint i = slot[k];
        const REAL gx = m * ax[i], gy = m * ay[i], gz = three ? m * az[i] : R(0.0);
        const REAL bx = r0x[k], by = r0y[k], bz = three ? r0z[k] : R(0.0);
        REAL dx, dy, dz;
        sl_body_arm(Q, bx, by, bz, &dx, &dy, &dz);
        fx += gx;
        fy += gy;
        fz += gz;
        tx += dy * gz - dz * gy;
        ty += dz * gx - dx * gz;
        tz += dx * gy - dy * gx;
        if (CFG(rheology) && mu[i] > R(0.0)) {
            mu_sum += mu[i];
            mu_count += R(1.0);
        }
    }
    GLOBAL REAL *s = sums + SL_BODY_SUMS * b;
    s[0] = fx; s[1] = fy; s[2] = fz;
    s[3] = tx; s[4] = ty; s[5] = tz;
    s[6] = mu_sum; s[7] = mu_count;
}

/* the mDBC ghost offset of a body particle at body-frame b (body frame too): b mirrored across
 * the shape's surface along its normal, 2 d n, with d the depth below the surface to first order
 * in the ellipsoid's implicit function F = sum b_a^2 / s_a^2 (exact for a sphere:
 * d = (1 - sqrt F) sqrt F / |grad F / 2| = a - |b|); zero for a cluster and at the centre,
 * where the particle shows its rigid velocity (mdbc.h) */
static INLINE void sl_body_ghost(GLOBAL const REAL *s, int three, REAL bx, REAL by, REAL bz,
                                 REAL *ox, REAL *oy, REAL *oz)
{
    *ox = R(0.0);
    *oy = R(0.0);
    *oz = R(0.0);
    if (s[21] == R(0.0)) return;
    const REAL ux = bx / (s[18] * s[18]), uy = by / (s[19] * s[19]);
    const REAL uz = three ? bz / (s[20] * s[20]) : R(0.0);
    const REAL F = bx * ux + by * uy + (three ? bz * uz : R(0.0));
    const REAL g = sl_sqrt(ux * ux + uy * uy + uz * uz);
    if (!(g > R(0.0))) return;
    const REAL rf = sl_sqrt(F);
    const REAL t = R(2.0) * ((R(1.0) - rf) * rf / g) / g;
    *ox = t * ux;
    *oy = t * uy;
    *oz = t * uz;
}

static INLINE void k_body_place(uint k, CONST sl_params *P, GLOBAL const sl_u32 *slot,
                                GLOBAL const sl_u32 *kind, GLOBAL const REAL *r0x,
                                GLOBAL const REAL *r0y, GLOBAL const REAL *r0z,
                                GLOBAL const REAL *state,
                                GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z,
                                GLOBAL REAL *vx, GLOBAL REAL *vy, GLOBAL REAL *vz,
                                GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz,
                                GLOBAL REAL *gox, GLOBAL REAL *goy, GLOBAL REAL *goz)
{
    const int three = CFG(dim) == 3;
    const uint i = slot[k];
    GLOBAL const REAL *s = state + SL_BODY_STATE * (kind[i] - (sl_u32)SL_KIND_BODY);
    GLOBAL const REAL *Q = s + 9;
    const REAL bx = r0x[k], by = r0y[k], bz = three ? r0z[k] : R(0.0);
    REAL dx, dy, dz;
    sl_body_arm(Q, bx, by, bz, &dx, &dy, &dz);
    const REAL px = s[0] + dx, py = s[1] + dy;
    x[i] = CFG(periodic_x) ? sl_wrap(px, P->lo[0], P->len[0]) : px;
    y[i] = CFG(periodic_y) ? sl_wrap(py, P->lo[1], P->len[1]) : py;
    vx[i] = s[3] + (s[7] * dz - s[8] * dy);
    vy[i] = s[4] + (s[8] * dx - s[6] * dz);
    cx[i] = R(0.0);
    cy[i] = R(0.0);
    if (three) {
        const REAL pz = s[2] + dz;
        z[i] = CFG(periodic_z) ? sl_wrap(pz, P->lo[2], P->len[2]) : pz;
        vz[i] = s[5] + (s[6] * dy - s[7] * dx);
        cz[i] = R(0.0);
    }
    if (CFG(walls) == SL_WALLS_MDBC) {
        REAL ox, oy, oz, wx, wy, wz;
        sl_body_ghost(s, three, bx, by, bz, &ox, &oy, &oz);
        sl_body_arm(Q, ox, oy, oz, &wx, &wy, &wz);
        gox[i] = wx;
        goy[i] = wy;
        if (three) goz[i] = wz;
    }
}

#endif
