#include "hairl/nn/threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

namespace hairl {

void set_compute_threads(int threads) {
  torch::set_num_threads(threads);
  // Looked up at run time: the BLAS behind LibTorch is a Debian alternative
  // and need not be OpenBLAS.
  using SetThreads = void (*)(int);
  if (auto set_blas_threads = reinterpret_cast<SetThreads>(
          dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
    set_blas_threads(threads);
  }
}

}  // namespace hairl
