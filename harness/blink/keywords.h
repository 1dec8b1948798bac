// While a kernel compiles (blink.h's scalar build, simt.h's): Blink's own words, and
// what C++ has and a kernel may not use, poisoned by name. keywords_end.h undoes it.
#define kernel struct
#define param public
#define local public
// Foundry's Variable Types name no unsigned type, though a public kernel uses uint
// (obulka random.h, Nuke 12-13): the ports carry uint as int either way, and this keeps
// a port from leaning on the undocumented one.
#define unsigned FORMA_BLINK_HAS_NO_UNSIGNED_TYPE
#define uint FORMA_BLINK_HAS_NO_UNSIGNED_TYPE
// C++ that Foundry's type list and language pages do not give a kernel (F 16.1 Types:
// scalars, vectors, matrices, fixed-size arrays): refused by name where a macro can
// name it. Pointers, lambdas, structs, recursion and unsuffixed double literals, which
// no macro can name, are found in the kernel's tokens first (harness/kernel_check.py).
#define long FORMA_BLINK_HAS_NO_long_TYPE
#define short FORMA_BLINK_HAS_NO_short_TYPE
#define char FORMA_BLINK_HAS_NO_char_TYPE
#define goto FORMA_BLINK_HAS_NO_goto
#define static FORMA_BLINK_HAS_NO_static
#define new FORMA_BLINK_HAS_NO_new
#define delete FORMA_BLINK_HAS_NO_delete
