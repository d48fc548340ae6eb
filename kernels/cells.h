/* cells.h: the cell sort of DESIGN.md 4.1, as kernel bodies.
 * Key = (cell index << 32) | persistent id, so the sorted order is a function of the positions
 * alone. Cells have edge >= 2h / cell_reach (the kernel support 2h, or h; with a Verlet list
 * (2h + skin) / cell_reach), so the support of a particle lies in the cells up to cell_reach away
 * along each axis; periodic axes wrap the grid, and the position shift of a wrapped neighbour
 * cell is returned so distances use the nearest image. */
#ifndef SL_CELLS_H
#define SL_CELLS_H
#include "params.h"

#define SL_KEY_PAD (~(sl_u64)0)

/* a coordinate within one length of a periodic axis, wrapped into [lo, lo + len) */
static INLINE REAL sl_wrap(REAL x, REAL lo, REAL len)
{
    if (x < lo) return x + len;
    if (x >= lo + len) return x - len;
    return x;
}

/* the ghost node of an mDBC wall or body particle (mdbc.h): its position plus its ghost offset,
 * wrapped into the periodic axes */
static INLINE void sl_ghost_node(CONST sl_params *P, REAL px, REAL py, REAL pz, REAL ox, REAL oy,
                                 REAL oz, REAL *gx, REAL *gy, REAL *gz)
{
    *gx = px + ox;
    *gy = py + oy;
    *gz = CFG(dim) == 3 ? pz + oz : R(0.0);
    if (CFG(periodic_x)) *gx = sl_wrap(*gx, P->lo[0], P->len[0]);
    if (CFG(periodic_y)) *gy = sl_wrap(*gy, P->lo[1], P->len[1]);
    if (CFG(dim) == 3)
        if (CFG(periodic_z)) *gz = sl_wrap(*gz, P->lo[2], P->len[2]);
}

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

/* Cell tables: cbeg[c] and cend[c] bound cell c's particles in sorted order, and an empty cell
 * has cbeg = cend = the position it would take. So cbeg[c] = cend[c - 1] and the cells of one
 * x-row are one contiguous range, which the neighbour loop below walks in one pass. */

