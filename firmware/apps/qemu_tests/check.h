// A minimal test runner for the semihosting image: checks print "FAIL file:line: expression" and count;
// the image exits with the number of failures (0: all passed).
#pragma once

#include <cstdint>

namespace magav::apps::check {

void Fail(const char* file, int line, const char* what);
void Print(const char* text);
void PrintUnsigned(uint64_t value);
void PrintLine(const char* label, uint64_t value);
uint32_t failures();
uint32_t checks();
void Count();

}  // namespace magav::apps::check

#define MAGAV_CHECK(expression)                                                  \
  do {                                                                           \
    ::magav::apps::check::Count();                                               \
    if (!(expression)) ::magav::apps::check::Fail(__FILE__, __LINE__, #expression); \
  } while (0)
