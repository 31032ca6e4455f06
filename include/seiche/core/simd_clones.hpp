#pragma once
/// \file
/// \brief SEICHE_SIMD_CLONES marks a loop function to be compiled three times, for x86-64 with
/// AVX-512F, with AVX2 and for the baseline, the loader picking the clone the CPU supports (GCC
/// target_clones: function multiversioning). The executor's block loops (src/exec) and the batch
/// kernels (include/seiche/particles/kernel_definition.hpp) then run 8 (or 4) lanes per instruction where the CPU
/// has them while the binary still runs everywhere (architecture.md: -march only as an opt-in).
/// Every clone computes every lane with the same IEEE operations, so the results are bitwise the
/// same on any clone. AVX2 has no FMA; AVX-512F has, and GCC would contract a * b + c into one
/// rounding. A marked function must therefore either compute ONE floating-point operation per loop
/// (stored to a register, which nothing contracts across; arithmetic.cpp, which calls functions of
/// several operations out of line, compiled for the baseline: see its asinh), or live in a file
/// compiled with -ffp-contract=off (pair_stage.cpp, the kernel files). Check with
/// `objdump -d libseiche_exec.a libseiche_particles.a | grep vfmadd` (expected: nothing).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define SEICHE_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SEICHE_SIMD_CLONES
#endif
