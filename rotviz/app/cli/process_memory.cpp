// SPDX-License-Identifier: MIT
#include "rotviz/app/cli/process_memory.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace rotviz::app {

void tune_process_memory() {
  constexpr int kMiB = 1 << 20;
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  mallopt(M_MMAP_THRESHOLD, 32 * kMiB);  // glibc's largest
  mallopt(M_TRIM_THRESHOLD, 1024 * kMiB);
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_TOP_PAD, 256 * kMiB);  // the next heap growth reserves 256 MiB beyond the request
  // Grow the heap now (a request larger than any free chunk of the young heap), then advise the
  // whole heap, reserve included; freeing the block keeps it in the heap (trim threshold).
  void* volatile grow = std::malloc(4 * kMiB);  // volatile: the compiler may not drop the pair
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const auto size = static_cast<std::uintptr_t>(mallinfo2().arena);  // bytes the heap spans
  const std::uintptr_t start = (top - size + kHugePage - 1) & ~(kHugePage - 1);
  if (size != 0 && start < top) madvise(reinterpret_cast<void*>(start), top - start, MADV_HUGEPAGE);
  std::free(grow);
}

}  // namespace rotviz::app
