// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/text_file.hpp"

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "resetlab/errors.hpp"

namespace resetlab {

std::string readTextFile(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not " + what);
  // A device or a pipe (/dev/zero, a FIFO) could be read for ever; text files are regular files.
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw InputError(path.string() + ": is not a regular file, so it cannot be " + what);
  constexpr std::uintmax_t kLargest = 256u << 20;
  if (const std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > kLargest)
    throw InputError(path.string() + ": holds " + std::to_string(size >> 20) + " MiB, more than the 256 MiB a text file may hold");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open " + what + " for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": error while reading " + what);
  return text.str();
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp-" + std::to_string(rd()));
  auto cleanupAndThrow = [&](const std::string& what) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(path.string() + ": " + what + "; the previous file is unchanged");
  };
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(path.string() + ": cannot create a file in " + dir.string() + "; nothing was written");
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) cleanupAndThrow("writing failed (disk full?)");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) cleanupAndThrow("cannot replace the file (" + ec.message() + ")");
}

}  // namespace resetlab
