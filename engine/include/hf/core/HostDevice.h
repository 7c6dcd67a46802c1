#pragma once
// HF_HD marks the small pure functions that both backends compile: nvcc sees
// __host__ __device__, the host compiler sees nothing.

#if defined(__CUDACC__)
#define HF_HD __host__ __device__
#define HF_HD_INLINE __host__ __device__ __forceinline__
#else
#define HF_HD
#define HF_HD_INLINE inline
#endif