/* first position in the sorted keys[0..n) whose cell is >= c (binary search) */
static INLINE sl_u32 sl_first_of_cell(GLOBAL const sl_u64 *key, sl_u32 n, sl_u32 c)
{
    sl_u32 lo = 0, hi = n;
    while (lo < hi) {
        sl_u32 mid = lo + (hi - lo) / 2;
        if ((sl_u32)(key[mid] >> 32) < c) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

/* cell tables from keys sorted by a radix sort (CUDA) */
static INLINE void k_cell_ranges(uint c, uint n, GLOBAL const sl_u64 *key, GLOBAL sl_u32 *cbeg,
                                 GLOBAL sl_u32 *cend)
{
    cbeg[c] = sl_first_of_cell(key, n, c);
    cend[c] = sl_first_of_cell(key, n, c + 1);
}

/* The counting sort by cell (OpenCL), in five passes, whose result does not depend on the
 * order the atomics happen in: count particles per cell; exclusive scan of the counts (chunk
 * sums, one scan of the chunk sums, then each chunk); scatter each particle to a free slot of
 * its cell; sort each cell's slots by id. The result is the unique (cell, id) order. */
#define SL_SCAN_CHUNK 256u

static INLINE void k_cell_zero(uint c, GLOBAL sl_u32 *count) { count[c] = 0; }

static INLINE void k_cell_count(uint i, CONST sl_params *P, GLOBAL const REAL *x,
                                GLOBAL const REAL *y, GLOBAL const REAL *z,
                                GLOBAL sl_u32 *pcell, GLOBAL SL_ATOMIC_U32 *count)
{
    sl_u32 c = (sl_u32)sl_cell_index(P, x[i], y[i], CFG(dim) == 3 ? z[i] : R(0.0));
    pcell[i] = c;
    sl_atomic_inc(&count[c]);
}

static INLINE void k_chunk_sum(uint k, uint ncells, GLOBAL const sl_u32 *count,
                               GLOBAL sl_u32 *csum)
{
    sl_u32 end = sl_min((k + 1) * SL_SCAN_CHUNK, ncells), sum = 0;
    for (sl_u32 c = k * SL_SCAN_CHUNK; c < end; c++) sum += count[c];
    csum[k] = sum;
}

/* one work-item: exclusive scan of the chunk sums in place */
static INLINE void k_chunk_scan(uint nchunks, GLOBAL sl_u32 *csum)
{
    sl_u32 run = 0;
    for (sl_u32 k = 0; k < nchunks; k++) {
        sl_u32 v = csum[k];
        csum[k] = run;
        run += v;
    }
}

/* count (in cend) -> cbeg = start, cend = start: cend is then the cursor the scatter advances */
static INLINE void k_cell_start(uint k, uint ncells, GLOBAL const sl_u32 *csum,
                                GLOBAL sl_u32 *cbeg, GLOBAL sl_u32 *cend)
{
    sl_u32 end = sl_min((k + 1) * SL_SCAN_CHUNK, ncells), run = csum[k];
    for (sl_u32 c = k * SL_SCAN_CHUNK; c < end; c++) {
        sl_u32 v = cend[c];
        cbeg[c] = run;
        cend[c] = run;
        run += v;
    }
}

static INLINE void k_cell_scatter(uint i, GLOBAL const sl_u32 *pcell, GLOBAL SL_ATOMIC_U32 *cursor,
                                  GLOBAL sl_u32 *perm)
{
    perm[sl_atomic_inc(&cursor[pcell[i]])] = i;
}

/* insertion sort of one cell's slots by particle id (a few dozen particles per cell) */
static INLINE void k_cell_sort_ids(uint c, GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                   GLOBAL const sl_u32 *id, GLOBAL sl_u32 *perm)
{
    sl_u32 b = cbeg[c], e = cend[c];
    for (sl_u32 j = b + 1; j < e; j++) {
        sl_u32 p = perm[j], idp = id[p], k = j;
        while (k > b && id[perm[k - 1]] > idp) {
            perm[k] = perm[k - 1];
            k--;
        }
        perm[k] = p;
    }
}

/* Loop over the neighbour cells of (cx, cy, cz) in the one canonical order (z, y, x from
 * -cell_reach to cell_reach), particles in sorted order inside each cell. The body (the variadic
 * part) sees one range [jb_, je_) of sorted indices and its image offset sx, sy, sz. The x-cells
 * of a row are adjacent in sorted order, so a row is one range (the same j in the same order as
 * cell by cell); only a row that wraps a periodic x axis goes cell by cell, each cell with its own
 * shift. A periodic axis holds at least 2 cell_reach + 1 cells (src/setup.c), so no cell is
 * visited twice. */
#define SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, ...)                                        \
    for (int dz_ = (CFG(dim) == 3 ? -CFG(cell_reach) : 0);                                         \
         dz_ <= (CFG(dim) == 3 ? CFG(cell_reach) : 0); dz_++) {                                    \
        REAL sz = R(0.0);                                                                         \
        int nz_ = CFG(dim) == 3                                                                   \
            ? sl_stencil_axis(cz, dz_, P->ncell[2], CFG(periodic_z), P->len[2], &sz) : 0;         \
        if (nz_ < 0) continue;                                                                    \
        for (int dy_ = -CFG(cell_reach); dy_ <= CFG(cell_reach); dy_++) {                         \
            REAL sy;                                                                              \
            int ny_ = sl_stencil_axis(cy, dy_, P->ncell[1], CFG(periodic_y), P->len[1], &sy);     \
            if (ny_ < 0) continue;                                                                \
            const int row_ = P->ncell[0] * (ny_ + P->ncell[1] * nz_);                             \
            if (!CFG(periodic_x) ||                                                               \
                (cx >= CFG(cell_reach) && cx + CFG(cell_reach) < P->ncell[0])) {                  \
                const REAL sx = R(0.0);                                                           \
                const sl_u32 jb_ = cbeg[row_ + sl_max(cx - CFG(cell_reach), 0)];                  \
                const sl_u32 je_ = cend[row_ + sl_min(cx + CFG(cell_reach), P->ncell[0] - 1)];    \
                __VA_ARGS__                                                                       \
            } else {                                                                              \
                for (int dx_ = -CFG(cell_reach); dx_ <= CFG(cell_reach); dx_++) {                 \
                    REAL sx;                                                                      \
                    int nx_ = sl_stencil_axis(cx, dx_, P->ncell[0], CFG(periodic_x), P->len[0],   \
                                              &sx);                                               \
                    if (nx_ < 0) continue;                                                        \
                    const sl_u32 jb_ = cbeg[row_ + nx_], je_ = cend[row_ + nx_];                  \
                    __VA_ARGS__                                                                   \
                }                                                                                 \
            }                                                                                     \
        }                                                                                         \
    }

/* whether any fluid particle lies in the stencil cells of (cx, cy, cz): a scan of the kinds
 * alone, which stops at the first fluid row */
static INLINE int sl_fluid_in_stencil(CONST sl_params *P, int cx, int cy, int cz,
                                      GLOBAL const sl_u32 *kind, GLOBAL const sl_u32 *cbeg,
                                      GLOBAL const sl_u32 *cend)
{
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {
        int any = 0;
        (void)sx; (void)sy; (void)sz;
        for (sl_u32 j = jb_; j < je_; j++) any |= kind[j] == (sl_u32)SL_KIND_FLUID;
        if (any) return 1;
    })
    return 0;
}

/* no particle to leave out of SL_FOR_EACH_PAIR (the centre is not a particle) */
#define SL_NO_SELF (~(sl_u32)0)

/* d = centre - image of j, and its square length */
#define SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j)                                              \
    const REAL dx = (xa) - ((x)[j] + sx), dy = (ya) - ((y)[j] + sy);                              \
    const REAL dz = CFG(dim) == 3 ? (za) - ((z)[j] + sz) : R(0.0);                                \
    const REAL r2 = dx * dx + dy * dy + dz * dz

/* ---- the Verlet list (numerics.neighbour_list: verlet, CFG(verlet_list)) ----
 * Built right after a sort (k_vlist_build): the entries of particle i are the particles within
 * 2h + skin of it at that moment, in the canonical order of the cell loop; a wall or body
 * particle keeps its fluid neighbours only (its other pairs add nothing), and an mDBC wall, which
 * takes no pair pass, the fluid particles around its ghost node (mdbc.h). Between builds the
 * particles keep their sorted order and the cells their contents. The host rebuilds as soon as
 * some particle has moved skin / 2 from its position at the build (k_vlist_drift_chunk,
 * src/sim.c), so that every pair within 2h is still in the list and every particle within 2h of
 * a point still lies in the cells of that point's stencil: cells have edge >= (2h + skin) /
 * cell_reach (src/setup.c). A particle may have crossed a periodic boundary since the build, so
 * the image of a neighbour is the nearest one (a periodic axis is longer than 2 (2h + skin)),
 * found where the pair is used. The pairs of a pass are those of the cell loop; their order is
 * the list's, the same on every backend. */
#define SL_VL_AT(P, i, k) ((size_t)(i) * (size_t)(P)->list_stride + (size_t)(k))
/* an mDBC wall lists the fluid around its ghost node, not its own (a macro, so that a compiler
 * does not take the constant operand of '&&' where it is used for a mistake) */
#define SL_VLIST_GHOSTS (CFG(verlet_list) && CFG(walls) == SL_WALLS_MDBC)

/* the shift to add to a neighbour's coordinate for its image nearest the centre; d is centre -
 * neighbour along the axis */
static INLINE REAL sl_image_shift(REAL d, REAL len, int periodic)
{
    if (!periodic) return R(0.0);
    return d > R(0.5) * len ? len : (d < -R(0.5) * len ? -len : R(0.0));
}

/* sx, sy, sz of neighbour j's nearest image */
#define SL_NEAREST_IMAGE(P, xa, ya, za, x, y, z, j)                                              \
    const REAL sx = sl_image_shift((xa) - (x)[j], P->len[0], CFG(periodic_x));                    \
    const REAL sy = sl_image_shift((ya) - (y)[j], P->len[1], CFG(periodic_y));                    \
    const REAL sz = CFG(dim) == 3 ? sl_image_shift((za) - (z)[j], P->len[2], CFG(periodic_z))     \
                                  : R(0.0)

/* the entries of particle self (at most the stride; the host keeps counts within it) */
static INLINE sl_u32 sl_vlist_count(CONST sl_params *P, GLOBAL const sl_u32 *vcount, sl_u32 self)
{
    return sl_min(vcount[self], (sl_u32)P->list_stride);
}

/* every listed neighbour j of particle self within the support, in the list's order; the body
 * sees j, dx, dy, dz, r2 (and sx, sy, sz) */
#define SL_FOR_EACH_LISTED_PAIR(P, self, xa, ya, za, x, y, z, vlist, vcount, ...)               \
    for (sl_u32 k_ = 0, nk_ = sl_vlist_count(P, vcount, self); k_ < nk_; k_++) {                 \
        const sl_u32 j = vlist[SL_VL_AT(P, self, k_)];                                             \
        SL_NEAREST_IMAGE(P, xa, ya, za, x, y, z, j);                                              \
        SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                              \
        if (r2 >= P->support2) continue;                                                          \
        __VA_ARGS__                                                                               \
    }

/* The cell loop of a point that is not a particle (mDBC's ghost nodes) while a Verlet list is
 * kept: the cells are those of the last build, so each candidate takes its nearest image.
 * SL_PAIR_BLOCK > 0: the blocked distance test of SL_FOR_EACH_PAIR below (same pairs, same
 * order). */
#if defined(SL_PAIR_BLOCK) && SL_PAIR_BLOCK > 0
#define SL_FOR_EACH_STALE_PAIR(P, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, ...)              \
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {                                                \
        (void)sx; (void)sy; (void)sz;                                                             \
        for (sl_u32 j0_ = jb_; j0_ < je_; j0_ += SL_PAIR_BLOCK) {                                 \
            const sl_u32 j1_ = je_ - j0_ < SL_PAIR_BLOCK ? je_ : j0_ + SL_PAIR_BLOCK;             \
            sl_u32 hit_[SL_PAIR_BLOCK];                                                           \
            REAL r2_[SL_PAIR_BLOCK];                                                              \
            uint nh_ = 0;                                                                         \
            SL_SIMD                                                                               \
            for (sl_u32 j = j0_; j < j1_; j++) {                                                  \
                SL_NEAREST_IMAGE(P, xa, ya, za, x, y, z, j);                                      \
                SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                      \
                r2_[j - j0_] = r2;                                                                \
            }                                                                                     \
            for (sl_u32 j = j0_; j < j1_; j++) {                                                  \
                hit_[nh_] = j;                                                                    \
                nh_ += (uint)(r2_[j - j0_] < P->support2);                                        \
            }                                                                                     \
            for (uint h_ = 0; h_ < nh_; h_++) {                                                   \
                const sl_u32 j = hit_[h_];                                                        \
                SL_NEAREST_IMAGE(P, xa, ya, za, x, y, z, j);                                      \
                SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                      \
                __VA_ARGS__                                                                       \
            }                                                                                     \
        }                                                                                         \
    })
