/* cells.cl: entry points (OpenCL and CUDA) of the cell sort (bodies in cells.h) */
#include "cells.h"

SL_KERNEL cell_keys(CONST sl_params *P, uint n, uint npad, GLOBAL const REAL *x,
                    GLOBAL const REAL *y, GLOBAL const REAL *z, GLOBAL const sl_u32 *id,
                    GLOBAL sl_u64 *key, GLOBAL sl_u32 *perm)
{
    uint i = SL_GID;
    if (i < npad) k_cell_keys(i, P, n, x, y, z, id, key, perm);
}

SL_KERNEL cell_zero(uint ncells, GLOBAL sl_u32 *count)
{
    uint c = SL_GID;
    if (c < ncells) k_cell_zero(c, count);
}

SL_KERNEL cell_count(CONST sl_params *P, uint n, GLOBAL const REAL *x, GLOBAL const REAL *y,
                     GLOBAL const REAL *z, GLOBAL sl_u32 *pcell, GLOBAL SL_ATOMIC_U32 *count)
{
    uint i = SL_GID;
    if (i < n) k_cell_count(i, P, x, y, z, pcell, count);
}

SL_KERNEL chunk_sum(uint nchunks, uint ncells, GLOBAL const sl_u32 *count, GLOBAL sl_u32 *csum)
{
    uint k = SL_GID;
    if (k < nchunks) k_chunk_sum(k, ncells, count, csum);
}

SL_KERNEL chunk_scan(uint nchunks, GLOBAL sl_u32 *csum)
{
    if (SL_GID == 0) k_chunk_scan(nchunks, csum);
}

SL_KERNEL cell_start(uint nchunks, uint ncells, GLOBAL const sl_u32 *csum, GLOBAL sl_u32 *cbeg,
                     GLOBAL sl_u32 *cend)
{
    uint k = SL_GID;
    if (k < nchunks) k_cell_start(k, ncells, csum, cbeg, cend);
}

SL_KERNEL cell_scatter(uint n, GLOBAL const sl_u32 *pcell, GLOBAL SL_ATOMIC_U32 *cursor,
                       GLOBAL sl_u32 *perm)
{
    uint i = SL_GID;
    if (i < n) k_cell_scatter(i, pcell, cursor, perm);
}

SL_KERNEL cell_sort_ids(uint ncells, GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                        GLOBAL const sl_u32 *id, GLOBAL sl_u32 *perm)
{
    uint c = SL_GID;
    if (c < ncells) k_cell_sort_ids(c, cbeg, cend, id, perm);
}

SL_KERNEL cell_ranges(uint ncells, uint n, GLOBAL const sl_u64 *key, GLOBAL sl_u32 *cbeg,
                      GLOBAL sl_u32 *cend)
{
    uint c = SL_GID;
    if (c < ncells) k_cell_ranges(c, n, key, cbeg, cend);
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

SL_KERNEL count_neighbours(CONST sl_params *P, uint n, GLOBAL const REAL *x,
                           GLOBAL const REAL *y, GLOBAL const REAL *z, GLOBAL const sl_u32 *id,
                           GLOBAL const sl_u32 *kind, GLOBAL const sl_u32 *cbeg,
                           GLOBAL const sl_u32 *cend,
                           GLOBAL const sl_u32 *vlist, GLOBAL const sl_u32 *vcount,
                           GLOBAL sl_u32 *count, GLOBAL sl_u32 *idsum, GLOBAL sl_u32 *idsq)
{
    uint i = SL_GID;
    if (i < n)
        k_count_neighbours(i, P, x, y, z, id, kind, cbeg, cend, vlist, vcount, count, idsum,
                           idsq);
}

SL_KERNEL vlist_build(CONST sl_params *P, uint n, GLOBAL const REAL *x, GLOBAL const REAL *y,
                      GLOBAL const REAL *z, GLOBAL const sl_u32 *kind, GLOBAL const REAL *gox,
                      GLOBAL const REAL *goy, GLOBAL const REAL *goz, GLOBAL const sl_u32 *cbeg,
                      GLOBAL const sl_u32 *cend, GLOBAL sl_u32 *vlist, GLOBAL sl_u32 *vcount,
                      GLOBAL REAL *x0, GLOBAL REAL *y0, GLOBAL REAL *z0)
{
    uint i = SL_GID;
    if (i < n)
        k_vlist_build(i, P, x, y, z, kind, gox, goy, goz, cbeg, cend, vlist, vcount, x0, y0, z0);
}

SL_KERNEL vlist_drift_chunk(CONST sl_params *P, uint nchunks, uint n, uint chunk,
                            GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                            GLOBAL const REAL *x0, GLOBAL const REAL *y0, GLOBAL const REAL *z0,
                            GLOBAL REAL *out)
{
    uint c = SL_GID;
    if (c < nchunks) k_vlist_drift_chunk(c, P, n, chunk, x, y, z, x0, y0, z0, out);
}
