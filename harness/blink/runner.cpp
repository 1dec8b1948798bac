// The runner that Nuke is, for a pixelwise kernel, less the kernel's own side
// (runner.h, compiled with each kernel, a Table of table.h): arguments, knobs by name,
// the input and output files, and a thread a core; and a multipass chain's frames with
// its buffers handed on in memory (--chain). Compiled once a compiler and flags
// (harness/blink.py) and linked with each kernel, so no kernel's compile parses these
// standard headers.
#define FORMA_BLINK_API_ONLY  // the types, not the macros a kernel compiles under
#include <blink.h>
#include <table.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

// The SIMT build (simt.h) met what lanes cannot do side by side: said, and the process
// ends with FORMA_SIMT_DIVERGED (86), so the harness renders with the scalar build
extern "C" void forma_simt_diverged() {
    std::fputs("forma-simt: lanes index apart\n", stderr);
    std::fflush(stderr);
    std::_Exit(86);
}

namespace {
using forma_blink::float4;
using forma_runner::Table;
typedef std::vector<float4> Pixels;

// An input as the kernel reads it: rows bottom-up, as Nuke's
struct Input { const float4* data; int w, h; };

// A knob set by name from NAME=VALUE: 0, or 3 (no such knob), its message on stderr
int set_knob(forma_blink::Registry& reg, const char* arg) {
    const char* eq = std::strchr(arg, '=');
    bool found = false;
    for (int i = 0; eq && i < reg.n; i++) {
        if (std::strncmp(reg.knobs[i].name, arg, eq - arg) == 0 && reg.knobs[i].name[eq - arg] == 0) {
            // the SIMT build's knob holds a value a lane (simt.h), the scalar build's one
            for (int l = 0; l < (reg.knobs[i].lanes > 0 ? reg.knobs[i].lanes : 1); l++) {
                if (reg.knobs[i].f) reg.knobs[i].f[l] = (forma_real)std::atof(eq + 1);
                else reg.knobs[i].i[l] = std::atoi(eq + 1);
            }
            found = true;
        }
    }
    if (!found) { std::fprintf(stderr, "no knob for %s\n", arg); return 3; }
    return 0;
}

// FILE:W:H, float32 RGBA, rows bottom-up: 0, or 5 with its message on stderr
int read_input(const char* spec, Pixels& pixels, int& iw, int& ih) {
    char path[4096];
    const char* c2 = std::strrchr(spec, ':');
    const char* c1 = c2 ? c2 - 1 : 0;
    while (c1 && c1 > spec && *c1 != ':') c1--;
    if (!c2 || !c1 || c1 == c2 || (size_t)(c1 - spec) >= sizeof path) {
        std::fprintf(stderr, "bad --input %s\n", spec); return 5; }
    std::memcpy(path, spec, (size_t)(c1 - spec));
    path[c1 - spec] = 0;
    iw = std::atoi(c1 + 1);
    ih = std::atoi(c2 + 1);
    std::vector<float> raw((size_t)iw * ih * 4);
    FILE* f = std::fopen(path, "rb");
    const bool read = f && std::fread(raw.data(), sizeof(float), raw.size(), f) == raw.size();
    if (f) std::fclose(f);  // closed either way: a served process reads many
    if (!read) { std::fprintf(stderr, "cannot read %s\n", path); return 5; }
    pixels.assign((size_t)iw * ih, float4());
    for (size_t i = 0; i < pixels.size(); i++)
        for (int c = 0; c < 4; c++) pixels[i][c] = (forma_real)raw[i * 4 + c];
    return 0;
}

// One render of kernel `t`, as Nuke makes it: made and define()d afresh, its knobs set
// (NAME=VALUE each), its inputs given, init()ed, every row on the threads into px (w x h,
// rows bottom-up). 0, or the exit status of a process of its own (3, 5), said on stderr.
int draw(const Table& t, int w, int h, const std::vector<const char*>& knobs,
         const std::vector<Input>& given, Pixels& px) {
    forma_blink::Registry reg{};
    forma_blink::registry() = &reg;
    forma_blink::Inputs ins{};
    forma_blink::inputs() = &ins;
    void* k = t.make(w, h);
    struct Dropped { const Table& t; void* k; ~Dropped() { t.drop(k); } } dropped{t, k};
    for (const char* knob : knobs)
        if (int rc = set_knob(reg, knob)) return rc;
    if ((int)given.size() != ins.n) {
        std::fprintf(stderr, "the kernel reads %d inputs, given %d\n", ins.n, (int)given.size());
        return 5;
    }
    for (size_t j = 0; j < given.size(); j++) {
        ins.images[j]->data = given[j].data;
        ins.images[j]->bounds = forma_blink::Bounds{0, 0, given[j].w, given[j].h};
    }
    t.init(k);
    px.assign((size_t)w * h, float4());
    // a thread a core, or FORMA_BLINK_THREADS (a check running rows in several processes
    // gives each fewer); each takes the next row when done, so a thread the machine
    // delays holds up no share of its own
    unsigned n = std::thread::hardware_concurrency();
    const char* threads = std::getenv("FORMA_BLINK_THREADS");
    if (threads && std::atoi(threads) > 0) n = (unsigned)std::atoi(threads);
    n = n ? n : 1;
    std::atomic<int> next_row(0);
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < n; i++) {
        pool.emplace_back([&] {
            void* kk = t.copy(k);
            for (int y = next_row++; y < h; y = next_row++)
                t.row(kk, &px[(size_t)y * w], y, w);
            t.drop(kk);
        });
    }
    for (auto& th : pool) th.join();
    return 0;
}