#else
#define SL_FOR_EACH_STALE_PAIR(P, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, ...)              \
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {                                                \
        (void)sx; (void)sy; (void)sz;                                                             \
        for (sl_u32 j = jb_; j < je_; j++) {                                                      \
            SL_NEAREST_IMAGE(P, xa, ya, za, x, y, z, j);                                          \
            SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                          \
            if (r2 >= P->support2) continue;                                                      \
            __VA_ARGS__                                                                           \
        }                                                                                         \
    })
#endif

/* Every particle j != self within the support of the centre (xa, ya, za) in cell (cx, cy, cz),
 * in the canonical order; the body sees j, dx, dy, dz and r2 (and sx, sy, sz).
 * SL_PAIR_BLOCK > 0 (the C backend, OpenCL on CPUs): the distance test runs first over a block
 * of that many candidates and collects the hits without a branch, then the body runs over the
 * hits. Same pairs in the same order, so the same bytes; but the test loop has no unpredictable
 * branch (on a CPU a wrong guess of r2 < (2h)^2, which holds for a sixth to a third of the
 * candidates, costs more than the test). SL_PAIR_BLOCK == 0 (GPUs, where a per-thread array
 * would live in slow local memory): one loop with the test as a branch. */
#ifndef SL_PAIR_BLOCK
#define SL_PAIR_BLOCK 0
#endif
#if defined(SL_PAIR_SPLIT) && SL_PAIR_BLOCK <= 0
#error "SL_PAIR_SPLIT collects hits in blocks: define SL_PAIR_BLOCK > 0"
#endif
#if SL_PAIR_BLOCK > 0
/* the squared distances of candidates [j0, j1) of one range, in a loop of their own (vectorised) */
#define SL_BLOCK_R2(P, xa, ya, za, x, y, z, j0, j1, r2out)                                        \
    for (sl_u32 j = (j0); j < (j1); j++) {                                                        \
        SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                              \
        r2out[j - (j0)] = r2;                                                                     \
    }
