#pragma once
// How a pass picks its kernel set (engine/tree/KernelSet.h). A .cpp with
// per-body kernels includes their .inc once in a namespace `baseline` and once,
// under `#pragma GCC target("avx2,fma")`, in a namespace `avx2`, each declaring
// a tag type `Isa` that the kernels take first; without the AVX2 build it
// aliases `namespace avx2 = baseline;`. Then
//   using Kernels = KernelDispatch<baseline::Isa, avx2::Isa>;
//   Kernels::run(kernelSet_, [&](auto isa) { ... kernel(isa, ...) ... });
// calls the lambda with the tag of the set, and the kernels are found by
// argument-dependent lookup.
#include "engine/tree/KernelSet.h"

namespace sinew {

template <class BaselineIsa, class Avx2Isa>
struct KernelDispatch {
  template <class F>
  static void run(KernelSet set, F&& pass) {
    if (set == KernelSet::Avx2Fma) return pass(Avx2Isa{});
    pass(BaselineIsa{});
  }
};

}  // namespace sinew
