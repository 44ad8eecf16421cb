// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the measured-FRF reader: any byte string must either parse into a valid MeasuredFrf (at
// least 10 points, frequencies finite, > 0 and strictly increasing, values finite and ≠ 0) that
// survives a serialize → parse round trip bit for bit and interpolates to finite values, or be
// rejected with resetlab::InputError. Anything else (a crash, another exception, a sanitizer
// report) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "resetlab/base/errors.hpp"
#include "resetlab/plant/measured_frf.hpp"

namespace {

bool finite(resetlab::Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

void checkValid(const resetlab::MeasuredFrf& frf) {
  if (frf.omega.size() < resetlab::kMinimumFrfPoints || frf.omega.size() != frf.response.size()) __builtin_trap();
  for (std::size_t i = 0; i < frf.omega.size(); ++i) {
    if (!std::isfinite(frf.omega[i]) || !(frf.omega[i] > 0.0)) __builtin_trap();
    if (i > 0 && !(frf.omega[i] > frf.omega[i - 1])) __builtin_trap();
    if (!finite(frf.response[i]) || frf.response[i] == resetlab::Complex(0.0)) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  resetlab::MeasuredFrf frf;
  try {
    frf = resetlab::parseFrfCsv(text, "fuzz.csv");
  } catch (const resetlab::InputError&) {
    return 0;  // rejected with a message: expected for broken input
  }
  checkValid(frf);
  try {
    const std::string again = resetlab::serializeFrfCsv(frf);
    const resetlab::MeasuredFrf back = resetlab::parseFrfCsv(again, "round-trip.csv");
    if (back.omega != frf.omega || back.response != frf.response) __builtin_trap();
    if (resetlab::serializeFrfCsv(back) != again) __builtin_trap();
    const resetlab::FrfInterpolant p(frf);
    for (std::size_t i = 0; i + 1 < frf.omega.size() && i < 256; ++i) {
      const double between = std::sqrt(frf.omega[i]) * std::sqrt(frf.omega[i + 1]);
      if (!finite(p(frf.omega[i])) || !finite(p(between))) __builtin_trap();
    }
  } catch (const std::exception&) {
    __builtin_trap();  // a valid FRF must write, read back and interpolate without error
  }
  return 0;
}
