/* cells.h: the cell sort of DESIGN.md 4.1, as kernel bodies.
 * Key = (cell index << 32) | persistent id, so the sorted order is a function of the positions
 * alone. Cells have edge >= 2h (the kernel support); periodic axes wrap the grid, and the
 * position shift of a wrapped neighbour cell is returned so distances use the nearest image. */
#ifndef SL_CELLS_H
#define SL_CELLS_H
#include "params.h"

#define SL_KEY_PAD (~(sl_u64)0)

/* cell coordinate of a position along one axis, clamped into the grid (NaN goes to 0) */
static INLINE int sl_cell_coord(REAL x, REAL lo, REAL inv_cell, int nc)
{
    REAL t = (x - lo) * inv_cell;
    if (!(t >= R(0.0))) return 0;
    if (t >= (REAL)nc) return nc - 1;
    return (int)t;
}

static INLINE int sl_cell_index(CONST sl_params *P, REAL x, REAL y, REAL z)
{
    int cx = sl_cell_coord(x, P->lo[0], P->inv_cell[0], P->ncell[0]);
    int cy = sl_cell_coord(y, P->lo[1], P->inv_cell[1], P->ncell[1]);
    int cz = CFG(dim) == 3 ? sl_cell_coord(z, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    return cx + P->ncell[0] * (cy + P->ncell[1] * cz);
}

/* Neighbour cell along one axis: c + d, wrapped on a periodic axis (then *shift is the offset to
 * add to the neighbour's coordinate), or -1 past the edge of a closed axis. */
static INLINE int sl_stencil_axis(int c, int d, int nc, int periodic, REAL len, REAL *shift)
{
    int cn = c + d;
    *shift = R(0.0);
    if (cn < 0) {
        if (!periodic) return -1;
        cn += nc;
        *shift = -len;
    } else if (cn >= nc) {
        if (!periodic) return -1;
        cn -= nc;
        *shift = len;
    }
    return cn;
}

/* one key per padded slot: real particles get (cell, id), padding sorts last */
static INLINE void k_cell_keys(uint i, CONST sl_params *P, uint n,
                               GLOBAL const REAL *x, GLOBAL const REAL *y, GLOBAL const REAL *z,
                               GLOBAL const sl_u32 *id, GLOBAL sl_u64 *key, GLOBAL sl_u32 *perm)
{
    if (i < n) {
        REAL zi = CFG(dim) == 3 ? z[i] : R(0.0);
        sl_u64 c = (sl_u64)(sl_u32)sl_cell_index(P, x[i], y[i], zi);
        key[i] = (c << 32) | (sl_u64)id[i];
    } else {
        key[i] = SL_KEY_PAD;
    }
    perm[i] = i;
}

/* one compare-exchange pass (j, k) of a bitonic sort over a power-of-two length */
static INLINE void k_bitonic_pass(uint i, uint j, uint k, GLOBAL sl_u64 *key, GLOBAL sl_u32 *perm)
{
    uint l = i ^ j;
    if (l <= i) return;
    sl_u64 a = key[i], b = key[l];
    int ascending = (i & k) == 0;
    if (ascending ? (a > b) : (a < b)) {
        key[i] = b;
        key[l] = a;
        sl_u32 t = perm[i];
        perm[i] = perm[l];
        perm[l] = t;
    }
}

static INLINE void k_gather_real(uint i, GLOBAL const sl_u32 *perm, GLOBAL const REAL *src,
                                 GLOBAL REAL *dst)
{
    dst[i] = src[perm[i]];
}

static INLINE void k_gather_u32(uint i, GLOBAL const sl_u32 *perm, GLOBAL const sl_u32 *src,
                                GLOBAL sl_u32 *dst)
{
    dst[i] = src[perm[i]];
}

static INLINE void k_cell_clear(uint i, GLOBAL sl_u32 *cbeg, GLOBAL sl_u32 *cend)
{
    cbeg[i] = 0;
    cend[i] = 0;
}

/* begin/end of each occupied cell from the sorted keys (empty cells keep begin == end) */
static INLINE void k_cell_bounds(uint i, uint n, GLOBAL const sl_u64 *key, GLOBAL sl_u32 *cbeg,
                                 GLOBAL sl_u32 *cend)
{
    sl_u32 c = (sl_u32)(key[i] >> 32);
    if (i == 0 || (sl_u32)(key[i - 1] >> 32) != c) cbeg[c] = i;
    if (i == n - 1 || (sl_u32)(key[i + 1] >> 32) != c) cend[c] = i + 1;
}

/* Loop over the neighbour cells of (cx, cy, cz) in the one canonical order (z, y, x from -1 to
 * 1), particles in sorted order inside each cell. the body (the variadic part) sees j and the image offset sx, sy, sz. */
#define SL_FOR_EACH_NEIGHBOUR(P, cx, cy, cz, cbeg, cend, ...)                                    \
    for (int dz_ = (CFG(dim) == 3 ? -1 : 0); dz_ <= (CFG(dim) == 3 ? 1 : 0); dz_++) {             \
        REAL sz = R(0.0);                                                                         \
        int nz_ = CFG(dim) == 3                                                                   \
            ? sl_stencil_axis(cz, dz_, P->ncell[2], CFG(periodic_z), P->len[2], &sz) : 0;         \
        if (nz_ < 0) continue;                                                                    \
        for (int dy_ = -1; dy_ <= 1; dy_++) {                                                     \
            REAL sy;                                                                              \
            int ny_ = sl_stencil_axis(cy, dy_, P->ncell[1], CFG(periodic_y), P->len[1], &sy);     \
            if (ny_ < 0) continue;                                                                \
            for (int dx_ = -1; dx_ <= 1; dx_++) {                                                 \
                REAL sx;                                                                          \
                int nx_ = sl_stencil_axis(cx, dx_, P->ncell[0], CFG(periodic_x), P->len[0], &sx); \
                if (nx_ < 0) continue;                                                            \
                int c_ = nx_ + P->ncell[0] * (ny_ + P->ncell[1] * nz_);                           \
                for (sl_u32 j = cbeg[c_]; j < cend[c_]; j++) { __VA_ARGS__ }                        \
            }                                                                                     \
        }                                                                                         \
    }

/* neighbour statistics of particle i: how many j != i lie within the support, and two id
 * checksums (for the brute-force test and for interactions/s in the bench) */
static INLINE void k_count_neighbours(uint i, CONST sl_params *P, GLOBAL const REAL *x,
                                      GLOBAL const REAL *y, GLOBAL const REAL *z,
                                      GLOBAL const sl_u32 *id, GLOBAL const sl_u32 *cbeg,
                                      GLOBAL const sl_u32 *cend, GLOBAL sl_u32 *count,
                                      GLOBAL sl_u32 *idsum, GLOBAL sl_u32 *idsq)
{
    REAL xa = x[i], ya = y[i], za = CFG(dim) == 3 ? z[i] : R(0.0);
    int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    int cz = CFG(dim) == 3 ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    sl_u32 cnt = 0, s1 = 0, s2 = 0;
    SL_FOR_EACH_NEIGHBOUR(P, cx, cy, cz, cbeg, cend, {
        if (j == i) continue;
        REAL dx = xa - (x[j] + sx), dy = ya - (y[j] + sy);
        REAL dz = CFG(dim) == 3 ? za - (z[j] + sz) : R(0.0);
        REAL r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= P->support2) continue;
        cnt++;
        s1 += id[j];
        s2 += id[j] * id[j];
    })
    count[i] = cnt;
    idsum[i] = s1;
    idsq[i] = s2;
}

#endif
