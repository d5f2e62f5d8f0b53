"""What the Numba kernels stand on: LLVM intrinsics, thread counts, memory, the kernel cache."""