#define SL_FOR_EACH_PAIR(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, ...)             \
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {                                                \
        for (sl_u32 j0_ = jb_; j0_ < je_; j0_ += SL_PAIR_BLOCK) {                                 \
            const sl_u32 j1_ = je_ - j0_ < SL_PAIR_BLOCK ? je_ : j0_ + SL_PAIR_BLOCK;             \
            sl_u32 hit_[SL_PAIR_BLOCK];                                                           \
            REAL r2_[SL_PAIR_BLOCK];                                                              \
            uint nh_ = 0;                                                                         \
            SL_BLOCK_R2(P, xa, ya, za, x, y, z, j0_, j1_, r2_);                                   \
            for (sl_u32 j = j0_; j < j1_; j++) {                                                  \
                hit_[nh_] = j;                                                                    \
                nh_ += (uint)((r2_[j - j0_] < P->support2) & (j != (self)));                      \
            }                                                                                     \
            for (uint h_ = 0; h_ < nh_; h_++) {                                                   \
                const sl_u32 j = hit_[h_];                                                        \
                SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                      \
                __VA_ARGS__                                                                       \
            }                                                                                     \
        }                                                                                         \
    })
/* SL_COLLECT_HITS: the hits of SL_FOR_EACH_PAIR, in its order, gathered into arrays that stay in
 * scope: hit[k] is the sorted index of the k-th hit and (hsx, hsy, hsz)[k] its image shift, for
 * k < nb. A block of candidates that could overflow the buffer (more than SL_HIT_MAX -
 * SL_PAIR_BLOCK hits so far, and candidates left) sets nb = SL_HIT_FULL instead, and the caller
 * takes the pair loop (always above SL_HIT_MAX hits, sometimes above SL_HIT_MAX -
 * SL_PAIR_BLOCK). For a pair loop split in two (fluid.h, SL_PAIR_SPLIT: the C backend): a loop
 * over the hits that only evaluates each pair's terms, which the compiler vectorises, then the
 * sums in the hits' order. The pairs, their order and every operation on them are those of
 * SL_FOR_EACH_PAIR, so the bytes are the same. */
