/* model.h: the written-down cost model of each stage, per particle and per call, from which the
 * bench turns timings into bytes/s and FLOP/s.
 * Bytes are the compulsory DRAM traffic: every array a stage reads or writes, moved once (the
 * neighbour data a pair loop re-reads are taken to come from cache, which the sorted order makes
 * true for all but the cell-row edges), plus the cell tables. A kernel that reached this traffic
 * at the copy bandwidth would sit on the roofline. FLOPs count + - * / sqrt and comparisons of
 * reals as one each, per pair candidate (distance test) and per neighbour inside the support,
 * from the kernel bodies in kernels/ for the switches of the model. */
#ifndef SL_BENCH_MODEL_H
#define SL_BENCH_MODEL_H
#include "sluice/model.h"

typedef struct sl_stage_cost {
    double bytes;   /* per particle and call */
    double flops;   /* per particle and call */
} sl_stage_cost;

typedef struct sl_step_cost {
    sl_stage_cost sort, interaction, integration, step;
    sl_stage_cost search;   /* the neighbour search alone: the candidate scan and the hits */
    sl_stage_cost bodies;   /* body sums and placement, per particle of the scene */
    double candidates;   /* pair candidates per particle (the cell stencil's particles, or a
                          * Verlet list's entries) */
    int passes;          /* interaction passes per step (1 Verlet, 2 symplectic) */
} sl_step_cost;

/* neighbours: mean neighbours per particle inside the support (measured) */
void sl_bench_cost(const sl_model *m, int verlet, double neighbours, sl_step_cost *out);

#endif
