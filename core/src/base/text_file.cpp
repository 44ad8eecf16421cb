// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/base/text_file.hpp"

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "resetlab/base/errors.hpp"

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

namespace {

namespace fs = std::filesystem;

// Writes `contents` to a new temporary file next to `path` and returns its name. Throws
// InputError (nothing left behind) if it cannot.
fs::path writeTemporary(const fs::path& path, const std::string& contents) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp-" + std::to_string(rd()));
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(path.string() + ": cannot create a file in " + dir.string() + "; nothing was written");
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(path.string() + ": writing failed (disk full?); the previous file is unchanged");
  }
  return tmp;
}

void removeAll(const std::vector<fs::path>& paths) {
  for (const fs::path& p : paths) {
    std::error_code ec;
    fs::remove(p, ec);
  }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  writeFilesAtomically({{path, contents}});
}

void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<fs::path> temporaries;
  try {
    for (const auto& [path, contents] : files) temporaries.push_back(writeTemporary(path, contents));
  } catch (const InputError&) {
    removeAll(temporaries);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries[i], files[i].first, ec);
    if (ec) {
      removeAll({temporaries.begin() + static_cast<std::ptrdiff_t>(i), temporaries.end()});
      throw InputError(files[i].first.string() + ": cannot replace the file (" + ec.message() +
                       "); the previous file is unchanged");
    }
  }
}

}  // namespace resetlab
