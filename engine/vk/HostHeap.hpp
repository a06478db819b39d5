// HostHeap: the C heap's settings for a device whose memory is the host's.
#pragma once

namespace ptvk::vk {

// On a CPU device (lavapipe) a draw's vertex stage allocates its vertices
// and llvmpipe its binned scene from the C heap, tens of MB a frame, and
// frees them when the draw ends. glibc returned that memory to the system
// after each draw (its trim threshold follows the largest block freed),
// and every frame faulted it back in page by page: W3 took 88,000 page
// faults in 40 frames (18,000 with the memory kept), and 27 against 25 ms
// a frame in 4 paired rounds. This keeps up to kKeptFreeBytes of freed
// heap, and serves blocks below kMmapBytes (glibc's largest mmap threshold
// on 64 bits) from the heap rather than from mappings of their own. It
// changes the whole process's heap: called by each Device::create for a
// CPU device (again is harmless), never for a GPU, whose vertices are not
// on the host. Elsewhere than glibc it does nothing.
inline constexpr long kKeptFreeBytes = 256l << 20;
inline constexpr long kMmapBytes = 32l << 20;
void keep_freed_heap_for_cpu_device();

}  // namespace ptvk::vk
