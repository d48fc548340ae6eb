/* fluid.cl: OpenCL entry points of the fluid interaction (bodies in fluid.h) */
#include "fluid.h"

__kernel void eos(CONST sl_params *P, uint n, GLOBAL const REAL *rho, GLOBAL REAL *p)
{
    uint i = get_global_id(0);
    if (i < n) k_eos(i, P, rho, p);
}

__kernel void fluid_forces(CONST sl_params *P, uint n,
                           GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                           GLOBAL const REAL *vx, GLOBAL const REAL *vy, GLOBAL const REAL *vz,
                           GLOBAL const REAL *rho, GLOBAL const REAL *press,
                           GLOBAL const sl_u32 *kind,
                           GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                           GLOBAL REAL *ax, GLOBAL REAL *ay, GLOBAL REAL *az,
                           GLOBAL REAL *drho, GLOBAL REAL *dtp)
{
    uint i = get_global_id(0);
    if (i < n)
        k_fluid_forces(i, P, x, y, z, vx, vy, vz, rho, press, kind, cbeg, cend,
                       ax, ay, az, drho, dtp);
}
