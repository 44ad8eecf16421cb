// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file sha256.hpp
/// SHA-256 (FIPS 180-4), the digest that names a design in reports and exported controllers.
#include <string>
#include <string_view>

namespace resetlab {

/// The SHA-256 of the bytes of `text`, as 64 lowercase hexadecimal digits.
std::string sha256Hex(std::string_view text);

}  // namespace resetlab
