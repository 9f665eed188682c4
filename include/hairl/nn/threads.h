// The compute threads of this process: LibTorch's intra-op pool and
// OpenBLAS's own, which LibTorch's setting does not reach.
#pragma once

namespace hairl {

// Unset (no OPENBLAS_NUM_THREADS), OpenBLAS starts a thread per core whose
// busy wait (sched_yield) took half the CPU: two runs side by side on the 2
// cores ran at half speed (2.6 against 1.5 s per H-AIRL iteration).
// Batch-1 inference gains nothing from more than one thread.
void set_compute_threads(int threads);

}  // namespace hairl
