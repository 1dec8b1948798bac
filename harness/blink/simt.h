// The Blink emulation, eight pixels at a time: the same kernel text (rewritten by
// harness/simt.py only where C++ cannot overload: if, loops, ?:, && and ||, an index),
// with float, int and bool each eight lanes of a vector, one lane a pixel, as a GPU or
// llvmpipe runs a shader. Control flow is a mask (`cur`, the lanes running this
// statement): every assignment writes the running lanes only, so each lane computes
// what the scalar build (blink.h) computes for its pixel, operation for operation.
//
// Same values, not close ones: every float operation here is the scalar build's IEEE
// single operation on each lane (vector add, multiply, divide, sqrt and compare are
// exactly the scalar instructions'), every maths function is the same libm call a lane
// at a time, and nothing is fused (no FMA contraction, no -ffast-math). What a lane
// cannot do alone stops the run with FORMA_SIMT_DIVERGED, and the harness renders the
// kernel with the scalar build instead: an index that differs between the running
// lanes. tests/test_simt.py holds the two builds to the same bytes.
#pragma once
#pragma GCC system_header
#define FORMA_BLINK_API_ONLY
#include <blink.h>  // the runner's side: Bounds, the knob registry, the inputs, float4 pixels
#undef FORMA_BLINK_API_ONLY

extern "C" void forma_simt_diverged();  // runner.cpp: says so, exits FORMA_SIMT_DIVERGED

