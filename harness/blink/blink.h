// A strict emulation of Nuke BlinkScript's kernel API, to compile a port's own text as
// C++ and render it without Nuke.
//
// Strict means: only the types and maths functions Foundry documents
// (../shared/docs/targets.md) exist here, so a kernel that uses something Blink lacks
// fails to compile here as it would in Nuke:
//   - no GLSL builtins Blink lacks (fract, mod, mix, step, smoothstep, tanh, ...): no C
//     header is included before the kernel, so nothing leaks in from <math.h>;
//   - no multi-component swizzles: vectors have .x .y .z .w and [i], nothing else;
//   - min/max/clamp take operands of one type: the splat constructor is explicit, so a
//     scalar bound against a vector does not convert;
//   - abs is for int; a float takes fabs;
//   - no unsigned type (`unsigned` is poisoned while the kernel compiles), no doubles.
// What is not emulated: Blink's expression templates (Swizzle<float, N>), which make an
// overload set on float2/float3 ambiguous for an expression argument in Nuke. The back
// end writes its helpers as templates for that reason, as the published port does, and
// harness/kernel_check.py refuses a non-template overload set on vectors of different
// widths before the kernel is compiled, as Nuke would refuse the call.
//
// Integer overflow: Blink's signed arithmetic is assumed to wrap (two's complement);
// the harness compiles with -fwrapv so this emulation does too.
//
// FORMA_BLINK_DOUBLE compiles the same kernel in double precision: `float` is defined
// to `double` while the kernel compiles (float literals keep their float32 values).
#pragma once
#pragma GCC system_header  // warnings are the kernel's own, never this header's
#include <initializer_list>  // a matrix from a braced list (declares that type only)

#ifdef FORMA_BLINK_DOUBLE
typedef double forma_real;
#else
typedef float forma_real;
#endif

