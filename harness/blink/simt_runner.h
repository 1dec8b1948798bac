#pragma GCC system_header
// After the kernel, in the SIMT build (simt.h): runner.h's table, a row run eight
// pixels at a time, the lanes past the row's end not running.
#include <keywords_end.h>
#include <table.h>
namespace {
void* make(int w, int h) {
    forma_simt::cur = forma_simt::vi{} - 1;
    FORMA_KERNEL* k = new FORMA_KERNEL();
    k->dst.bounds = forma_blink::Bounds{0, 0, w, h};
    k->define();
    return k;
}
void init(void* k) {
    forma_simt::cur = forma_simt::vi{} - 1;
    static_cast<FORMA_KERNEL*>(k)->init();
}
void* copy(const void* k) { return new FORMA_KERNEL(*static_cast<const FORMA_KERNEL*>(k)); }
void drop(void* k) { delete static_cast<FORMA_KERNEL*>(k); }
void row(void* k, forma_blink::float4* px, int y, int w) {
    FORMA_KERNEL& kk = *static_cast<FORMA_KERNEL*>(k);
    const forma_simt::vi lane = {0, 1, 2, 3, 4, 5, 6, 7};
    for (int x = 0; x < w; x += forma_simt::L) {
        forma_simt::cur = lane < (w - x);
        kk.dst.at = &px[x];
        kk.process(forma_simt::int2(forma_simt::I::of(lane + x), forma_simt::I(y)));
    }
    forma_simt::cur = forma_simt::vi{} - 1;
}
}  // namespace

#define FORMA_TABLE_(n) forma_table_##n
#define FORMA_TABLE(n) FORMA_TABLE_(n)
extern const forma_runner::Table FORMA_TABLE(FORMA_KERNEL) = {make, init, copy, drop, row};
extern const forma_runner::Table* const forma_kernels[] __attribute__((weak)) = {&FORMA_TABLE(FORMA_KERNEL)};
extern const int forma_kernel_count __attribute__((weak)) = 1;
