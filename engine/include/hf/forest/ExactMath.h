#pragma once
// Correctly rounded float and double operations that the compiler may not fuse into
// FMAs. nvcc contracts a*b+c into one fused instruction by default, the host compiler
// does not; the forest's scores, colour conversion and offsets go through these so
// that the CPU and CUDA backends produce bit-identical numbers (and identical trees).

#include "hf/core/HostDevice.h"

namespace hf::forest::exact {

#if defined(__CUDA_ARCH__)
HF_HD_INLINE float add(float a, float b) { return __fadd_rn(a, b); }
HF_HD_INLINE float sub(float a, float b) { return __fsub_rn(a, b); }
HF_HD_INLINE float mul(float a, float b) { return __fmul_rn(a, b); }
HF_HD_INLINE float div(float a, float b) { return __fdiv_rn(a, b); }
HF_HD_INLINE double add(double a, double b) { return __dadd_rn(a, b); }
HF_HD_INLINE double sub(double a, double b) { return __dsub_rn(a, b); }
HF_HD_INLINE double mul(double a, double b) { return __dmul_rn(a, b); }
HF_HD_INLINE double div(double a, double b) { return __ddiv_rn(a, b); }
#else
HF_HD_INLINE float add(float a, float b) { return a + b; }
HF_HD_INLINE float sub(float a, float b) { return a - b; }
HF_HD_INLINE float mul(float a, float b) { return a * b; }
HF_HD_INLINE float div(float a, float b) { return a / b; }
HF_HD_INLINE double add(double a, double b) { return a + b; }
HF_HD_INLINE double sub(double a, double b) { return a - b; }
HF_HD_INLINE double mul(double a, double b) { return a * b; }
HF_HD_INLINE double div(double a, double b) { return a / b; }
#endif

}  // namespace hf::forest::exact
