// The compute threads of this process: LibTorch's intra-op pool and
// OpenBLAS's own, which LibTorch's setting does not reach.
#pragma once

namespace hairl {

// Unset (no OPENBLAS_NUM_THREADS), OpenBLAS starts a thread per core whose
// busy wait (sched_yield) took half the CPU: two runs side by side on the 2
// cores ran at half speed (2.6 against 1.5 s per H-AIRL iteration).
// Batch-1 inference gains nothing from more than one thread.
//
// Training runs keep LibTorch and OpenBLAS at one thread whatever their
// `threads` setting, which runs whole computations side by side instead
// (the rollout slices in Collector, PPO's two levels, the posterior beside
// PPO), each in its serial order: threaded
// reductions change the last bits of the updates (measured on a 4-iteration
// H-AIRL run, 2 threads against 1: a loss 4e-7 apart after the first
// update, an evaluation return 2e-8 apart after four), so a seed would no
// longer fix the run; and at these network sizes a second thread made an
// iteration slower (bench/results/hairl_speed.txt).
void set_compute_threads(int threads);

}  // namespace hairl