// pixels after pixels as float32 RGBA into one file: 0, or 4
int write_pixels(const char* file, const std::vector<const Pixels*>& images, bool in_place = false) {
    // `in_place`: written over where it is there (a chain's frames, every one the same
    // size): freeing and allocating its pages again cost more than the writing
    FILE* f = in_place ? std::fopen(file, "r+b") : 0;
    if (!f) f = std::fopen(file, "wb");
    if (!f) return 4;
    bool written = true;
    std::vector<float> out;
    for (const Pixels* px : images) {
        out.resize(px->size() * 4);
        for (size_t i = 0; i < px->size(); i++)
            for (int c = 0; c < 4; c++) out[i * 4 + c] = (float)(*px)[i][c];
        written = written && std::fwrite(out.data(), sizeof(float), out.size(), f) == out.size();
    }
    return std::fclose(f) == 0 && written ? 0 : 4;
}

// One render, as a process of its own makes it: argv is WIDTH HEIGHT OUT [knob=value
// ...] [--input=FILE:W:H ...] after argv[0], which is not read; the exit status of a
// process of its own.
int render(int argc, char** argv) {
    if (argc < 4) { std::fprintf(stderr, "usage: WIDTH HEIGHT OUT [knob=value ...]\n"); return 2; }
    const int w = std::atoi(argv[1]), h = std::atoi(argv[2]);
    std::vector<Pixels> pixels;
    std::vector<Input> given;
    std::vector<const char*> knobs;
    pixels.reserve((size_t)argc);  // given[] points into them
    for (int a = 4; a < argc; a++) {
        if (std::strncmp(argv[a], "--input=", 8) != 0) { knobs.push_back(argv[a]); continue; }
        int iw = 0, ih = 0;
        pixels.emplace_back();
        if (int rc = read_input(argv[a] + 8, pixels.back(), iw, ih)) return rc;
        given.push_back(Input{pixels.back().data(), iw, ih});
    }
    Pixels px;
    if (int rc = draw(*forma_kernels[0], w, h, knobs, given, px)) return rc;
    return write_pixels(argv[3], {&px});
}

// The arguments of a line, tab-separated
std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    for (size_t a = 0, b; a <= line.size(); a = b + 1) {
        b = line.find('\t', a);
        if (b == std::string::npos) b = line.size();
        out.push_back(line.substr(a, b - a));
    }
    return out;
}

// Lines on stdin, each answered by a status line on stdout when it is done, what a
// failure says on stderr: `serve` and `chain` below
template <class Do> int each_line(Do act) {
    std::string line;
    for (int c; (c = std::getchar()) != EOF;) {
        if (c != '\n') { line += (char)c; continue; }
        const int rc = act(fields(line));
        std::fflush(stderr);
        std::printf("%d\n", rc);
        std::fflush(stdout);
        line.clear();
    }
    return 0;
}

