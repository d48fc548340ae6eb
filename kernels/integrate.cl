/* integrate.cl: entry points (OpenCL and CUDA) of the time integration, of particle shifting
 * and of the rigid bodies (bodies in integrate.h, shifting.h and bodies.h) */
#include "integrate.h"
#include "shifting.h"
#include "bodies.h"

#define SL_STATE_ARGS GLOBAL const sl_u32 *kind, GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z, \
    GLOBAL REAL *vx, GLOBAL REAL *vy, GLOBAL REAL *vz, GLOBAL REAL *rho,                         \
    GLOBAL const REAL *ax, GLOBAL const REAL *ay, GLOBAL const REAL *az, GLOBAL const REAL *drho
#define SL_COMP_ARGS GLOBAL REAL *cx, GLOBAL REAL *cy, GLOBAL REAL *cz

SL_KERNEL sym_predict(CONST sl_params *P, uint n, REAL dt, SL_STATE_ARGS,
                          GLOBAL REAL *vx0, GLOBAL REAL *vy0, GLOBAL REAL *vz0, GLOBAL REAL *rho_n,
                          SL_COMP_ARGS)
{
    uint i = SL_GID;
    if (i < n)
        k_sym_predict(i, P, dt, kind, x, y, z, vx, vy, vz, rho, ax, ay, az, drho,
                      vx0, vy0, vz0, rho_n, cx, cy, cz);
}

SL_KERNEL sym_correct(CONST sl_params *P, uint n, REAL dt, SL_STATE_ARGS,
                          GLOBAL const REAL *vx0, GLOBAL const REAL *vy0, GLOBAL const REAL *vz0,
                          GLOBAL const REAL *rho_n, SL_COMP_ARGS)
{
    uint i = SL_GID;
    if (i < n)
        k_sym_correct(i, P, dt, kind, x, y, z, vx, vy, vz, rho, ax, ay, az, drho,
                      vx0, vy0, vz0, rho_n, cx, cy, cz);
}

SL_KERNEL verlet(CONST sl_params *P, uint n, REAL dt, int euler, SL_STATE_ARGS,
                     GLOBAL REAL *vxp, GLOBAL REAL *vyp, GLOBAL REAL *vzp, GLOBAL REAL *rhop,
                     SL_COMP_ARGS)
{
    uint i = SL_GID;
    if (i < n)
        k_verlet(i, P, dt, euler, kind, x, y, z, vx, vy, vz, rho, ax, ay, az, drho,
                 vxp, vyp, vzp, rhop, cx, cy, cz);
}

SL_KERNEL shift_gradient(CONST sl_params *P, uint n,
                         GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                         GLOBAL const REAL *rho, GLOBAL const sl_u32 *kind,
                         GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                         GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                         GLOBAL REAL *gcx, GLOBAL REAL *gcy, GLOBAL REAL *gcz)
{
    uint i = SL_GID;
    if (i < n)
        k_shift_gradient(i, P, x, y, z, rho, kind, cbeg, cend, vlist, vcount, gcx, gcy, gcz);
}

SL_KERNEL shift_displacement(CONST sl_params *P, uint n, REAL dt, GLOBAL const sl_u32 *kind,
                             GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                             GLOBAL REAL *gcx, GLOBAL REAL *gcy, GLOBAL REAL *gcz)
{
    uint i = SL_GID;
    if (i < n) k_shift_displacement(i, P, dt, kind, vx, vy, vz, gcx, gcy, gcz);
}

SL_KERNEL shift_density(CONST sl_params *P, uint n,
                        GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                        GLOBAL const sl_u32 *kind,
                        GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                        GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                        GLOBAL const REAL *gcx, GLOBAL const REAL *gcy, GLOBAL const REAL *gcz,
                        GLOBAL REAL *sdrho)
{
    uint i = SL_GID;
    if (i < n)
        k_shift_density(i, P, x, y, z, kind, cbeg, cend, vlist, vcount, gcx, gcy, gcz, sdrho);
}

SL_KERNEL shift_apply(CONST sl_params *P, uint n, GLOBAL const sl_u32 *kind,
                      GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z, GLOBAL REAL *rho,
                      GLOBAL const REAL *gcx, GLOBAL const REAL *gcy, GLOBAL const REAL *gcz,
                      GLOBAL const REAL *sdrho, SL_COMP_ARGS)
{
    uint i = SL_GID;
    if (i < n) k_shift_apply(i, P, kind, x, y, z, rho, gcx, gcy, gcz, sdrho, cx, cy, cz);
}

SL_KERNEL body_slots(uint n, uint id0, GLOBAL const sl_u32 *kind, GLOBAL const sl_u32 *id,
                     GLOBAL sl_u32 *slot)
{
    uint i = SL_GID;
    if (i < n) k_body_slots(i, id0, kind, id, slot);
}

SL_KERNEL body_sum(CONST sl_params *P, uint nb, GLOBAL const sl_u32 *first,
                   GLOBAL const sl_u32 *slot, GLOBAL const REAL *r0x, GLOBAL const REAL *r0y,
                   GLOBAL const REAL *r0z, GLOBAL const REAL *state, GLOBAL const REAL *ax,
                   GLOBAL const REAL *ay, GLOBAL const REAL *az, GLOBAL const REAL *mu,
                   GLOBAL REAL *sums)
{
    uint b = SL_GID;
    if (b < nb) k_body_sum(b, P, first, slot, r0x, r0y, r0z, state, ax, ay, az, mu, sums);
}

SL_KERNEL body_place(CONST sl_params *P, uint np, GLOBAL const sl_u32 *slot,
                     GLOBAL const sl_u32 *kind, GLOBAL const REAL *r0x, GLOBAL const REAL *r0y,
                     GLOBAL const REAL *r0z, GLOBAL const REAL *state,
                     GLOBAL REAL *x, GLOBAL REAL *y, GLOBAL REAL *z,
                     GLOBAL REAL *vx, GLOBAL REAL *vy, GLOBAL REAL *vz, SL_COMP_ARGS,
                     GLOBAL REAL *gox, GLOBAL REAL *goy, GLOBAL REAL *goz)
{
    uint k = SL_GID;
    if (k < np)
        k_body_place(k, P, slot, kind, r0x, r0y, r0z, state, x, y, z, vx, vy, vz, cx, cy, cz,
                     gox, goy, goz);
}
