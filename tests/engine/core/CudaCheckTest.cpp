#include <gtest/gtest.h>

#include "hf/Config.h"

#if HF_HAVE_CUDA
#include "hf/core/CudaCheck.h"

namespace hf {
namespace {

// The error text needs no GPU: CUDA names its error codes without a device.
TEST(CudaCheck, ThrowsHfErrorWithFileLineExpressionAndCudaText) {
  try {
    HF_CUDA_CHECK(cudaErrorInvalidValue);
    FAIL() << "HF_CUDA_CHECK did not throw";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cudaErrorInvalidValue"), std::string::npos) << message;
    EXPECT_NE(message.find("invalid argument"), std::string::npos) << message;
    EXPECT_NE(message.find("CudaCheckTest.cpp:"), std::string::npos) << message;
    EXPECT_NE(message.find("`cudaErrorInvalidValue`"), std::string::npos) << message;
  }
}

TEST(CudaCheck, SuccessDoesNothing) { EXPECT_NO_THROW(HF_CUDA_CHECK(cudaSuccess)); }

}  // namespace
}  // namespace hf
#endif
