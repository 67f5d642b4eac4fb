#include "check.h"

#include "semihosting.h"

namespace magav::apps::check {
namespace {
uint32_t g_failures = 0;
uint32_t g_checks = 0;
}  // namespace

void Print(const char* text) { semihosting::Write(text); }

void PrintUnsigned(uint64_t value) {
  char digits[24];
  int at = 23;
  digits[at] = '\0';
  do {
    digits[--at] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0 && at > 0);
  Print(&digits[at]);
}

void PrintLine(const char* label, uint64_t value) {
  Print(label);
  PrintUnsigned(value);
  Print("\n");
}

void Fail(const char* file, int line, const char* what) {
  ++g_failures;
  Print("FAIL ");
  Print(file);
  Print(":");
  PrintUnsigned(static_cast<uint64_t>(line));
  Print(": ");
  Print(what);
  Print("\n");
}

uint32_t failures() { return g_failures; }
uint32_t checks() { return g_checks; }
void Count() { ++g_checks; }

}  // namespace magav::apps::check