namespace forma_blink {

// ---- maths on scalars, through compiler builtins (no header) -------------------------
#ifdef FORMA_BLINK_DOUBLE
#define FORMA_M(fn) __builtin_##fn
#define FORMA_LIBM(fn) __builtin_##fn
#else
#define FORMA_M(fn) __builtin_##fn##f
// libm's inexact functions, called as themselves and never folded: g++ folds a builtin
// pow(x, 2.0f) into x * x and a call on constants into its exact value, where libm's
// answer may differ by an ulp, and the SIMT build (simt.h, a lane at a time) would not
// fold alike; one libm call answers both builds the same. The exact functions (sqrt,
// floor, ceil, round, fabs, fmod) stay builtins: folded or not, they give one value.
#define FORMA_LIBM(fn) forma_libm_##fn##f
extern "C" {
float forma_libm_sinf(float) __asm__("sinf");
float forma_libm_cosf(float) __asm__("cosf");
float forma_libm_tanf(float) __asm__("tanf");
float forma_libm_asinf(float) __asm__("asinf");
float forma_libm_acosf(float) __asm__("acosf");
float forma_libm_atanf(float) __asm__("atanf");
float forma_libm_expf(float) __asm__("expf");
float forma_libm_logf(float) __asm__("logf");
float forma_libm_log2f(float) __asm__("log2f");
float forma_libm_log10f(float) __asm__("log10f");
float forma_libm_atan2f(float, float) __asm__("atan2f");
float forma_libm_powf(float, float) __asm__("powf");
}
#endif

inline forma_real sin(forma_real x) { return FORMA_LIBM(sin)(x); }
inline forma_real cos(forma_real x) { return FORMA_LIBM(cos)(x); }
inline forma_real tan(forma_real x) { return FORMA_LIBM(tan)(x); }
inline forma_real asin(forma_real x) { return FORMA_LIBM(asin)(x); }
inline forma_real acos(forma_real x) { return FORMA_LIBM(acos)(x); }
inline forma_real atan(forma_real x) { return FORMA_LIBM(atan)(x); }
inline forma_real exp(forma_real x) { return FORMA_LIBM(exp)(x); }
inline forma_real log(forma_real x) { return FORMA_LIBM(log)(x); }
inline forma_real log2(forma_real x) { return FORMA_LIBM(log2)(x); }
inline forma_real log10(forma_real x) { return FORMA_LIBM(log10)(x); }
inline forma_real sqrt(forma_real x) { return FORMA_M(sqrt)(x); }
inline forma_real rsqrt(forma_real x) { return forma_real(1) / FORMA_M(sqrt)(x); }
inline forma_real floor(forma_real x) { return FORMA_M(floor)(x); }
inline forma_real ceil(forma_real x) { return FORMA_M(ceil)(x); }
inline forma_real round(forma_real x) { return FORMA_M(round)(x); }
inline forma_real fabs(forma_real x) { return FORMA_M(fabs)(x); }
inline forma_real rcp(forma_real x) { return forma_real(1) / x; }
inline forma_real sign(forma_real x) { return x > 0 ? forma_real(1) : x < 0 ? forma_real(-1) : forma_real(0); }
inline forma_real atan2(forma_real y, forma_real x) { return FORMA_LIBM(atan2)(y, x); }
inline forma_real pow(forma_real x, forma_real y) { return FORMA_LIBM(pow)(x, y); }
inline forma_real fmod(forma_real x, forma_real y) { return FORMA_M(fmod)(x, y); }
// What Blink's min/max give for a NaN is unknown (Foundry says nothing; the Blink
// table's BOUNDS note): these are C++'s std::min/std::max, which give the NaN when it
// is the first operand, so a port leaning on Blink's own would render wrong here.
inline forma_real min(forma_real a, forma_real b) { return b < a ? b : a; }
inline forma_real max(forma_real a, forma_real b) { return a < b ? b : a; }
inline forma_real clamp(forma_real v, forma_real lo, forma_real hi) { return min(max(v, lo), hi); }
inline int abs(int x) { return x < 0 ? -x : x; }
forma_real abs(forma_real) = delete;  // a float takes fabs; C++ would truncate it to int
inline int min(int a, int b) { return b < a ? b : a; }
inline int max(int a, int b) { return a < b ? b : a; }
inline int clamp(int v, int lo, int hi) { return min(max(v, lo), hi); }
#undef FORMA_M
#undef FORMA_LIBM

// ---- vectors: float2..4 and int2..4, components .x .y .z .w and [i] -----------------
template <bool B> struct only_if {};
template <> struct only_if<true> { typedef int type; };
template <class T> struct same { typedef T type; };  // a scalar operand converts, never deduces

template <class T, int N> struct VecData;
template <class T> struct VecData<T, 1> { T x; };  // float1, int1 (F 16.1 Types)
template <class T> struct VecData<T, 2> { T x, y; };
template <class T> struct VecData<T, 3> { T x, y, z; };
template <class T> struct VecData<T, 4> { T x, y, z, w; };

template <class T, int N> struct Vec : VecData<T, N> {
    Vec() : VecData<T, N>() {}
    explicit Vec(T s) { for (int i = 0; i < N; i++) (*this)[i] = s; }  // float3(s); no implicit splat
    template <int M = N, typename only_if<M == 2>::type = 0>
    Vec(T a, T b) { this->x = a; this->y = b; }
    template <int M = N, typename only_if<M == 3>::type = 0>
    Vec(T a, T b, T c) { this->x = a; this->y = b; this->z = c; }
    template <int M = N, typename only_if<M == 4>::type = 0>
    Vec(T a, T b, T c, T d) { this->x = a; this->y = b; this->z = c; this->w = d; }
    T& operator[](int i) { return (&this->x)[i]; }
    const T& operator[](int i) const { return (&this->x)[i]; }
};

#define FORMA_VEC_OP(op)                                                                  \
    template <class T, int N> Vec<T, N> operator op(const Vec<T, N>& a, const Vec<T, N>& b) { \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i] = a[i] op b[i]; return r; }            \
    template <class T, int N> Vec<T, N> operator op(const Vec<T, N>& a, typename same<T>::type b) { \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i] = a[i] op b; return r; }               \
    template <class T, int N> Vec<T, N> operator op(typename same<T>::type a, const Vec<T, N>& b) { \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i] = a op b[i]; return r; }               \
    template <class T, int N> Vec<T, N>& operator op##=(Vec<T, N>& a, const Vec<T, N>& b) {   \
        for (int i = 0; i < N; i++) a[i] op##= b[i]; return a; }                             \
    template <class T, int N> Vec<T, N>& operator op##=(Vec<T, N>& a, typename same<T>::type b) { \
        for (int i = 0; i < N; i++) a[i] op##= b; return a; }
