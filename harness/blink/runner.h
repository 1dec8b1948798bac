#pragma GCC system_header
// After the kernel: the kernel's side of the runner that Nuke is, for a pixelwise kernel.
// The rest (arguments, files, threads: runner.cpp) is compiled once a compiler and flags
// and linked in, so a kernel's compile parses no standard header; nothing here is
// visible to the kernel, which comes before it.
#include <keywords_end.h>
#include <table.h>
namespace {  // internal: a chain binary links its passes side by side (table.h)
// a kernel made and define()d at this size (0 x 0 for its knobs), its knobs registered
void* make(int w, int h) {
    // value-initialised: a member define() and init() leave unset is 0 at every render,
    // as in a process of its own, not what the last render (runner --serve) left there
    FORMA_KERNEL* k = new FORMA_KERNEL();
    k->dst.bounds = forma_blink::Bounds{0, 0, w, h};
    k->define();
    return k;
}
void init(void* k) { static_cast<FORMA_KERNEL*>(k)->init(); }
// each thread its own copy, as Nuke runs one per tile
void* copy(const void* k) { return new FORMA_KERNEL(*static_cast<const FORMA_KERNEL*>(k)); }
void drop(void* k) { delete static_cast<FORMA_KERNEL*>(k); }
// one row: the pixel loop is here, so process() is inlined into it
void row(void* k, forma_blink::float4* px, int y, int w) {
    FORMA_KERNEL& kk = *static_cast<FORMA_KERNEL*>(k);
    for (int x = 0; x < w; x++) {
        kk.dst.at = &px[x];
        kk.process(forma_blink::int2(x, y));
    }
}
}  // namespace

// this kernel's table, named by its kernel (a chain's passes each have their own), and
// the list of a binary of it alone; a chain binary's own list (harness/blinkchain.py,
// linked beside its passes' objects) takes the place of the weak one
#define FORMA_TABLE_(n) forma_table_##n
#define FORMA_TABLE(n) FORMA_TABLE_(n)
extern const forma_runner::Table FORMA_TABLE(FORMA_KERNEL) = {make, init, copy, drop, row};
extern const forma_runner::Table* const forma_kernels[] __attribute__((weak)) = {&FORMA_TABLE(FORMA_KERNEL)};
extern const int forma_kernel_count __attribute__((weak)) = 1;
