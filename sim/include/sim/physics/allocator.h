#pragma once

namespace gw::sim {

/// Makes the C library keep freed memory for reuse: blocks under 32 MB come from the heap rather
/// than their own mappings, and up to 64 MB of free memory stays in the process. The solvers (Clp,
/// qhull) allocate and free their work areas on every call, and with glibc's defaults every call
/// pays for fresh pages: force refinement of 5 contacts took 210-270 us that way and takes about
/// 71 us this way; epsilon and the hulls gain too. Process-wide, so the application calls it once
/// at start (the benchmarks do the same, to measure what the application does); the libraries never
/// call it themselves. Does nothing with a C library other than glibc.
void tuneAllocatorForSolvers();

} // namespace gw::sim