// --serve: renders one after another in one process, a render's arguments a line
int serve() {
    return each_line([](std::vector<std::string> args) {
        args.insert(args.begin(), "runner");
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(&a[0]);
        return render((int)argv.size(), argv.data());
    });
}

// float32 to the nearest float16 (ties to even, overflow to infinity, a NaN's payload
// cut to ten bits) and back: numpy's astype(float16) and astype(float32) bit for bit, in
// integer arithmetic (harness/handon.py's rule, which leaves a NaN to the driver)
float half(float v) {
    uint32_t b;
    std::memcpy(&b, &v, 4);
    const uint32_t a = b & 0x7fffffffu;
    uint32_t x;
    if (a > 0x7f800000u) {  // NaN: the top ten bits of its payload, kept a NaN, as numpy
        const uint32_t m = (a & 0x7fffffu) >> 13;
        x = 0x7f800000u | ((m ? m : 1u) << 13);
    }
    else if (a == 0x7f800000u) x = a;                // infinity
    else if (a >= 0x477ff000u) x = 0x7f800000u;      // 65520 and up
    else if (a >= 0x38800000u) x = (a + 0xfffu + ((a >> 13) & 1u)) & ~0x1fffu;
    else {  // under 2^-14 a float16 is q * 2^-24: the significand shifted k places, rounded
        const int e = (int)(a >> 23);
        const uint32_t k = (uint32_t)(126 - e < 14 ? 14 : 126 - e > 25 ? 25 : 126 - e);
        const uint32_t m = (a & 0x7fffffu) | 0x800000u;
        uint32_t q = m >> k;
        const uint32_t hf = 1u << (k - 1), r = m & (hf + hf - 1);
        q += (r > hf) | ((r == hf) & q & 1u);
        const float s = (float)q * 5.9604644775390625e-8f;
        std::memcpy(&x, &s, 4);
    }
    x |= b & 0x80000000u;
    float out;
    std::memcpy(&out, &x, 4);
    return out;
}

// --half IN OUT: every float32 of IN through half(), into OUT: 0, or 4
int halves(const char* in, const char* out) {
    std::vector<float> v;
    FILE* f = std::fopen(in, "rb");
    if (!f) return 4;
    for (float x; std::fread(&x, sizeof x, 1, f) == 1;) v.push_back(half(x));
    std::fclose(f);
    FILE* g = std::fopen(out, "wb");
    if (!g) return 4;
    const bool written = std::fwrite(v.data(), sizeof(float), v.size(), g) == v.size();
    return std::fclose(g) == 0 && written ? 0 : 4;
}

// A chain's pass: its kernel (forma_kernels[k]), knobs, inputs, whether a channel reads it
struct Pass {
    std::vector<std::string> knobs;
    bool timed = false, read = false;
    std::vector<std::pair<char, int>> inputs;  // ('i' image, 'n' pass now, 'l' pass last)
    Pixels now, last;
};

// An image channel's pixels, read once, at its own size
struct Image { Pixels px; int w = 0, h = 0; };

struct Chain {
    int w, h;
    std::vector<Image> images;
    std::vector<Pass> passes;

    // image FILE:W:H | pass READ TIMED INPUTS KNOB=V... | frame T EVERY | read OUT
    int line(const std::vector<std::string>& f) {
        if (f[0] == "image" && f.size() == 2) {
            Image im;
            if (int rc = read_input(f[1].c_str(), im.px, im.w, im.h)) return rc;
            images.push_back(std::move(im));
            return 0;
        }
        if (f[0] == "pass" && f.size() >= 4) return add_pass(f);
        if (f[0] == "frame" && f.size() == 3) return frame(f[1], f[2] == "1");
        if (f[0] == "read" && f.size() == 2) {
            std::vector<const Pixels*> out;
            for (const Pass& p : passes) out.push_back(&p.now);
            return write_pixels(f[1].c_str(), out, true);
        }
        std::fprintf(stderr, "not a chain line: %s\n", f[0].c_str());
        return 2;
    }

