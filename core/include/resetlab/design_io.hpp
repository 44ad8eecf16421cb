// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_io.hpp
/// Reading and writing `resetlab.design/1` files (JSON). Unknown keys, wrong types and
/// out-of-range values are errors that name the file, the key and what was expected.
#include <filesystem>
#include <string>

#include "resetlab/design.hpp"

namespace resetlab {

inline constexpr const char* kDesignSchema = "resetlab.design/1";

/// Parses a design from JSON text. `source` names the text in messages (a file name).
/// Throws InputError.
Design parseDesign(const std::string& text, const std::string& source = "design");
/// Reads and parses a design file. Throws InputError (also when the file cannot be read).
Design loadDesign(const std::filesystem::path& path);
/// The JSON text of a design (pretty-printed, stable key order).
std::string serializeDesign(const Design& design);
/// Writes a design atomically: a temporary file in the same folder, flushed, then renamed over
/// `path`. On failure the previous file is untouched and InputError is thrown.
void saveDesign(const Design& design, const std::filesystem::path& path);
/// Writes any text atomically (the mechanism behind saveDesign, used for reports too).
void writeFileAtomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace resetlab
