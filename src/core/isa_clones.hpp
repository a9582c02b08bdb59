// isa_clones.hpp: ERYTHRO_ISA_CLONES marks a function that g++ on x86-64 compiles twice, for
// the baseline ISA (SSE2: two doubles a vector) and for AVX2 (four), the loader picking the one
// the CPU runs (an ifunc). Without FMA contraction (-ffp-contract=off, CMakeLists.txt) and with
// the same order of operations in both, the two give the same bits. Elsewhere: one compilation.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ERYTHRO_ISA_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define ERYTHRO_ISA_CLONES
#endif
