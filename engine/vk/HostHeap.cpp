#include "vk/HostHeap.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ptvk::vk {

void keep_freed_heap_for_cpu_device() {
#if defined(__GLIBC__)
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(kKeptFreeBytes));
    mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapBytes));
#endif
}

}  // namespace ptvk::vk