namespace forma_simt {
enum { L = 8 };
typedef float vf __attribute__((vector_size(32)));
typedef int vi __attribute__((vector_size(32)));

// the lanes running now (-1 running, 0 not), a thread's own: Nuke runs a kernel per tile
inline thread_local vi cur = vi{} - 1;

inline bool any(vi m) {
    typedef long long q4 __attribute__((vector_size(32)));
    q4 q = (q4)m;
    return (q[0] | q[1] | q[2] | q[3]) != 0;
}
inline vi pick(vi m, vi yes, vi no) { return (yes & m) | (no & ~m); }
inline vf pick(vi m, vf yes, vf no) { return (vf)pick(m, (vi)yes, (vi)no); }

struct F;
struct I;

// bool: a lane's mask
struct M {
    vi v;
    M() : v() {}
    M(bool b) : v(vi{} - (b ? 1 : 0)) {}
    M(const M&) = default;
    explicit M(const F& x);
    explicit M(const I& x);
    static M of(vi x) { M m; m.v = x; return m; }
    // assignments and steps on a variable only (&): a write to a temporary (a ?: that
    // gave a copy) does not compile, so the scalar build renders that kernel
    M& operator=(const M& o) & { v = pick(cur, o.v, v); return *this; }
    M& operator&=(const M& o) & { return *this = of(v & o.v); }
    M& operator|=(const M& o) & { return *this = of(v | o.v); }
    M& operator^=(const M& o) & { return *this = of(v ^ o.v); }
};
inline M operator!(const M& a) { return M::of(~a.v); }
inline M operator&(const M& a, const M& b) { return M::of(a.v & b.v); }
inline M operator|(const M& a, const M& b) { return M::of(a.v | b.v); }
inline M operator^(const M& a, const M& b) { return M::of(a.v ^ b.v); }
inline M operator==(const M& a, const M& b) { return M::of(~(a.v ^ b.v)); }
inline M operator!=(const M& a, const M& b) { return M::of(a.v ^ b.v); }
inline const M NONE;  // no lane left a loop: outside any loop

// float
struct F {
    vf v;
    F() : v() {}
    F(float s) : v(vf{} + s) {}
    F(int s) : v(vf{} + (float)s) {}
    F(const F&) = default;
    F(const I& i);
    F(const M& b) : v(pick(b.v, vf{} + 1.0f, vf{})) {}  // a bool in arithmetic, as C++ promotes it
    static F of(vf x) { F f; f.v = x; return f; }
    F& operator=(const F& o) & { v = pick(cur, o.v, v); return *this; }
    F& operator+=(const F& o) & { return *this = of(v + o.v); }
    F& operator-=(const F& o) & { return *this = of(v - o.v); }
    F& operator*=(const F& o) & { return *this = of(v * o.v); }
    F& operator/=(const F& o) & { return *this = of(v / o.v); }
    F& operator++() & { return *this = of(v + 1.0f); }
    F& operator--() & { return *this = of(v - 1.0f); }
    F operator++(int) & { F old = *this; ++*this; return old; }
    F operator--(int) & { F old = *this; --*this; return old; }
};
inline F operator+(const F& a, const F& b) { return F::of(a.v + b.v); }
inline F operator-(const F& a, const F& b) { return F::of(a.v - b.v); }
inline F operator*(const F& a, const F& b) { return F::of(a.v * b.v); }
inline F operator/(const F& a, const F& b) { return F::of(a.v / b.v); }
inline F operator-(const F& a) { return F::of(-a.v); }
inline F operator+(const F& a) { return a; }
inline M operator<(const F& a, const F& b) { return M::of(a.v < b.v); }
inline M operator>(const F& a, const F& b) { return M::of(a.v > b.v); }
inline M operator<=(const F& a, const F& b) { return M::of(a.v <= b.v); }
inline M operator>=(const F& a, const F& b) { return M::of(a.v >= b.v); }
inline M operator==(const F& a, const F& b) { return M::of(a.v == b.v); }
inline M operator!=(const F& a, const F& b) { return M::of(a.v != b.v); }

// int: what the scalar build's instruction gives on each lane. A division is done on
// the running lanes alone (a lane not running may hold a zero divisor); a shift's count
// is taken modulo 32, as x86's shift instructions take it
struct I {
    vi v;
    I() : v() {}
    I(int s) : v(vi{} + s) {}
    I(long s) : v(vi{} + (int)s) {}  // a literal past INT_MAX, wrapped as the scalar build's int
    I(long long s) : v(vi{} + (int)s) {}
    I(unsigned s) : v(vi{} + (int)s) {}  // 0xFFFFFFFF: the same 32 bits
    I(unsigned long s) : v(vi{} + (int)s) {}
    I(const I&) = default;
    explicit I(const F& f) : v(__builtin_convertvector(f.v, vi)) {}
    I(const M& b) : v(b.v & 1) {}
    static I of(vi x) { I i; i.v = x; return i; }
    I& operator=(const I& o) & { v = pick(cur, o.v, v); return *this; }
    I& operator+=(const I& o) & { return *this = of(v + o.v); }
    I& operator-=(const I& o) & { return *this = of(v - o.v); }
    I& operator*=(const I& o) & { return *this = of(v * o.v); }
    I& operator/=(const I& o) &;
    I& operator%=(const I& o) &;
    I& operator&=(const I& o) & { return *this = of(v & o.v); }
    I& operator|=(const I& o) & { return *this = of(v | o.v); }
    I& operator^=(const I& o) & { return *this = of(v ^ o.v); }
    I& operator<<=(const I& o) &;
    I& operator>>=(const I& o) &;
    I& operator++() & { return *this = of(v + 1); }
    I& operator--() & { return *this = of(v - 1); }
    I operator++(int) & { I old = *this; ++*this; return old; }
    I operator--(int) & { I old = *this; --*this; return old; }
};
inline F::F(const I& i) : v(__builtin_convertvector(i.v, vf)) {}
inline M::M(const F& x) : v(x.v != vf{}) {}
inline M::M(const I& x) : v(x.v != vi{}) {}
inline I operator+(const I& a, const I& b) { return I::of(a.v + b.v); }
inline I operator-(const I& a, const I& b) { return I::of(a.v - b.v); }
inline I operator*(const I& a, const I& b) { return I::of(a.v * b.v); }
inline I operator&(const I& a, const I& b) { return I::of(a.v & b.v); }
inline I operator|(const I& a, const I& b) { return I::of(a.v | b.v); }
inline I operator^(const I& a, const I& b) { return I::of(a.v ^ b.v); }
inline I operator-(const I& a) { return I::of(-a.v); }
inline I operator+(const I& a) { return a; }
inline I operator~(const I& a) { return I::of(~a.v); }
inline M operator!(const I& a) { return M::of(a.v == vi{}); }
inline I operator/(const I& a, const I& b) {
    I r;
    for (int l = 0; l < L; l++) if (cur[l]) r.v[l] = a.v[l] / b.v[l];
    return r;
}
inline I operator%(const I& a, const I& b) {
    I r;
    for (int l = 0; l < L; l++) if (cur[l]) r.v[l] = a.v[l] % b.v[l];
    return r;
}
inline I operator<<(const I& a, const I& b) { return I::of(a.v << (b.v & 31)); }
inline I operator>>(const I& a, const I& b) { return I::of(a.v >> (b.v & 31)); }
inline I& I::operator/=(const I& o) & { return *this = *this / o; }
inline I& I::operator%=(const I& o) & { return *this = *this % o; }
inline I& I::operator<<=(const I& o) & { return *this = *this << o; }
inline I& I::operator>>=(const I& o) & { return *this = *this >> o; }
inline M operator<(const I& a, const I& b) { return M::of(a.v < b.v); }
inline M operator>(const I& a, const I& b) { return M::of(a.v > b.v); }
inline M operator<=(const I& a, const I& b) { return M::of(a.v <= b.v); }
inline M operator>=(const I& a, const I& b) { return M::of(a.v >= b.v); }
inline M operator==(const I& a, const I& b) { return M::of(a.v == b.v); }
inline M operator!=(const I& a, const I& b) { return M::of(a.v != b.v); }

// ---- control: what harness/simt.py writes for if, loops, ?:, && and || --------------
// an if's branch: its lanes are the running ones where the condition holds; on leaving
// it, the running ones less those a break or continue in it stopped (`off`)
struct Scope {
    vi saved;
    const M& off;
    bool any;
    Scope(const M& c, const M& off_) : saved(cur), off(off_) {
        cur = saved & c.v;
        any = forma_simt::any(cur);
    }
    ~Scope() { cur = saved & ~off.v; }
};
// a loop: `run` the lanes still in it, `off` those a break or continue stopped in this
// pass of its body; on leaving it, the lanes that entered it run on
struct Loop {
    vi saved, run;
    M off;
    Loop() : saved(cur), run(cur), off() {}
    bool test(const M& c) { run &= c.v; cur = run; return any(run); }
    void next() { off.v = vi{}; cur = run; }
    void brk() { run &= ~cur; off.v |= cur; cur = vi{}; }
    void cont() { off.v |= cur; cur = vi{}; }
    ~Loop() { cur = saved; }
};

// a statement run once for each index its running lanes name apart (harness/simt.py
// writes it around one that only computes and stores): ix() keeps the lanes of the first
// running lane's index and leaves the others `pending`, for the next pass
struct Serial;
inline thread_local Serial* serial = nullptr;
struct Serial {
    vi saved, pending;
    Serial* outer;
    Serial() : saved(cur), pending(), outer(serial) { serial = this; }
    bool next() {
        if (!any(pending)) return false;
        cur = pending;
        pending = vi{};
        return true;
    }
    ~Serial() { cur = saved; serial = outer; }
};
// the lanes a pass left for the next (none outside a Serial): not to run again in it
inline vi left() { return serial ? serial->pending : vi{}; }

template <class T> struct Lift { typedef T type; };
template <> struct Lift<float> { typedef F type; };
template <> struct Lift<int> { typedef I type; };
template <> struct Lift<bool> { typedef M type; };
template <class A, class B> struct Common {
    typedef typename Lift<__typeof__(true ? *(A*)0 : *(B*)0)>::type type;
};

inline void blend(M& d, const M& s, vi m) { d.v = pick(m, s.v, d.v); }
inline void blend(F& d, const F& s, vi m) { d.v = pick(m, s.v, d.v); }
inline void blend(I& d, const I& s, vi m) { d.v = pick(m, s.v, d.v); }
template <class V> void blend(V& d, const V& s, vi m) {
    for (int i = 0; i < V::size; i++) blend(d[i], s[i], m);
}

// c ? a() : b(), each side evaluated on its own lanes only, as C++ evaluates one side
template <class A, class B>
typename Common<decltype((*(A*)0)()), decltype((*(B*)0)())>::type
sel(const M& c, A a, B b) {
    typedef typename Common<decltype(a()), decltype(b())>::type R;
    vi saved = cur, yes = saved & c.v, no = saved & ~c.v;
    R r = R();
    if (any(yes)) { cur = yes; R x = R(a()); blend(r, x, cur); }  // cur: the lanes ix() kept
    if (any(no)) { cur = no & ~left(); R y = R(b()); blend(r, y, cur); }
    cur = saved & ~left();
    return r;
}
// c ? a() : b() where both sides are plain arithmetic (harness/simt.py decides): both
// evaluated on every lane, as nothing in them can trap or write
template <class A, class B>
typename Common<decltype((*(A*)0)()), decltype((*(B*)0)())>::type
choose(const M& c, A a, B b) {
    typedef typename Common<decltype(a()), decltype(b())>::type R;
    R r = R(b());
    blend(r, R(a()), c.v);
    return r;
}
// (c ? x : y).z = v: f() the store to one side, on the running lanes where m holds
template <class Fn> void on(const M& m, Fn f) {
    vi saved = cur;
    cur = saved & m.v;
    if (any(cur)) f();
    cur = saved & ~left();
}

// a && b(), a || b(): b on the lanes that need it only
template <class B> M land(const M& a, B b) {
    vi saved = cur, need = saved & a.v;
    M r = M::of(vi{});
    if (any(need)) { cur = need; r.v = M(b()).v; }
    cur = saved & ~left();
    return M::of(a.v & r.v);
}
template <class B> M land_all(const M& a, B b) { return M::of(a.v & M(b()).v); }
template <class B> M lor_all(const M& a, B b) { return M::of(a.v | M(b()).v); }
template <class B> M lor(const M& a, B b) {
    vi saved = cur, need = saved & ~a.v;
    M r = M::of(vi{});
    if (any(need)) { cur = need; r.v = M(b()).v & need; }
    cur = saved & ~left();
    return M::of(a.v | r.v);
}

// an index: the running lanes' one value (an array, a vector's component); where they
// differ, inside a Serial the lanes of the first running lane's value run this pass and
// the others the next; elsewhere no single element is named, and the run stops (the
// scalar build renders)
constexpr int ix(int i) { return i; }
inline int ix(const I& i) {
    int first = -1, at = 0;
    bool apart = false;
    for (int l = 0; l < L; l++) {
        if (!cur[l]) continue;
        if (first < 0) { first = l; at = i.v[l]; }
        else if (i.v[l] != at) apart = true;
    }
    if (!apart) return at;
    if (!serial) forma_simt_diverged();
    vi keep = cur & (i.v == at);
    serial->pending |= cur & ~keep;
    cur = keep;
    return at;
}

// ---- maths, a lane at a time through the scalar build's own functions ---------------
#define FORMA_SIMT_F1(fn)                                                                  \
    inline F fn(const F& x) { F r; for (int l = 0; l < L; l++) r.v[l] = forma_blink::fn(x.v[l]); return r; }
FORMA_BLINK_MATHS1(FORMA_SIMT_F1)
#undef FORMA_SIMT_F1
#define FORMA_SIMT_F2(fn)                                                                  \
    inline F fn(const F& x, const F& y) {                                                 \
        F r; for (int l = 0; l < L; l++) r.v[l] = forma_blink::fn(x.v[l], y.v[l]); return r; }
FORMA_BLINK_MATHS2(FORMA_SIMT_F2)
#undef FORMA_SIMT_F2
inline F clamp(const F& v, const F& lo, const F& hi) { return min(max(v, lo), hi); }
inline I abs(const I& x) { return I::of(pick(x.v < vi{}, -x.v, x.v)); }
inline I min(const I& a, const I& b) { return I::of(pick(b.v < a.v, b.v, a.v)); }
inline I max(const I& a, const I& b) { return I::of(pick(a.v < b.v, b.v, a.v)); }
inline I clamp(const I& v, const I& lo, const I& hi) { return min(max(v, lo), hi); }

// ---- vectors: float2..4 and int2..4 of lanes, as blink.h's ----------------------------
using forma_blink::VecData;
using forma_blink::only_if;
using forma_blink::same;

template <class T, int N> struct Vec : VecData<T, N> {
    enum { size = N };
    Vec() : VecData<T, N>() {}
    explicit Vec(const T& s) { for (int i = 0; i < N; i++) (*this)[i].v = s.v; }
    template <int K = N, typename only_if<K == 2>::type = 0>
    Vec(const T& a, const T& b) { this->x.v = a.v; this->y.v = b.v; }
    template <int K = N, typename only_if<K == 3>::type = 0>
    Vec(const T& a, const T& b, const T& c) { this->x.v = a.v; this->y.v = b.v; this->z.v = c.v; }
    template <int K = N, typename only_if<K == 4>::type = 0>
    Vec(const T& a, const T& b, const T& c, const T& d) {
        this->x.v = a.v; this->y.v = b.v; this->z.v = c.v; this->w.v = d.v; }
    Vec(const Vec&) = default;
    Vec& operator=(const Vec& o) & { for (int i = 0; i < N; i++) (*this)[i] = o[i]; return *this; }
    T& operator[](int i) { return (&this->x)[i]; }
    const T& operator[](int i) const { return (&this->x)[i]; }
};

#define FORMA_SIMT_VEC_OP(op)                                                             \
    template <class T, int N> Vec<T, N> operator op(const Vec<T, N>& a, const Vec<T, N>& b) { \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i].v = (a[i] op b[i]).v; return r; }      \
    template <class T, int N> Vec<T, N> operator op(const Vec<T, N>& a, const typename same<T>::type& b) { \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i].v = (a[i] op b).v; return r; }         \
    template <class T, int N> Vec<T, N> operator op(const typename same<T>::type& a, const Vec<T, N>& b) { \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i].v = (a op b[i]).v; return r; }         \
    template <class T, int N> Vec<T, N>& operator op##=(Vec<T, N>& a, const Vec<T, N>& b) {   \
        for (int i = 0; i < N; i++) a[i] op##= b[i]; return a; }                             \
    template <class T, int N> Vec<T, N>& operator op##=(Vec<T, N>& a, const typename same<T>::type& b) { \
        for (int i = 0; i < N; i++) a[i] op##= b; return a; }
