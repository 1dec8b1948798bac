// A kernel's side of the runner as a table (runner.h makes one for its kernel), so one
// runner.cpp drives a single kernel or a chain's passes, each compiled on its own.
#pragma once
#pragma GCC system_header

namespace forma_runner {
struct Table {
    void* (*make)(int w, int h);  // made and define()d at this size (0 x 0: its knobs)
    void (*init)(void* k);
    void* (*copy)(const void* k);  // a thread's own copy, as Nuke runs one a tile
    void (*drop)(void* k);
    void (*row)(void* k, forma_blink::float4* px, int y, int w);
};
}  // namespace forma_runner

// the kernels of this binary, in order: one (runner.h), or a chain's passes
// (harness/blinkchain.py writes that list); runner.cpp reads them
extern const forma_runner::Table* const forma_kernels[];
extern const int forma_kernel_count;
