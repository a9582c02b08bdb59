// lanes4.hpp: four lanes of doubles for the kernels marked ERYTHRO_ISA_CLONES (GCC/Clang vector
// extensions: one AVX2 register, or two SSE2 ones). Lane-wise IEEE operations, so the SSE2 and
// AVX2 clones give the same bits. For .cpp files only: the helpers are inlined into each clone
// (always_inline), so no vector value crosses a call and the compilers' note that such a call's
// ABI differs without AVX (-Wpsabi; g++ gives it at the end of the file, clang at each use) does
// not apply; it is silenced for the rest of the including file.
#pragma once

#include <cstring>

#include "isa_clones.hpp"

#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#define ERYTHRO_INLINE [[gnu::always_inline]] inline

namespace erythro::detail {

using D4 = double __attribute__((vector_size(32)));

ERYTHRO_INLINE D4 load(const double* p) {
  D4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
ERYTHRO_INLINE void store(double* p, D4 v) { std::memcpy(p, &v, sizeof v); }
ERYTHRO_INLINE D4 splat(double a) { return D4{a, a, a, a}; }

}  // namespace erythro::detail
