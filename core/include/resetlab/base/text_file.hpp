// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file text_file.hpp
/// The one way ResetLab's core reads and writes its text files (design files, FRF data).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace resetlab {

/// The whole text of a file. `what` names it in messages ("the design file"). Throws InputError
/// naming the path if it is a folder, a device or a pipe, larger than 256 MiB, or cannot be opened
/// or read.
std::string readTextFile(const std::filesystem::path& path, const std::string& what);

/// Writes a text atomically: a temporary file in the same folder, flushed, then renamed over
/// `path`. On failure the previous file is untouched and InputError is thrown.
void writeFileAtomically(const std::filesystem::path& path, const std::string& contents);

/// Writes several files all or none: each to a temporary file in its folder, and only once every
/// one is complete are they renamed over their paths. On failure before the renames nothing is
/// changed, the temporaries are removed and InputError is thrown.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace resetlab
