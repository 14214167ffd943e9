#include "sim/physics/allocator.h"

#include <cstdlib> // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gw::sim {

void tuneAllocatorForSolvers()
{
#if defined(__GLIBC__)
    // Fixed thresholds turn glibc's adaptive one off: they must stay above a frame's buffers too (a
    // 1 MB threshold sent the offscreen renderer's 4 MB readback through mmap every frame: 80 fps
    // became 25).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

} // namespace gw::sim
