// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/measured_frf.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/lti/loop_metrics.hpp"
#include "resetlab/base/text_file.hpp"

namespace resetlab {

namespace {

enum class Columns { ReIm, MagPhase, FrfOutput };

// |P| is kept well inside the range of a double, so that its logarithm, interpolated and raised
// again, never overflows or underflows (±6000 dB is far beyond any stage).
constexpr double kSmallestMagnitude = 1e-300, kLargestMagnitude = 1e300;

bool usableMagnitude(Complex p) {
  const double m = std::abs(p);
  return m >= kSmallestMagnitude && m <= kLargestMagnitude;
}

constexpr const char* kAcceptedHeaders = "hz,re,im or hz,mag_db,phase_deg or hz,re,im,mag_db,phase_deg";

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

// A field as it can be shown in a message: at most 40 characters, control bytes replaced.
std::string shown(std::string_view field) {
  std::string out(field.substr(0, 40));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  if (field.size() > 40) out += "…";
  return "\"" + out + "\"";
}

std::string formatHz(double omega) { return formatNumber(radPerSecToHz(omega), 6); }

class CsvReader {
public:
  explicit CsvReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  double number(std::string_view field, const char* column, int line) const {
    if (field.empty()) fail(line, std::string(column) + " is empty; expected a number");
    std::string_view digits = field;
    if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range)
      fail(line, std::string(column) + " must be a number within the range of a double, got " + shown(field));
    if (ec != std::errc() || end != digits.data() + digits.size())
      fail(line, std::string(column) + " must be a number, got " + shown(field));
    if (!std::isfinite(value)) fail(line, std::string(column) + " must be a finite number, got " + shown(field));
    return value;
  }

  Columns header(std::string_view line, int number) const {
    std::string joined;
    for (std::string_view f : splitFields(line)) {
      if (!joined.empty()) joined += ',';
      for (char c : f) joined += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
    if (joined == "hz,re,im") return Columns::ReIm;
    if (joined == "hz,mag_db,phase_deg") return Columns::MagPhase;
    if (joined == "hz,re,im,mag_db,phase_deg") return Columns::FrfOutput;
    fail(number, std::string("expected the header ") + kAcceptedHeaders + ", got " + shown(line));
  }

private:
  std::string source_;
};

}  // namespace

MeasuredFrf parseFrfCsv(const std::string& text, const std::string& source) {
  const CsvReader reader(source);
  MeasuredFrf frf;
  frf.source = source;
  std::string_view rest(text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // a UTF-8 byte-order mark
  bool haveHeader = false;
  Columns columns = Columns::ReIm;
  std::size_t fieldCount = 0;
  std::string_view previousHz;
  int lineNumber = 0;
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    const std::string_view line = trim(rest.substr(0, newline));
    rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
    ++lineNumber;
    if (line.empty() || line.front() == '#') continue;
    if (!haveHeader) {
      columns = reader.header(line, lineNumber);
      fieldCount = columns == Columns::FrfOutput ? 5 : 3;
      haveHeader = true;
      continue;
    }
    const std::vector<std::string_view> f = splitFields(line);
    if (f.size() != fieldCount)
      reader.fail(lineNumber, "expected " + std::to_string(fieldCount) + " comma-separated fields as in the header, got " +
                                  std::to_string(f.size()));
    const double hz = reader.number(f[0], "hz", lineNumber);
    if (!(hz > 0.0)) reader.fail(lineNumber, "hz must be > 0, got " + std::string(f[0]));
    const double omega = hzToRadPerSec(hz);
    if (!std::isfinite(omega)) reader.fail(lineNumber, "hz is too large to be a frequency, got " + std::string(f[0]));
    if (!frf.omega.empty() && !(omega > frf.omega.back()))
      reader.fail(lineNumber, "hz must be greater than the previous row's " + std::string(previousHz) + " Hz, got " +
                                  std::string(f[0]));
    Complex p;
    if (columns == Columns::MagPhase) {
      const double magDb = reader.number(f[1], "mag_db", lineNumber);
      const double phaseDeg = reader.number(f[2], "phase_deg", lineNumber);
      if (!(magDb >= -6000.0 && magDb <= 6000.0))
        reader.fail(lineNumber, "mag_db must be between -6000 and 6000 dB, got " + std::string(f[1]));
      p = std::polar(fromDb(magDb), degToRad(phaseDeg));
    } else {
      const double re = reader.number(f[1], "re", lineNumber);  // re first: messages in column order
      p = Complex(re, reader.number(f[2], "im", lineNumber));
      if (columns == Columns::FrfOutput) {
        reader.number(f[3], "mag_db", lineNumber);
        reader.number(f[4], "phase_deg", lineNumber);
      }
      if (p == Complex(0.0)) reader.fail(lineNumber, "re and im must not both be 0 (the FRF is interpolated in log|P|)");
      if (!usableMagnitude(p))
        reader.fail(lineNumber, "|re + j·im| must be between 1e-300 and 1e300, got re = " + std::string(f[1]) +
                                    ", im = " + std::string(f[2]));
    }
    frf.omega.push_back(omega);
    frf.response.push_back(p);
    previousHz = f[0];
  }
  if (!haveHeader)
    reader.fail(std::max(lineNumber, 1), std::string("expected the header ") + kAcceptedHeaders + ", got no header row");
  if (frf.omega.size() < kMinimumFrfPoints)
    reader.fail(std::max(lineNumber, 1), "expected at least " + std::to_string(kMinimumFrfPoints) +
                                             " data rows, got " + std::to_string(frf.omega.size()));
  return frf;
}

MeasuredFrf loadFrfCsv(const std::filesystem::path& path) {
  return parseFrfCsv(readTextFile(path, std::string("the FRF file (a CSV file: ") + kAcceptedHeaders + ")"),
                     path.string());
}

namespace {

// The hz whose 2π·hz is exactly ω, if a double near ω/2π has it (always, for an ω that was read
// from a file); otherwise the nearest ω/2π.
double exactHz(double omega) {
  const double hz = radPerSecToHz(omega);
  double up = hz, down = hz;
  for (int step = 0; step < 4; ++step) {
    if (hzToRadPerSec(up) == omega) return up;
    if (hzToRadPerSec(down) == omega) return down;
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, 0.0);
  }
  return hz;
}

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

}  // namespace