#define SL_HIT_MAX 512
#define SL_HIT_FULL (~(uint)0)
#if SL_PAIR_BLOCK > SL_HIT_MAX
#error "SL_PAIR_BLOCK must not exceed SL_HIT_MAX"
#endif
/* the arrays SL_COLLECT_HITS fills; hit may point elsewhere (a replayed list) */
#define SL_HIT_BUFFERS(hit, hsx, hsy, hsz, nb)                                                    \
    sl_u32 hit##_buf_[SL_HIT_MAX];                                                                \
    const sl_u32 *hit = hit##_buf_;                                                               \
    REAL hsx[SL_HIT_MAX], hsy[SL_HIT_MAX], hsz[SL_HIT_MAX];                                       \
    uint nb = 0
#define SL_COLLECT_HITS(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, hit,  \
                        hsx, hsy, hsz, nb)                                                        \
    SL_HIT_BUFFERS(hit, hsx, hsy, hsz, nb);                                                       \
    if (CFG(verlet_list))                                                                         \
        SL_COLLECT_VLIST_HITS_INTO(P, self, xa, ya, za, x, y, z, vlist, vcount, hit##_buf_, hsx,  \
                                   hsy, hsz, nb)                                                  \
    else                                                                                          \
        SL_COLLECT_HITS_INTO(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, hit##_buf_,    \
                             hsx, hsy, hsz, nb)
/* the hits of SL_FOR_EACH_LISTED_PAIR, in its order (more entries than the buffer holds:
 * SL_HIT_FULL) */
#define SL_COLLECT_VLIST_HITS_INTO(P, self, xa, ya, za, x, y, z, vlist, vcount, buf, hsx, hsy,    \
                                   hsz, nb)                                                       \
    {                                                                                             \
        const sl_u32 nk_ = sl_vlist_count(P, vcount, self);                                       \
        const sl_u32 *lj_ = vlist + SL_VL_AT(P, self, 0);                                          \
        REAL r2_[SL_PAIR_BLOCK], sx_[SL_PAIR_BLOCK], sy_[SL_PAIR_BLOCK], sz_[SL_PAIR_BLOCK];      \
        if (nk_ > SL_HIT_MAX) nb = SL_HIT_FULL;                                                   \
        for (sl_u32 k0_ = 0; k0_ < nk_ && nb != SL_HIT_FULL; k0_ += SL_PAIR_BLOCK) {              \
            const sl_u32 k1_ = nk_ - k0_ < SL_PAIR_BLOCK ? nk_ : k0_ + SL_PAIR_BLOCK;             \
            SL_SIMD                                                                               \
            for (sl_u32 k_ = k0_; k_ < k1_; k_++) {                                               \
                const sl_u32 j = lj_[k_];                                                         \
                SL_NEAREST_IMAGE(P, xa, ya, za, x, y, z, j);                                      \
                SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                      \
                r2_[k_ - k0_] = r2;                                                               \
                sx_[k_ - k0_] = sx;                                                               \
                sy_[k_ - k0_] = sy;                                                               \
                sz_[k_ - k0_] = sz;                                                               \
            }                                                                                     \
            for (sl_u32 k_ = k0_; k_ < k1_; k_++) {                                               \
                buf[nb] = lj_[k_];                                                                \
                hsx[nb] = sx_[k_ - k0_];                                                          \
                hsy[nb] = sy_[k_ - k0_];                                                          \
                hsz[nb] = sz_[k_ - k0_];                                                          \
                nb += (uint)(r2_[k_ - k0_] < P->support2);                                        \
            }                                                                                     \
        }                                                                                         \
    }
