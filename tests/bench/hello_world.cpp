// The baseline of scripts/bench_startup.sh: the smallest C++ program that prints a line with
// iostreams, built with the program's flags. Starting any process costs several ms on a
// shared machine; hexaglide's start-up is measured against this.
#include <iostream>

int main() { std::cout << "hello world\n"; }
