/* integrate.cl: entry points (OpenCL and CUDA) of the time integration (bodies in integrate.h) */
#include "integrate.h"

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
