// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Running the resetlab binary from the end-to-end tests, and reading what it wrote.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

struct CommandRun {
  int exitCode = -1;
  std::string out;
};

// Runs resetlab with arguments (shell-quoted by the caller), with `env` (VAR=value …) in front if
// given; stderr goes to `stderrFile`.
inline CommandRun resetlab(const std::string& args, const std::string& stderrFile = "/dev/null", const std::string& env = "") {
  const std::string cmd = (env.empty() ? "" : env + " ") + std::string(RESETLAB_BINARY) + " " + args + " 2>" + stderrFile;
  CommandRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string tempFile(const std::string& name, const std::string& contents) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << contents;
  return path.string();
}

inline std::vector<std::vector<double>> parseCsv(const std::string& text, std::string* header) {
  std::vector<std::vector<double>> rows;
  std::stringstream s(text);
  std::string line;
  std::getline(s, *header);
  while (std::getline(s, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}
