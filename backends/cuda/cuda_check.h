/* cuda_check.h: error reporting shared by the CUDA backend's translation units. Every CUDA call
 * goes through SL_CU, which names the call, what it was for and the error; kernel launches
 * are checked by the launch macro of cuda_backend.cu. Host C++ only. */
#ifndef SL_CUDA_CHECK_H
#define SL_CUDA_CHECK_H
#include <stdio.h>
#include <cuda_runtime.h>

static inline int sl_cufail(char *err, size_t len, cudaError_t e, const char *call,
                            const char *what)
{
    snprintf(err, len, "CUDA: %s failed for %s: %s (%s)", call, what, cudaGetErrorName(e),
             cudaGetErrorString(e));
    return -1;
}

#define SL_CU(call, what) do { cudaError_t e_ = (call); if (e_ != cudaSuccess) \
    return sl_cufail(err, errlen, e_, #call, what); } while (0)

#endif
