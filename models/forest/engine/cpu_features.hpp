#pragma once
// What the running CPU offers to the forest's vector kernels (they are compiled for AVX-512 with
// target attributes and chosen at run time; every kernel has a portable fallback).
namespace hf::forest {

// True on an x86-64 CPU with AVX-512F (checked once); false elsewhere.
bool cpu_has_avx512f();

}  // namespace hf::forest
