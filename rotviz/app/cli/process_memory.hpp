// SPDX-License-Identifier: MIT
#pragma once
/// How the process's malloc serves a renderer: call once, first thing in main(), before any
/// thread starts.
///
/// llvmpipe keeps its framebuffers (tens of MB at 1280×720 with 4× MSAA) in ordinary malloc
/// memory, and the PNG encoder needs a few MB per frame. On these virtual machines a 4 KiB page
/// fault costs more than the pixels written into the page, so:
///  - blocks up to 32 MiB come from the heap (glibc would mmap anything above 128 KiB and unmap
///    it on free) and the heap is never trimmed: an animation's frames reuse the last frame's
///    pages instead of faulting fresh ones in;
///  - one arena for every thread, so the PNG writer thread's buffers come from that heap too;
///  - the heap is reserved in one large step and marked MADV_HUGEPAGE (the machines' transparent
///    huge pages are "madvise"), so the first touch of a framebuffer faults 2 MiB at a time.
///    Untouched reserve costs address space only.
/// It replaces re-executing rotviz with GLIBC_TUNABLES (glibc.malloc.hugetlb=1 and the two
/// thresholds), which did the same but paid for loading Mesa and LLVM twice (~0.1 s a process).
/// Failures are ignored: they cost speed, never correctness.
namespace rotviz::app {

void tune_process_memory();

}  // namespace rotviz::app
