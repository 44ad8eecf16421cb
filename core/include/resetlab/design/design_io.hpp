// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file design_io.hpp
/// Reading and writing `resetlab.design/1` files (JSON). Unknown keys, wrong types and
/// out-of-range values are errors that name the file, the key and what was expected.
#include <filesystem>
#include <string>

#include "resetlab/design/design.hpp"
#include "resetlab/base/text_file.hpp"

namespace resetlab {

inline constexpr const char* kDesignSchema = "resetlab.design/1";

/// A design with the text it was read from: the text's SHA-256 identifies the design in reports
/// and exports, and `origin` names where it came from.
struct DesignSource {
  Design design;
  std::string text;    ///< the design file's text
  std::string origin;  ///< the file name, or "built-in paper design"
};

/// Parses a design from JSON text. `source` names the text in messages (a file name). A design
/// without `controllers` gets the paper's three (PID, Reset PID A and B). A plant's FRF file
/// (`plant.file`) is read relative to `baseDir` (the design file's directory; empty: the working
/// directory); the design keeps its absolute path. Throws InputError.
Design parseDesign(const std::string& text, const std::string& source = "design",
                   const std::filesystem::path& baseDir = {});
/// Reads a design file once and parses it. Throws InputError (also when the file cannot be read).
DesignSource readDesignFile(const std::filesystem::path& path);
/// readDesignFile(path).design.
Design loadDesign(const std::filesystem::path& path);

/// The text of the built-in paper design file (resources/examples/paper_design.json).
const char* paperDesignJson();
/// The paper's design, parsed from paperDesignJson().
Design paperDesign();
/// The paper's design with its text, origin "built-in paper design".
DesignSource paperDesignSource();
/// The JSON text of a design (pretty-printed, stable key order). A plant's FRF file is written
/// relative to `relativeTo` (the directory the design is saved in), or as stored if empty.
std::string serializeDesign(const Design& design, const std::filesystem::path& relativeTo = {});
/// Writes a design atomically (writeFileAtomically, text_file.hpp), its FRF file named relative
/// to the design's directory: on failure the previous file is untouched and InputError is thrown.
void saveDesign(const Design& design, const std::filesystem::path& path);

}  // namespace resetlab