std::string serializeFrfCsv(const MeasuredFrf& frf) {
  std::string out = "hz,re,im\n";
  out.reserve(out.size() + 72 * frf.omega.size());
  for (std::size_t i = 0; i < frf.omega.size() && i < frf.response.size(); ++i) {
    appendNumber(out, exactHz(frf.omega[i]));
    out += ',';
    appendNumber(out, frf.response[i].real());
    out += ',';
    appendNumber(out, frf.response[i].imag());
    out += '\n';
  }
  return out;
}

void validate(const MeasuredFrf& frf) {
  const std::string where = frf.source.empty() ? std::string("measured FRF") : frf.source;
  if (frf.omega.size() != frf.response.size())
    throw InputError(where + ": " + std::to_string(frf.omega.size()) + " frequencies but " +
                     std::to_string(frf.response.size()) + " values");
  if (frf.omega.size() < kMinimumFrfPoints)
    throw InputError(where + ": expected at least " + std::to_string(kMinimumFrfPoints) + " points, got " +
                     std::to_string(frf.omega.size()));
  for (std::size_t i = 0; i < frf.omega.size(); ++i) {
    const double w = frf.omega[i];
    if (!std::isfinite(w) || !(w > 0.0) || (i > 0 && !(w > frf.omega[i - 1])))
      throw InputError(where + ": point " + std::to_string(i + 1) +
                       ": frequencies must be finite, > 0 and strictly increasing, got " + formatHz(w) + " Hz");
    if (!usableMagnitude(frf.response[i]))
      throw InputError(where + ": point " + std::to_string(i + 1) + ": |P| must be between 1e-300 and 1e300");
  }
}

FrfInterpolant::FrfInterpolant(const MeasuredFrf& frf)
    : omega_(frf.omega), response_(frf.response), source_(frf.source.empty() ? "measured FRF" : frf.source) {
  validate(frf);
  const std::size_t n = omega_.size();
  logOmega_.resize(n);
  logMagnitude_.resize(n);
  std::vector<Complex> unit(n);  // P/|P|: unwrapping unit phasors cannot overflow
  for (std::size_t i = 0; i < n; ++i) {
    logOmega_[i] = std::log(omega_[i]);
    const double magnitude = std::abs(response_[i]);
    logMagnitude_[i] = std::log(magnitude);
    unit[i] = response_[i] / magnitude;
  }
  phase_ = unwrappedPhase(unit);
}

FrfInterpolant::Bracket FrfInterpolant::bracket(double omega) const {
  if (!covers(omega)) {
    throw DesignError("the measured FRF " + source_ + " covers " + formatHz(omega_.front()) + "–" +
                      formatHz(omega_.back()) + " Hz; " + formatHz(omega) + " Hz is outside it");
  }
  const std::size_t last = omega_.size() - 1;
  if (omega <= omega_.front()) return {0, 0, 0.0};
  if (omega >= omega_.back()) return {last, last, 0.0};
  // First point above ω.
  const auto above = std::upper_bound(omega_.begin(), omega_.end() - 1, omega);
  const std::size_t hi = static_cast<std::size_t>(above - omega_.begin()), lo = hi - 1;
  if (omega == omega_[lo]) return {lo, lo, 0.0};
  const double span = logOmega_[hi] - logOmega_[lo];
  return {lo, hi, span > 0.0 ? (std::log(omega) - logOmega_[lo]) / span : 0.0};
}

Complex FrfInterpolant::operator()(double omega) const {
  const Bracket b = bracket(omega);
  if (b.lo == b.hi) return response_[b.lo];
  if (omega == omega_[b.hi]) return response_[b.hi];
  const double logMagnitude = logMagnitude_[b.lo] + b.t * (logMagnitude_[b.hi] - logMagnitude_[b.lo]);
  const double phase = phase_[b.lo] + b.t * (phase_[b.hi] - phase_[b.lo]);
  return std::polar(std::exp(logMagnitude), phase);
}

double FrfInterpolant::unwrappedPhaseAt(double omega) const {
  const Bracket b = bracket(omega);
  return phase_[b.lo] + b.t * (phase_[b.hi] - phase_[b.lo]);
}

}  // namespace resetlab
