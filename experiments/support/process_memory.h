// How the project's programs (`ism`, the experiment runners, the benchmarks) ask the
// C library for memory. Not part of the libraries: a program that links them keeps its
// own allocator settings.
#pragma once

#include <cstddef>

namespace ism::experiments {

// Keeps freed memory in the heap and backs most of the heap's first 256 MiB with
// transparent huge pages where the kernel offers them on request (process_memory.cpp
// says why).
// Call once, first thing in main; does nothing off glibc.
void configure_process_memory();

}  // namespace ism::experiments
