/* fluid.cl: entry points (OpenCL and CUDA) of the fluid stages (bodies in fluid.h, rheology.h, mdbc.h) */
#include "fluid.h"
#include "rheology.h"
#include "mdbc.h"

SL_KERNEL eos(CONST sl_params *P, uint n, GLOBAL const REAL *rho, GLOBAL REAL *p)
{
    uint i = SL_GID;
    if (i < n) k_eos(i, P, rho, p);
}

SL_KERNEL mdbc(CONST sl_params *P, uint n,
                   GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                   GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                   GLOBAL REAL *rho, GLOBAL const sl_u32 *kind,
                   GLOBAL const REAL *gox, GLOBAL const REAL *goy, GLOBAL const REAL *goz,
                   GLOBAL const REAL *bstate,
                   GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                   GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                   GLOBAL REAL *wvx, GLOBAL REAL *wvy, GLOBAL REAL *wvz)
{
    uint i = SL_GID;
    if (i < n)
        k_mdbc(i, P, x, y, z, vx, vy, vz, rho, kind, gox, goy, goz, bstate, cbeg, cend, vlist,
               vcount, wvx, wvy, wvz);
}

SL_KERNEL strain_rate(CONST sl_params *P, uint n,
                          GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                          GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                          GLOBAL const REAL *wvx, GLOBAL const REAL *wvy, GLOBAL const REAL *wvz,
                          GLOBAL const REAL *rho, GLOBAL const sl_u32 *kind,
                          GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                          GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                          GLOBAL REAL *mu, GLOBAL REAL *gdot)
{
    uint i = SL_GID;
    if (i < n)
        k_strain_rate(i, P, x, y, z, vx, vy, vz, wvx, wvy, wvz, rho, kind, cbeg, cend, vlist,
                      vcount, mu, gdot);
}

SL_KERNEL laminar_factor(CONST sl_params *P, uint n,
                         GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                         GLOBAL const REAL *rho, GLOBAL const sl_u32 *kind,
                         GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                         GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                         GLOBAL REAL *kc)
{
    uint i = SL_GID;
    if (i < n) k_laminar_factor(i, P, x, y, z, rho, kind, cbeg, cend, vlist, vcount, kc);
}

SL_KERNEL fluid_forces(CONST sl_params *P, uint n,
                           GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                           GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                           GLOBAL const REAL *rho, GLOBAL const REAL *press,
                           GLOBAL const sl_u32 *kind,
                           GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                           GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                           GLOBAL const REAL *mu, GLOBAL const REAL *wvx,
                           GLOBAL const REAL *wvy, GLOBAL const REAL *wvz,
                           GLOBAL const REAL *kc, GLOBAL REAL *ax, GLOBAL REAL *ay, GLOBAL REAL *az,
                           GLOBAL REAL *drho, GLOBAL REAL *dtp)
{
    uint i = SL_GID;
    if (i < n)
        k_fluid_forces(i, P, x, y, z, vx, vy, vz, rho, press, kind, cbeg, cend, vlist, vcount, mu,
                       wvx, wvy, wvz, kc, ax, ay, az, drho, dtp);
}