#define SL_COLLECT_HITS_INTO(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, buf, hsx, hsy,  \
                             hsz, nb)                                                             \
    {                                                                                             \
        REAL r2_[SL_PAIR_BLOCK];                                                                  \
        SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {                                            \
            for (sl_u32 j0_ = jb_; j0_ < je_ && nb != SL_HIT_FULL; j0_ += SL_PAIR_BLOCK) {        \
                const sl_u32 j1_ = je_ - j0_ < SL_PAIR_BLOCK ? je_ : j0_ + SL_PAIR_BLOCK;         \
                if (nb > SL_HIT_MAX - SL_PAIR_BLOCK) {                                            \
                    nb = SL_HIT_FULL;                                                             \
                    break;                                                                        \
                }                                                                                 \
                SL_BLOCK_R2(P, xa, ya, za, x, y, z, j0_, j1_, r2_);                               \
                for (sl_u32 j = j0_; j < j1_; j++) {                                              \
                    buf[nb] = j;                                                                  \
                    hsx[nb] = sx;                                                                 \
                    hsy[nb] = sy;                                                                 \
                    hsz[nb] = sz;                                                                 \
                    nb += (uint)((r2_[j - j0_] < P->support2) & (j != (self)));                   \
                }                                                                                 \
            }                                                                                     \
        })                                                                                        \
    }
#else
#define SL_FOR_EACH_PAIR(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, ...)             \
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {                                                \
        for (sl_u32 j = jb_; j < je_; j++) {                                                      \
            SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);                                          \
            if (r2 >= P->support2 || j == (self)) continue;                                       \
            __VA_ARGS__                                                                           \
        }                                                                                         \
    })
#endif

/* the list of particle i after a sort: its count may exceed the stride, and then the host grows
 * the stride and builds again (only the first stride entries are written) */
static INLINE void k_vlist_build(uint i, CONST sl_params *P, GLOBAL const REAL *x,
                                 GLOBAL const REAL *y, GLOBAL const REAL *z,
                                 GLOBAL const sl_u32 *kind, GLOBAL const REAL *gox,
                                 GLOBAL const REAL *goy, GLOBAL const REAL *goz,
                                 GLOBAL const sl_u32 *cbeg, GLOBAL const sl_u32 *cend,
                                 GLOBAL sl_u32 *vlist, GLOBAL sl_u32 *vcount, GLOBAL REAL *x0,
                                 GLOBAL REAL *y0, GLOBAL REAL *z0)
{
    const int three = CFG(dim) == 3;
    REAL xa = x[i], ya = y[i], za = three ? z[i] : R(0.0);
    const sl_u32 ka = kind[i], stride = (sl_u32)P->list_stride;
    const int fluid_a = ka == (sl_u32)SL_KIND_FLUID;
    const int body_a = (CFG(bodies) != 0) & (ka >= (sl_u32)SL_KIND_BODY);
    sl_u32 cnt = 0;
    x0[i] = xa;
    y0[i] = ya;
    if (three) z0[i] = za;
    /* an mDBC wall, which never moves, lists the fluid around its ghost node instead */
    if ((CFG(walls) == SL_WALLS_MDBC) & !fluid_a & !body_a)
        sl_ghost_node(P, xa, ya, za, gox[i], goy[i], three ? goz[i] : R(0.0), &xa, &ya, &za);
    const int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    const int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    const int cz = three ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    /* a wall or body particle with no fluid in its stencil lists nothing (most of a tank's) */
    if (!fluid_a && !sl_fluid_in_stencil(P, cx, cy, cz, kind, cbeg, cend)) {
        vcount[i] = 0;
        return;
    }
#if SL_PAIR_BLOCK > 0
    /* the blocked, branch-free distance test of SL_FOR_EACH_PAIR (CPUs), with the same entries */
    REAL r2_[SL_PAIR_BLOCK];
    sl_u32 hit_[SL_PAIR_BLOCK];
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {
        for (sl_u32 j0_ = jb_; j0_ < je_; j0_ += SL_PAIR_BLOCK) {
            const sl_u32 j1_ = je_ - j0_ < SL_PAIR_BLOCK ? je_ : j0_ + SL_PAIR_BLOCK;
            uint nh_ = 0;
            SL_BLOCK_R2(P, xa, ya, za, x, y, z, j0_, j1_, r2_);
            for (sl_u32 j = j0_; j < j1_; j++) {
                hit_[nh_] = j;
                nh_ += (uint)((r2_[j - j0_] < P->list_r2) & (j != i) &
                              (fluid_a | (kind[j] == (sl_u32)SL_KIND_FLUID)));
            }
            for (uint h_ = 0; h_ < nh_; h_++, cnt++)
                if (cnt < stride) vlist[SL_VL_AT(P, i, cnt)] = hit_[h_];
        }
    })
#else
    SL_FOR_EACH_RANGE(P, cx, cy, cz, cbeg, cend, {
        for (sl_u32 j = jb_; j < je_; j++) {
            SL_PAIR_DISTANCE(P, xa, ya, za, x, y, z, j);
            if (r2 >= P->list_r2 || j == i) continue;
            if (!fluid_a && kind[j] != (sl_u32)SL_KIND_FLUID) continue;
            if (cnt < stride) vlist[SL_VL_AT(P, i, cnt)] = j;
            cnt++;
        }
    })
#endif
    vcount[i] = cnt;
}