FORMA_SIMT_VEC_OP(+)
FORMA_SIMT_VEC_OP(-)
FORMA_SIMT_VEC_OP(*)
FORMA_SIMT_VEC_OP(/)
FORMA_SIMT_VEC_OP(%)
FORMA_SIMT_VEC_OP(&)
FORMA_SIMT_VEC_OP(|)
FORMA_SIMT_VEC_OP(^)
FORMA_SIMT_VEC_OP(<<)
FORMA_SIMT_VEC_OP(>>)
#undef FORMA_SIMT_VEC_OP
template <class T, int N> Vec<T, N> operator-(const Vec<T, N>& a) {
    Vec<T, N> r; for (int i = 0; i < N; i++) r[i].v = (-a[i]).v; return r; }

#define FORMA_SIMT_VEC_FN1(f)                                                             \
    template <int N> Vec<F, N> f(const Vec<F, N>& v) {                                    \
        Vec<F, N> r; for (int i = 0; i < N; i++) r[i].v = f(v[i]).v; return r; }
FORMA_BLINK_MATHS1(FORMA_SIMT_VEC_FN1)
#undef FORMA_SIMT_VEC_FN1
#define FORMA_SIMT_VEC_FN2(f)                                                             \
    template <class T, int N> Vec<T, N> f(const Vec<T, N>& a, const Vec<T, N>& b) {       \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i].v = f(a[i], b[i]).v; return r; }
