#pragma once
/// The process's heap on transparent huge pages, for the renderer's large buffers (internal).

namespace hexaglide::render::detail {

/// Asks, once per process, that malloc's main heap be backed by transparent huge pages and keep
/// what is freed: the buffers of a picture (the multisampled colour and depth, 12.6 MB each at
/// 1024 x 768 with 4 samples, the kept backdrop, pictures, meshes, Mesa's vertex copies) then
/// cost a page fault per 2 MB instead of per 4 KB, and a video's frames reuse the same memory.
/// Measured on the 2-core VM of docs/benchmarks.md: `video --frames 120` 40,217 -> 4,418 page
/// faults, 1.9 -> 1.6 s; `ball --time 4` 3.6 -> 2.9 s.
///
/// glibc does this by itself only when started with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, so
/// it is done here, before Mesa allocates: the mmap threshold raised to glibc's largest (32 MB)
/// so that those buffers come from the heap, freed memory kept (no trimming), the heap grown
/// once by a pad of 256 MB of address space (pages are only touched as used) and that range
/// marked MADV_HUGEPAGE. Where the allocator is not glibc's heap (a sanitizer's, say) nothing
/// is marked. Never fails: a refusal leaves ordinary pages.
void use_huge_page_heap();

}  // namespace hexaglide::render::detail