    int add_pass(const std::vector<std::string>& f) {
        if ((int)passes.size() >= forma_kernel_count) {
            std::fprintf(stderr, "the binary holds %d passes\n", forma_kernel_count); return 2; }
        Pass p;
        p.read = f[1] == "1";
        p.timed = f[2] == "1";
        for (size_t a = 0, b; f[3] != "-" && a <= f[3].size(); a = b + 1) {  // i0,n1,l2
            b = f[3].find(',', a);
            if (b == std::string::npos) b = f[3].size();
            p.inputs.emplace_back(f[3][a], std::atoi(f[3].c_str() + a + 1));
        }
        p.knobs.assign(f.begin() + 4, f.end());
        p.now.assign((size_t)w * h, float4());  // zeros: the frame before 0
        p.last = p.now;
        passes.push_back(p);
        return 0;
    }

    // every pass at time t in order (`every`), or those a channel reads; this frame's
    // outputs become the last frame's at the next
    int frame(const std::string& t, bool every) {
        for (Pass& p : passes) std::swap(p.now, p.last);
        const std::string clock = "u_t=" + t;
        for (size_t k = 0; k < passes.size(); k++) {
            Pass& p = passes[k];
            if (!every && !p.read) continue;
            std::vector<const char*> knobs;
            for (auto& knob : p.knobs) knobs.push_back(knob.c_str());
            if (p.timed) knobs.push_back(clock.c_str());
            std::vector<Input> given;
            for (auto& in : p.inputs) {
                if (in.second < 0 || in.second >= (int)(in.first == 'i' ? images.size() : passes.size())) {
                    std::fprintf(stderr, "no input %c%d\n", in.first, in.second); return 2; }
                if (in.first == 'i') {
                    const Image& im = images[in.second];
                    given.push_back(Input{im.px.data(), im.w, im.h});
                }
                else given.push_back(Input{(in.first == 'l' ? passes[in.second].last
                                                            : passes[in.second].now).data(), w, h});
            }
            Pixels px;
            if (int rc = draw(*forma_kernels[k], w, h, knobs, given, px)) return rc;
            for (size_t i = 0; i < px.size(); i++)  // handed on as every path reads it
                for (int c = 0; c < 4; c++) px[i][c] = (forma_real)half((float)px[i][c]);
            p.now.swap(px);
        }
        return 0;
    }
};

// --chain W H: a multipass chain's frames in one process, each pass its kernel
// (forma_kernels in order) rendered as render() renders it, its output rounded to
// float16 and handed on in memory, as the per-pass path hands it on through files
// (harness/blinkchain.py); lines on stdin as Chain::line reads them
int chain(int w, int h) {
    Chain c{w, h, {}, {}};
    return each_line([&c](const std::vector<std::string>& f) { return c.line(f); });
}
}  // namespace

// usage: runner WIDTH HEIGHT OUT.raw [knob=value ...] [--input=FILE:W:H ...]; writes
//        float32 RGBA, rows bottom-up; each --input is float32 RGBA, rows bottom-up, the
//        kernel's inputs in order; runner --knobs: the knobs define() makes, a name a
//        line; runner --serve: those renders a line on stdin (serve(), above); runner
//        --chain W H: a chain's frames (chain(), above); runner --half IN OUT: the
//        float32s of IN as a chain hands them on, into OUT (its test)
int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--knobs") == 0) {  // what Nuke makes knobs of
        forma_blink::Registry reg{};
        forma_blink::registry() = &reg;
        forma_kernels[0]->drop(forma_kernels[0]->make(0, 0));
        for (int i = 0; i < reg.n; i++) std::printf("%s\n", reg.knobs[i].name);
        return 0;
    }
    if (argc == 2 && std::strcmp(argv[1], "--serve") == 0) return serve();
    if (argc == 4 && std::strcmp(argv[1], "--chain") == 0)
        return chain(std::atoi(argv[2]), std::atoi(argv[3]));
    if (argc == 4 && std::strcmp(argv[1], "--half") == 0) return halves(argv[2], argv[3]);
    return render(argc, argv);
}
