# sinew_warnings(<target>): Sinew's warning policy, for Sinew's own targets only
# (never for imported or third-party ones). PRIVATE, so it never leaks into
# projects that link Sinew.
#
# -Werror is dropped in SINEW_SANITIZE builds: sanitizer instrumentation makes
# GCC report false positives (-Warray-bounds, -Wmaybe-uninitialized, even inside
# Simbody's and Eigen's headers), and GCC's manual advises against combining
# -Werror with sanitizers. The regular build (scripts/test.sh, CI phase 1) is
# the one that keeps the code warning-free.
#
# With SINEW_NATIVE, GCC 12 reports false positives inside Eigen's wide code:
# -Warray-bounds in its AVX packet loads on Vec3s (model/ForceElements.cpp; GCC
# bug 106247, Eigen issue 2506) and, on AVX-512 machines, -Wmaybe-uninitialized
# in avx512fintrin.h under Eigen's matrix product. There they stay warnings and
# do not fail the build.
#
# -Wno-psabi: GCC and Clang note that a function passing a 32-byte vector
# (engine/spatial/Lanes.h) has another ABI in SSE2 code than in AVX code. The
# helpers that pass them are always inlined, so no such call exists.
function(sinew_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-psabi)
  if(SINEW_WERROR AND NOT SINEW_SANITIZE)
    target_compile_options(${target} PRIVATE -Werror)
    if(SINEW_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-error=array-bounds
                                               -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()
