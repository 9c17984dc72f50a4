#include "experiments/support/process_memory.h"

#if __has_include(<features.h>)
#include <features.h>  // defines __GLIBC__ whatever the C++ library
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#endif

namespace ism::experiments {

// Why: a command builds and drops large arrays (overlay nodes, cell lists, text
// buffers) many times. By default glibc hands blocks above its mmap threshold out as
// fresh mappings and unmaps them on free, and trims the heap's top, so every new
// array faults its pages in again, 4 KiB at a time: on this project's VMs page faults
// were a sixth of `ism overlay`'s time (perf), and more than half of an in-process
// overlay's when no earlier work had grown the heap, so a benchmark's numbers
// depended on what ran before it. Blocks up to the largest threshold glibc allows now
// come from the heap and stay there when freed, and most of the heap's first 256 MiB
// is advised for huge pages (a no-op where the kernel's transparent huge pages are
// off). Memory returns to the system at exit: a command's peak is its footprint
// anyway. Results do not depend on any of this. Under strict overcommit
// (vm.overcommit_memory = 2) the heap is not grown ahead: there it would be charged
// to the process at once.
void configure_process_memory() {
#if defined(__GLIBC__)
  constexpr int mmap_threshold = 32 << 20;  // glibc's maximum on 64-bit (HEAP_MAX_SIZE / 2)
  if (mallopt(M_MMAP_THRESHOLD, mmap_threshold) != 1) return;  // not glibc's malloc (a sanitizer's)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  int overcommit = 0;
  std::ifstream("/proc/sys/vm/overcommit_memory") >> overcommit;
  if (overcommit == 2) return;
  mallopt(M_TOP_PAD, 16 << 20);
  // Grow the heap once by a few blocks under the threshold, mark them for huge pages,
  // and free them: they coalesce into the heap's top, untrimmed, and are handed out
  // again from there. Virtual space only; nothing is touched here. Each block is
  // advised on its own (its whole 2 MiB pages), so a block that came from elsewhere
  // advises nothing else.
  constexpr std::size_t block = std::size_t(16) << 20, blocks = 16;
  constexpr std::uintptr_t huge_page = std::uintptr_t(2) << 20;
  std::array<void*, blocks> held{};
  for (void*& p : held) {
    p = std::malloc(block);
    if (!p) continue;
    const std::uintptr_t begin = (std::uintptr_t(p) + huge_page - 1) & ~(huge_page - 1);
    const std::uintptr_t end = (std::uintptr_t(p) + block) & ~(huge_page - 1);
    if (begin < end) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
  for (void* p : held) std::free(p);
#endif
}

}  // namespace ism::experiments