FORMA_BLINK_MATHS2(FORMA_SIMT_VEC_FN2)
#undef FORMA_SIMT_VEC_FN2
template <class T, int N> Vec<T, N> clamp(const Vec<T, N>& v, const Vec<T, N>& lo, const Vec<T, N>& hi) {
    Vec<T, N> r; for (int i = 0; i < N; i++) r[i].v = clamp(v[i], lo[i], hi[i]).v; return r; }
// the scalar build's order: 0 + a0 b0 + a1 b1 ...
template <int N> F dot(const Vec<F, N>& a, const Vec<F, N>& b) {
    F s(0.0f); for (int i = 0; i < N; i++) s.v = s.v + a[i].v * b[i].v; return s; }
template <int N> F length(const Vec<F, N>& v) { return sqrt(dot(v, v)); }
template <int N> Vec<F, N> normalize(const Vec<F, N>& v) { return v / length(v); }
inline Vec<F, 3> cross(const Vec<F, 3>& a, const Vec<F, 3>& b) {
    return Vec<F, 3>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }

typedef Vec<F, 1> float1;
typedef Vec<F, 2> float2;
typedef Vec<F, 3> float3;
typedef Vec<F, 4> float4;
typedef Vec<I, 1> int1;
typedef Vec<I, 2> int2;
typedef Vec<I, 3> int3;
typedef Vec<I, 4> int4;