FORMA_VEC_OP(+)
FORMA_VEC_OP(-)
FORMA_VEC_OP(*)
FORMA_VEC_OP(/)
// "Arithmetic and bitwise operators" (F 16.1 Blink Language): on int vectors
FORMA_VEC_OP(%)
FORMA_VEC_OP(&)
FORMA_VEC_OP(|)
FORMA_VEC_OP(^)
FORMA_VEC_OP(<<)
FORMA_VEC_OP(>>)
#undef FORMA_VEC_OP
template <class T, int N> Vec<T, N> operator-(const Vec<T, N>& a) {
    Vec<T, N> r; for (int i = 0; i < N; i++) r[i] = -a[i]; return r; }

// element-wise maths, the documented list
#define FORMA_VEC_FN1(f)                                                                  \
    template <int N> Vec<forma_real, N> f(const Vec<forma_real, N>& v) {                  \
        Vec<forma_real, N> r; for (int i = 0; i < N; i++) r[i] = f(v[i]); return r; }
// the documented maths of one and two operands, listed once (simt.h's lanes use them too)
#define FORMA_BLINK_MATHS1(X) X(sin) X(cos) X(tan) X(asin) X(acos) X(atan) X(exp) X(log) \
    X(log2) X(log10) X(sqrt) X(rsqrt) X(floor) X(ceil) X(round) X(fabs) X(rcp) X(sign)
#define FORMA_BLINK_MATHS2(X) X(atan2) X(pow) X(fmod) X(min) X(max)
FORMA_BLINK_MATHS1(FORMA_VEC_FN1)
#undef FORMA_VEC_FN1
#define FORMA_VEC_FN2(f)                                                                  \
    template <class T, int N> Vec<T, N> f(const Vec<T, N>& a, const Vec<T, N>& b) {       \
        Vec<T, N> r; for (int i = 0; i < N; i++) r[i] = f(a[i], b[i]); return r; }
FORMA_BLINK_MATHS2(FORMA_VEC_FN2)
#undef FORMA_VEC_FN2
template <class T, int N> Vec<T, N> clamp(const Vec<T, N>& v, const Vec<T, N>& lo, const Vec<T, N>& hi) {
    Vec<T, N> r; for (int i = 0; i < N; i++) r[i] = clamp(v[i], lo[i], hi[i]); return r; }
template <int N> forma_real dot(const Vec<forma_real, N>& a, const Vec<forma_real, N>& b) {
    forma_real s = 0; for (int i = 0; i < N; i++) s += a[i] * b[i]; return s; }
template <int N> forma_real length(const Vec<forma_real, N>& v) { return sqrt(dot(v, v)); }
template <int N> Vec<forma_real, N> normalize(const Vec<forma_real, N>& v) { return v / length(v); }
inline Vec<forma_real, 3> cross(const Vec<forma_real, 3>& a, const Vec<forma_real, 3>& b) {
    return Vec<forma_real, 3>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }

typedef Vec<forma_real, 1> float1;
typedef Vec<forma_real, 2> float2;
typedef Vec<forma_real, 3> float3;
typedef Vec<forma_real, 4> float4;
typedef Vec<int, 1> int1;
typedef Vec<int, 2> int2;
typedef Vec<int, 3> int3;
typedef Vec<int, 4> int4;

// float3x3 and float4x4: square and row-major, as the Matrices Specification Kernel
// shows them (F 16.0): built from N*N values or a braced list, read and written as
// m[row][column], setElements(...), setArray(a), transpose() in place. Only that: the
// ports carry GLSL's column-major matrices as columns (lowering/members.py).
template <int N> struct Mat {
    forma_real e[N][N];
    Mat() : e() {}
    Mat(std::initializer_list<forma_real> v) : e() {
        int i = 0;
        for (forma_real x : v) { if (i < N * N) e[i / N][i % N] = x; i++; }
    }
    template <class... T> explicit Mat(forma_real a, T... rest) : Mat({a, forma_real(rest)...}) {
        static_assert(sizeof...(rest) + 1 == N * N, "a matrix takes N*N values");
    }
    template <class... T> void setElements(T... v) {
        static_assert(sizeof...(v) == N * N, "setElements takes N*N values");
        *this = Mat({forma_real(v)...});
    }
    void setArray(const forma_real (&a)[N * N]) { for (int i = 0; i < N * N; i++) e[i / N][i % N] = a[i]; }
    void transpose() {
        for (int r = 0; r < N; r++) for (int c = r + 1; c < N; c++) {
            forma_real t = e[r][c]; e[r][c] = e[c][r]; e[c][r] = t; }
    }
    forma_real* operator[](int row) { return e[row]; }
    const forma_real* operator[](int row) const { return e[row]; }
};
typedef Mat<3> float3x3;
typedef Mat<4> float4x4;

