// The runner that Nuke is, for a pixelwise kernel, less the kernel's own side
// (runner.h, compiled with each kernel): arguments, knobs by name, the input and output
// files, and a thread a core. Compiled once a compiler and flags (harness/blink.py) and
// linked with each kernel, so no kernel's compile parses these standard headers.
#define FORMA_BLINK_API_ONLY  // the types, not the macros a kernel compiles under
#include <blink.h>

namespace forma_runner {  // runner.h, after the kernel
void* make(int w, int h);
void init(void* k);
void* copy(const void* k);
void drop(void* k);
void row(void* k, forma_blink::float4* px, int y, int w);
}  // namespace forma_runner

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {
// One render, as a process of its own makes it: a kernel made and define()d afresh,
// its knobs set, its inputs read, every row on the threads, the image written.
// argv[0] is not read; the exit status of a process of its own.
int render(int argc, char** argv) {
    if (argc < 4) { std::fprintf(stderr, "usage: WIDTH HEIGHT OUT [knob=value ...]\n"); return 2; }
    const int w = std::atoi(argv[1]), h = std::atoi(argv[2]);
    forma_blink::Registry reg{};
    forma_blink::registry() = &reg;
    forma_blink::Inputs ins{};
    forma_blink::inputs() = &ins;
    void* k = forma_runner::make(w, h);
    struct Dropped { void* k; ~Dropped() { forma_runner::drop(k); } } dropped{k};
    std::vector<std::vector<forma_blink::float4>> pixels;
    for (int a = 4; a < argc; a++) {
        if (std::strncmp(argv[a], "--input=", 8) == 0) {
            char path[4096];
            int iw = 0, ih = 0;
            const char* spec = argv[a] + 8;
            const char* c2 = std::strrchr(spec, ':');
            const char* c1 = c2 ? c2 - 1 : 0;
            while (c1 && c1 > spec && *c1 != ':') c1--;
            if (!c2 || !c1 || c1 == c2 || (size_t)(c1 - spec) >= sizeof path) {
                std::fprintf(stderr, "bad --input %s\n", spec); return 5; }
            std::memcpy(path, spec, (size_t)(c1 - spec));
            path[c1 - spec] = 0;
            iw = std::atoi(c1 + 1);
            ih = std::atoi(c2 + 1);
            size_t j = pixels.size();
            if ((int)j >= ins.n) { std::fprintf(stderr, "the kernel reads %d inputs\n", ins.n); return 5; }
            std::vector<float> raw((size_t)iw * ih * 4);
            FILE* f = std::fopen(path, "rb");
            const bool read = f && std::fread(raw.data(), sizeof(float), raw.size(), f) == raw.size();
            if (f) std::fclose(f);  // closed either way: a served process reads many
            if (!read) { std::fprintf(stderr, "cannot read %s\n", path); return 5; }
            pixels.emplace_back((size_t)iw * ih);
            for (size_t i = 0; i < pixels[j].size(); i++)
                for (int c = 0; c < 4; c++) pixels[j][i][c] = (forma_real)raw[i * 4 + c];
            ins.images[j]->data = pixels[j].data();
            ins.images[j]->bounds = forma_blink::Bounds{0, 0, iw, ih};
            continue;
        }
        const char* eq = std::strchr(argv[a], '=');
        bool found = false;
        for (int i = 0; eq && i < reg.n; i++) {
            if (std::strncmp(reg.knobs[i].name, argv[a], eq - argv[a]) == 0 &&
                reg.knobs[i].name[eq - argv[a]] == 0) {
                if (reg.knobs[i].f) *reg.knobs[i].f = (forma_real)std::atof(eq + 1);
                else *reg.knobs[i].i = std::atoi(eq + 1);
                found = true;
            }
        }
        if (!found) { std::fprintf(stderr, "no knob for %s\n", argv[a]); return 3; }
    }
    if ((int)pixels.size() != ins.n) {
        std::fprintf(stderr, "the kernel reads %d inputs, given %d\n", ins.n, (int)pixels.size());
        return 5;
    }
    forma_runner::init(k);
    std::vector<forma_blink::float4> px((size_t)w * h);
    // a thread a core, or FORMA_BLINK_THREADS (a check running rows in several processes
    // gives each fewer); each takes the next row when done, so a thread the machine
    // delays holds up no share of its own
    unsigned n = std::thread::hardware_concurrency();
    const char* threads = std::getenv("FORMA_BLINK_THREADS");
    if (threads && std::atoi(threads) > 0) n = (unsigned)std::atoi(threads);
    n = n ? n : 1;
    std::atomic<int> next_row(0);
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < n; t++) {
        pool.emplace_back([&] {
            void* kk = forma_runner::copy(k);
            for (int y = next_row++; y < h; y = next_row++)
                forma_runner::row(kk, &px[(size_t)y * w], y, w);
            forma_runner::drop(kk);
        });
    }
    for (auto& th : pool) th.join();
    std::vector<float> out((size_t)w * h * 4);
    for (size_t i = 0; i < px.size(); i++)
        for (int c = 0; c < 4; c++) out[i * 4 + c] = (float)px[i][c];
    FILE* f = std::fopen(argv[3], "wb");
    if (!f) return 4;
    const bool written = std::fwrite(out.data(), sizeof(float), out.size(), f) == out.size();
    return std::fclose(f) == 0 && written ? 0 : 4;
}

// --serve: renders one after another in one process (a multipass chain's frames, where
// starting a process a pass a frame was most of the time): a render's arguments a
// line on stdin, tab-separated, and its exit status a line on stdout when it is done
int serve() {
    std::string line;
    for (int c; (c = std::getchar()) != EOF;) {
        if (c != '\n') { line += (char)c; continue; }
        std::vector<std::string> args{"runner"};
        for (size_t a = 0, b; a <= line.size(); a = b + 1) {
            b = line.find('\t', a);
            if (b == std::string::npos) b = line.size();
            args.push_back(line.substr(a, b - a));
        }
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(&a[0]);
        const int rc = render((int)argv.size(), argv.data());
        std::fflush(stderr);
        std::printf("%d\n", rc);
        std::fflush(stdout);
        line.clear();
    }
    return 0;
}
}  // namespace

// usage: runner WIDTH HEIGHT OUT.raw [knob=value ...] [--input=FILE:W:H ...]; writes
//        float32 RGBA, rows bottom-up; each --input is float32 RGBA, rows bottom-up, the
//        kernel's inputs in order; runner --knobs: the knobs define() makes, a name a
//        line; runner --serve: those renders a line on stdin (serve(), above)
int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--knobs") == 0) {  // what Nuke makes knobs of
        forma_blink::Registry reg{};
        forma_blink::registry() = &reg;
        forma_runner::drop(forma_runner::make(0, 0));
        for (int i = 0; i < reg.n; i++) std::printf("%s\n", reg.knobs[i].name);
        return 0;
    }
    if (argc == 2 && std::strcmp(argv[1], "--serve") == 0) return serve();
    return render(argc, argv);
}
