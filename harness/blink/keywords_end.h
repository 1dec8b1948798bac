// After the kernel (runner.h, simt_runner.h): keywords.h's words, and the types a build
// defined for the kernel, C++'s own again.
#pragma GCC system_header
#undef kernel
#undef param
#undef local
#undef unsigned
#undef uint
#undef float
#undef int
#undef bool
#undef double
#undef long
#undef short
#undef char
#undef goto
#undef static
#undef new
#undef delete
