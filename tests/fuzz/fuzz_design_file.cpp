// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the design-file loader: any byte string must either parse into a design that passes
// validation, or be rejected with resetlab::InputError. Anything else (a crash, another exception,
// a sanitizer report) is a bug. A design that parses must also survive a save → load round trip.
#include <cstddef>
#include <cstdint>
#include <string>

#include "resetlab/design/design_io.hpp"
#include "resetlab/base/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const resetlab::Design d = resetlab::parseDesign(text, "fuzz.json");
    const std::string again = resetlab::serializeDesign(d);
    const resetlab::Design back = resetlab::parseDesign(again, "round-trip.json");
    if (resetlab::serializeDesign(back) != again) __builtin_trap();
  } catch (const resetlab::InputError&) {
    // rejected with a message: expected for broken input
  }
  return 0;
}
