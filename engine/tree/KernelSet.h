#pragma once
// The tree's per-body kernels are compiled twice: for the baseline the build's
// flags give (SSE2 on x86-64), and, with GCC on x86-64, for AVX2 with FMA (the
// kernels' source is included a second time under `#pragma GCC target`). A tree
// runs the wider set when the processor has it, so a portable build uses the
// wider code on the machines that can (runtime dispatch, as glibc's libm does)
// and the same binary still runs everywhere else. The two sets differ only in
// rounding: FMA rounds a*b + c once, not twice.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SINEW_HAVE_AVX2_KERNELS 1
#else
#define SINEW_HAVE_AVX2_KERNELS 0
#endif

namespace sinew {

enum class KernelSet {
  Baseline,  ///< what the build's compiler flags target
  Avx2Fma,   ///< x86-64 with AVX2 and FMA (Haswell, Zen and later)
};

/// True when this build has `set` and this processor can run it.
inline bool isKernelSetAvailable(KernelSet set) {
  if (set == KernelSet::Baseline) return true;
#if SINEW_HAVE_AVX2_KERNELS
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

/// The widest set this processor runs.
inline KernelSet bestKernelSet() {
  return isKernelSetAvailable(KernelSet::Avx2Fma) ? KernelSet::Avx2Fma : KernelSet::Baseline;
}

}  // namespace sinew
