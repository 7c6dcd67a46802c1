#include "ParallelForAgreementImpl.h"

namespace hf::test {

void agreementWorkloadCuda(std::int64_t n, std::uint32_t* visits, float* values) {
  agreementWorkload<Backend::Cuda>(n, visits, values);
}

}  // namespace hf::test
