// The baseline of bench_startup: a C++ hello world, linked as the project's programs are.
#include <cstdio>

int main() { std::puts("hello"); }