/* the largest squared displacement of chunk c's particles since the list was built (nearest
 * image on periodic axes); NaN if any is NaN, so a broken state forces a rebuild */
static INLINE void k_vlist_drift_chunk(uint c, CONST sl_params *P, uint n, uint chunk,
                                       GLOBAL const REAL *x, GLOBAL const REAL *y,
                                       GLOBAL const REAL *z, GLOBAL const REAL *x0,
                                       GLOBAL const REAL *y0, GLOBAL const REAL *z0,
                                       GLOBAL REAL *out)
{
    const int three = CFG(dim) == 3;
    uint b = c * chunk, e = sl_min(n, b + chunk);
    REAL m = R(0.0);
    for (uint j = b; j < e; j++) {
        REAL dx = x[j] - x0[j], dy = y[j] - y0[j], dz = three ? z[j] - z0[j] : R(0.0);
        dx -= sl_image_shift(dx, P->len[0], CFG(periodic_x));
        dy -= sl_image_shift(dy, P->len[1], CFG(periodic_y));
        if (three) dz -= sl_image_shift(dz, P->len[2], CFG(periodic_z));
        const REAL d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > m || d2 != d2) m = d2;
        if (m != m) break;
    }
    out[c] = m;
}

/* the pairs of particle self: from its Verlet list when one is kept, else the cell loop */
#define SL_FOR_EACH_NEIGHBOUR(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist,       \
                              vcount, ...)                                                        \
    if (CFG(verlet_list)) {                                                                       \
        SL_FOR_EACH_LISTED_PAIR(P, self, xa, ya, za, x, y, z, vlist, vcount, __VA_ARGS__)         \
    } else {                                                                                      \
        SL_FOR_EACH_PAIR(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, __VA_ARGS__)       \
    }

/* The stored neighbour list (SL_NEIGHBOUR_LIST: the C backend). One pass records the hits of
 * each particle's SL_FOR_EACH_PAIR, in their canonical order, with the periodic image of each;
 * a later pass at the same positions replays them: the same pairs in the same order, so the same
 * bytes, without the distance test over the candidates. In sluice the strain-rate pass records
 * (SL_COLLECT_RECORDED_HITS) and the force pass replays (SL_COLLECT_LISTED_HITS), both in the
 * split form of SL_PAIR_SPLIT (rheology.h, fluid.h). A particle with more hits than the stride
 * or than the hit buffer holds (SL_HIT_FULL), or not recorded, has count SL_NL_NONE and takes the
 * cell loop. Elsewhere (OpenCL, CUDA) the kernels take no list. */
#if defined(SL_NEIGHBOUR_LIST) && !defined(SL_PAIR_SPLIT)
#error "SL_NEIGHBOUR_LIST is recorded and replayed by the split pair loops: define SL_PAIR_SPLIT"
#endif
#ifdef SL_NEIGHBOUR_LIST
enum { SL_NL_RECORD = 1, SL_NL_REPLAY = 2 };
#define SL_NL_NONE (~(sl_u32)0)
typedef struct sl_nlist {
    sl_u32 *j;            /* stride entries per particle: the sorted index of each hit */
    unsigned char *img;   /* its image, 3^3 codes (sl_nl_code); NULL without periodic axes */
    sl_u32 *count;        /* hits per particle, or SL_NL_NONE */
    sl_u32 stride;
    int mode;             /* SL_NL_RECORD or SL_NL_REPLAY */
} sl_nlist;
#define SL_NL_PARAM , const sl_nlist *nl_
#define SL_NL_ARG(nl) , (nl)
/* a particle a recording pass skips is not in the list */
#define SL_NL_SKIP(self) do { if (nl_ && nl_->mode == SL_NL_RECORD) nl_->count[self] = SL_NL_NONE; } while (0)

/* image shift per axis -len, 0, +len as 0, 1, 2 */
static INLINE int sl_nl_digit(REAL s) { return s == R(0.0) ? 1 : (s < R(0.0) ? 0 : 2); }
static INLINE REAL sl_nl_shift(int digit, REAL len)
{
    return digit == 1 ? R(0.0) : (digit == 0 ? -len : len);
}
#define sl_nl_code(sx, sy, sz) \
    (unsigned char)(sl_nl_digit(sx) + 3 * sl_nl_digit(sy) + 9 * sl_nl_digit(sz))

/* SL_COLLECT_HITS from a replayed list where there is one (the force pass); a recorded count fits
 * the hit buffer, since SL_COLLECT_RECORDED_HITS records only what the buffer held */
