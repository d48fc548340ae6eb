/* cells.cl: entry points (OpenCL and CUDA) of the cell sort (bodies in cells.h) */
#include "cells.h"

SL_KERNEL cell_keys(CONST sl_params *P, uint n, uint npad, GLOBAL const REAL *x,
                        GLOBAL const REAL *y, GLOBAL const REAL *z, GLOBAL const sl_u32 *id,
                        GLOBAL sl_u64 *key, GLOBAL sl_u32 *perm)
{
    uint i = SL_GID;
    if (i < npad) k_cell_keys(i, P, n, x, y, z, id, key, perm);
}

SL_KERNEL bitonic_pass(uint npad, uint j, uint k, GLOBAL sl_u64 *key, GLOBAL sl_u32 *perm)
{
    uint i = SL_GID;
    if (i < npad) k_bitonic_pass(i, j, k, key, perm);
}

SL_KERNEL gather_real(uint n, GLOBAL const sl_u32 *perm, GLOBAL const REAL *src,
                          GLOBAL REAL *dst)
{
    uint i = SL_GID;
    if (i < n) k_gather_real(i, perm, src, dst);
}

SL_KERNEL gather_u32(uint n, GLOBAL const sl_u32 *perm, GLOBAL const sl_u32 *src,
                         GLOBAL sl_u32 *dst)
{
    uint i = SL_GID;
    if (i < n) k_gather_u32(i, perm, src, dst);
}

SL_KERNEL cell_clear(uint ncells, GLOBAL sl_u32 *cbeg, GLOBAL sl_u32 *cend)
{
    uint i = SL_GID;
    if (i < ncells) k_cell_clear(i, cbeg, cend);
}

SL_KERNEL cell_bounds(uint n, GLOBAL const sl_u64 *key, GLOBAL sl_u32 *cbeg,
                          GLOBAL sl_u32 *cend)
{
    uint i = SL_GID;
    if (i < n) k_cell_bounds(i, n, key, cbeg, cend);
}

SL_KERNEL count_neighbours(CONST sl_params *P, uint n, GLOBAL const REAL *x,
                               GLOBAL const REAL *y, GLOBAL const REAL *z, GLOBAL const sl_u32 *id,
                               GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                               GLOBAL sl_u32 *count, GLOBAL sl_u32 *idsum, GLOBAL sl_u32 *idsq)
{
    uint i = SL_GID;
    if (i < n) k_count_neighbours(i, P, x, y, z, id, cbeg, cend, count, idsum, idsq);
}
