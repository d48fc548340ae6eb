/* staging.h: host-side helpers shared by the device backends (OpenCL, CUDA): which host array
 * each working-precision field is loaded from and read back into, precision conversion of a
 * staging buffer, and the chunk-ordered combination of the health check. Keeping these in one
 * place is what makes every backend read and write the same particle state. */
#ifndef SL_STAGING_H
#define SL_STAGING_H
#include <stddef.h>
#include <stdint.h>
#include "sluice/backend.h"

#define SL_STAGE_OUT_COUNT 11

/* src[f] for the sorted fields f < SL_F_SORTED_COUNT: the host array upload reads, or NULL
 * for the fields a run starts at zero (the saved state) */
void sl_stage_upload_sources(const sl_particles *pt, const double *src[SL_F_SORTED_COUNT]);
/* the SL_STAGE_OUT_COUNT host arrays download fills, and the field each one comes from */
void sl_stage_download_targets(sl_particles *pt, double *dst[SL_STAGE_OUT_COUNT],
                               sl_field from[SL_STAGE_OUT_COUNT]);
/* double <-> working precision (rs = 4 or 8 bytes) */
void sl_stage_to_real(void *dst, const double *src, size_t n, size_t rs);
void sl_stage_from_real(double *dst, const void *src, size_t n, size_t rs);
/* upload and download of a device backend written once, through its write_field/read_field
 * and ufield ops (so a backend only moves raw arrays) */
int sl_stage_upload(sl_backend *b, const sl_particles *pt, char *err, size_t errlen);
int sl_stage_download(sl_backend *b, sl_particles *pt, char *err, size_t errlen);
/* health from the per-chunk results of k_health_chunk, in chunk order */
void sl_stage_health(sl_health *h, const int32_t *first, const int32_t *code,
                     const double *maxdev, size_t nchunks);

#endif
