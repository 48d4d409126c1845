#include "engine/tree/KernelSet.h"

namespace sinew {

bool isKernelSetAvailable(KernelSet set) {
  if (set == KernelSet::Baseline) return true;
#if SINEW_HAVE_AVX2_KERNELS
  __builtin_cpu_init();  // idempotent; needed when called before static constructors ran
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

KernelSet bestKernelSet() {
  return isKernelSetAvailable(KernelSet::Avx2Fma) ? KernelSet::Avx2Fma : KernelSet::Baseline;
}

}  // namespace sinew