// ---- the kernel API, as blink.h's, a pixel a lane ------------------------------------
using forma_blink::KernelGranularity;
using forma_blink::ePixelWise;
using forma_blink::eComponentWise;
using forma_blink::ImageAccess;
using forma_blink::eRead;
using forma_blink::eWrite;
using forma_blink::AccessPattern;
using forma_blink::eAccessPoint;
using forma_blink::eAccessRanged1D;
using forma_blink::eAccessRanged2D;
using forma_blink::eAccessRandom;
using forma_blink::EdgeMethod;
using forma_blink::eEdgeNone;
using forma_blink::eEdgeClamped;
using forma_blink::eEdgeConstant;
using forma_blink::ImageComputationKernel;

template <ImageAccess A, AccessPattern P = eAccessPoint, EdgeMethod E = eEdgeNone> struct Image;
// the output: dst() = v writes the running lanes' pixels (a row's next eight)
struct Out {
    forma_blink::float4* at;
    Out& operator=(const Vec<F, 4>& c) {
        for (int l = 0; l < L; l++)
            if (cur[l]) at[l] = forma_blink::float4(c.x.v[l], c.y.v[l], c.z.v[l], c.w.v[l]);
        return *this;
    }
};
template <> struct Image<eWrite, eAccessPoint, eEdgeNone> {
    forma_blink::Bounds bounds;
    forma_blink::float4* at;  // lane 0's pixel, set by the runner
    Out operator()() { return Out{at}; }
};
// an input read at each lane's pixel, the edge clamped (every lane reads, clamped into
// the image, so a lane not running reads a pixel that exists)
struct Gather : forma_blink::InputImage {
    Vec<F, 4> operator()(const I& x, const I& y) const {
        Vec<F, 4> r;
        for (int l = 0; l < L; l++) {
            forma_blink::float4 p = forma_blink::InputImage::operator()(x.v[l], y.v[l]);
            r.x.v[l] = p.x; r.y.v[l] = p.y; r.z.v[l] = p.z; r.w.v[l] = p.w;
        }
        return r;
    }
};
template <> struct Image<eRead, eAccessRandom, eEdgeClamped> : Gather {};
template <> struct Image<eRead, eAccessRandom, eEdgeNone> : Gather {
    Vec<F, 4> operator()(const I& x, const I& y) const {
        for (int l = 0; l < L; l++)
            if (cur[l] && (x.v[l] < bounds.x1 || x.v[l] >= bounds.x2 ||
                           y.v[l] < bounds.y1 || y.v[l] >= bounds.y2)) __builtin_trap();
        return Gather::operator()(x, y);
    }
};

// a knob: every lane holds its value (the runner sets `lanes` of them)
inline void defineParam(F& v, const char* name, const F& def) {
    v.v = def.v;
    forma_blink::Registry* r = forma_blink::registry();
    r->knobs[r->n++] = forma_blink::Knob{name, reinterpret_cast<float*>(&v), 0, L};
}
inline void defineParam(I& v, const char* name, const I& def) {
    v.v = def.v;
    forma_blink::Registry* r = forma_blink::registry();
    r->knobs[r->n++] = forma_blink::Knob{name, 0, reinterpret_cast<int*>(&v), L};
}
}  // namespace forma_simt

// ---- while the kernel compiles, as blink.h's (float, int and bool are lanes) ----------
using namespace forma_simt;
#include <keywords.h>
#define float forma_simt::F
#define int forma_simt::I
#define bool forma_simt::M
#define double FORMA_BLINK_DOUBLES_ARE_UNVERIFIED
