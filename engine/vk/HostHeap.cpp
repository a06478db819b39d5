#include "vk/HostHeap.hpp"

#include <malloc.h>

namespace ptvk::vk {

void keep_freed_heap_for_cpu_device() {
#if defined(__GLIBC__)
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(kKeptFreeBytes));
    mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapBytes));
#endif
}

}  // namespace ptvk::vk