#define SL_COLLECT_LISTED_HITS(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist,      \
                               vcount, hit, hsx, hsy, hsz, nb)                                    \
    SL_HIT_BUFFERS(hit, hsx, hsy, hsz, nb);                                                       \
    if (CFG(verlet_list)) {                                                                       \
        SL_COLLECT_VLIST_HITS_INTO(P, self, xa, ya, za, x, y, z, vlist, vcount, hit##_buf_, hsx,  \
                                   hsy, hsz, nb)                                                  \
    } else if (nl_ && nl_->mode == SL_NL_REPLAY && nl_->count[self] != SL_NL_NONE) {             \
        const unsigned char *li_ = nl_->img ? nl_->img + (size_t)(self) * nl_->stride : 0;        \
        hit = nl_->j + (size_t)(self) * nl_->stride;                                              \
        nb = nl_->count[self];                                                                    \
        for (uint k_ = 0; k_ < nb; k_++) {                                                        \
            const int c_ = li_ ? li_[k_] : 13;                                                    \
            hsx[k_] = sl_nl_shift(c_ % 3, P->len[0]);                                             \
            hsy[k_] = sl_nl_shift(c_ / 3 % 3, P->len[1]);                                         \
            hsz[k_] = sl_nl_shift(c_ / 9, P->len[2]);                                             \
        }                                                                                         \
    } else                                                                                        \
        SL_COLLECT_HITS_INTO(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, hit##_buf_,    \
                             hsx, hsy, hsz, nb)

/* SL_COLLECT_HITS, and a recording pass records them (the strain-rate pass of the C backend) */
#define SL_COLLECT_RECORDED_HITS(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist,    \
                                 vcount, hit, hsx, hsy, hsz, nb)                                  \
    SL_COLLECT_HITS(P, self, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, hit, hsx, \
                    hsy, hsz, nb);                                                                \
    if (nl_ && nl_->mode == SL_NL_RECORD) {                                                       \
        if (nb != SL_HIT_FULL && nb <= nl_->stride) {                                             \
            sl_u32 *lj_ = nl_->j + (size_t)(self) * nl_->stride;                                  \
            unsigned char *li_ = nl_->img ? nl_->img + (size_t)(self) * nl_->stride : 0;          \
            for (uint k_ = 0; k_ < nb; k_++) {                                                    \
                lj_[k_] = hit[k_];                                                                \
                if (li_) li_[k_] = sl_nl_code(hsx[k_], hsy[k_], hsz[k_]);                         \
            }                                                                                     \
            nl_->count[self] = nb;                                                                \
        } else {                                                                                  \
            nl_->count[self] = SL_NL_NONE;                                                        \
        }                                                                                         \
    }
#else
#define SL_NL_PARAM
#define SL_NL_ARG(nl)
#define SL_NL_SKIP(self) do { } while (0)
#define SL_COLLECT_LISTED_HITS SL_COLLECT_HITS
#define SL_COLLECT_RECORDED_HITS SL_COLLECT_HITS
#endif

/* neighbour statistics of particle i: how many j != i lie within the support, and two id
 * checksums (for the brute-force test and for interactions/s in the bench). With a Verlet list,
 * the pairs the force pass takes: a wall or body particle has its fluid neighbours only, and an
 * mDBC wall, whose list is its ghost node's, none. */
static INLINE void k_count_neighbours(uint i, CONST sl_params *P, GLOBAL const REAL *x,
                                      GLOBAL const REAL *y, GLOBAL const REAL *z,
                                      GLOBAL const sl_u32 *id, GLOBAL const sl_u32 *kind,
                                      GLOBAL const sl_u32 *cbeg,
                                      GLOBAL const sl_u32 *cend, GLOBAL const sl_u32 *vlist,
                                      GLOBAL const sl_u32 *vcount, GLOBAL sl_u32 *count,
                                      GLOBAL sl_u32 *idsum, GLOBAL sl_u32 *idsq)
{
    REAL xa = x[i], ya = y[i], za = CFG(dim) == 3 ? z[i] : R(0.0);
    int cx = sl_cell_coord(xa, P->lo[0], P->inv_cell[0], P->ncell[0]);
    int cy = sl_cell_coord(ya, P->lo[1], P->inv_cell[1], P->ncell[1]);
    int cz = CFG(dim) == 3 ? sl_cell_coord(za, P->lo[2], P->inv_cell[2], P->ncell[2]) : 0;
    sl_u32 cnt = 0, s1 = 0, s2 = 0;
    if (SL_VLIST_GHOSTS && kind[i] == (sl_u32)SL_KIND_BOUNDARY) {
        count[i] = idsum[i] = idsq[i] = 0;
        return;
    }
    SL_FOR_EACH_NEIGHBOUR(P, i, xa, ya, za, cx, cy, cz, x, y, z, cbeg, cend, vlist, vcount, {
        (void)r2;
        cnt++;
        s1 += id[j];
        s2 += id[j] * id[j];
    })
    count[i] = cnt;
    idsum[i] = s1;
    idsq[i] = s2;
}

#endif