// ---- the kernel API ------------------------------------------------------------------
enum KernelGranularity { ePixelWise, eComponentWise };
enum ImageAccess { eRead, eWrite };
enum AccessPattern { eAccessPoint, eAccessRanged1D, eAccessRanged2D, eAccessRandom };
enum EdgeMethod { eEdgeNone, eEdgeClamped, eEdgeConstant };
template <KernelGranularity G> struct ImageComputationKernel {};
struct Bounds {
    int x1, y1, x2, y2;
    int width() const { return x2 - x1; }
    int height() const { return y2 - y1; }
};
// Only what a port declares exists: the output (eWrite, point access) and inputs read at
// any pixel with the edge clamped (F 15.2 Image Objects, Random Access). Any other
// combination has no definition, so a kernel that declares one does not compile.
template <ImageAccess A, AccessPattern P = eAccessPoint, EdgeMethod E = eEdgeNone> struct Image;
template <> struct Image<eWrite, eAccessPoint, eEdgeNone> {
    Bounds bounds;
    float4* at;  // the pixel process() writes, set by the runner
    float4& operator()() { return *at; }
};
struct InputImage;
// the kernel's inputs in declaration order (Nuke's input order), for the runner to fill
struct Inputs { InputImage* images[16]; int n; };
inline Inputs*& inputs() { static Inputs* r = 0; return r; }
struct InputImage {
    Bounds bounds;
    const float4* data;  // rows bottom-up, as Nuke's
    InputImage() : bounds{0, 0, 0, 0}, data(0) {
        Inputs* r = inputs();
        if (r && r->n < 16) r->images[r->n++] = this;
    }
    InputImage(const InputImage&) = default;  // a thread's copy of the kernel registers nothing
    InputImage& operator=(const InputImage&) = default;
    // eEdgeClamped: a position outside the bounds reads the nearest edge pixel
    float4 operator()(int x, int y) const {
        x = x < bounds.x1 ? bounds.x1 : (x >= bounds.x2 ? bounds.x2 - 1 : x);
        y = y < bounds.y1 ? bounds.y1 : (y >= bounds.y2 ? bounds.y2 - 1 : y);
        return data[(y - bounds.y1) * bounds.width() + (x - bounds.x1)];
    }
};
template <> struct Image<eRead, eAccessRandom, eEdgeClamped> : InputImage {};
// eEdgeNone: Blink leaves a read outside the bounds undefined, so here it stops the run
template <> struct Image<eRead, eAccessRandom, eEdgeNone> : InputImage {
    float4 operator()(int x, int y) const {
        if (x < bounds.x1 || x >= bounds.x2 || y < bounds.y1 || y >= bounds.y2) __builtin_trap();
        return InputImage::operator()(x, y);
    }
};

// defineParam registers each knob, so the runner can set it by name as Nuke would
struct Knob { const char* name; forma_real* f; int* i; int lanes; };  // lanes: simt.h's, else 0
struct Registry { Knob knobs[128]; int n; };
inline Registry*& registry() { static Registry* r = 0; return r; }
inline void defineParam(forma_real& v, const char* name, forma_real def) {
    v = def; Registry* r = registry(); r->knobs[r->n++] = Knob{name, &v, 0}; }
inline void defineParam(int& v, const char* name, int def) {
    v = def; Registry* r = registry(); r->knobs[r->n++] = Knob{name, 0, &v}; }

}  // namespace forma_blink

// ---- while the kernel compiles (not in runner.cpp, which uses the types alone) ---------
#ifndef FORMA_BLINK_API_ONLY
using namespace forma_blink;
#include <keywords.h>
#ifdef FORMA_BLINK_DOUBLE
#define float double
#else
#define double FORMA_BLINK_DOUBLES_ARE_UNVERIFIED
#endif
#endif  // FORMA_BLINK_API_ONLY
