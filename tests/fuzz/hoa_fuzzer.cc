// libFuzzer harness for the HOA reader (compiler/automata/hoa.h): any bytes
// give an automaton or diagnostics, never a crash; an automaton read prints
// back (to_hoa) to text that reads again to the same text.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "compiler/automata/hoa.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  auto src = std::make_shared<const vrpc::SourceFile>("fuzz.hoa", text);
  vrpc::automata::HoaParse p = vrpc::automata::parse_hoa(src);
  if (p.nba.has_value() == p.diags.has_errors()) {
    std::fprintf(stderr, "an automaton and errors, or neither\n");
    std::abort();
  }
  if (!p.nba) return 0;
  std::string once = vrpc::automata::to_hoa(*p.nba, "f");
  vrpc::automata::HoaParse q =
      vrpc::automata::parse_hoa(std::make_shared<const vrpc::SourceFile>("again.hoa", once));
  if (!q.nba || vrpc::automata::to_hoa(*q.nba, "f") != once) {
    std::fprintf(stderr, "HOA round trip changed:\n%s\n", once.c_str());
    std::abort();
  }
  return 0;
}
