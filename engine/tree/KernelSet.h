#pragma once
// The tree's per-body kernels are compiled twice: for the baseline the build's
// flags give (SSE2 on x86-64), and, with GCC on x86-64, for AVX2 with FMA (the
// kernels' source is included a second time under `#pragma GCC target`). A tree
// runs the wider set when the processor has it, so a portable build uses the
// wider code on the machines that can (runtime dispatch, as glibc's libm does)
// and the same binary still runs everywhere else. The two sets differ only in
// rounding: FMA rounds a*b + c once, not twice.
// SINEW_HAVE_AVX2_KERNELS is for the library's own sources; what a program can
// run is what isKernelSetAvailable says (the library's answer, not the
// includer's compiler's).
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

/// True when this build of the library has `set` and this processor can run it.
bool isKernelSetAvailable(KernelSet set);

/// The widest set this processor runs.
KernelSet bestKernelSet();

}  // namespace sinew
