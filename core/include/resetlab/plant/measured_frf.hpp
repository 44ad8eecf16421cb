// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file measured_frf.hpp
/// A measured stage frequency response P(jω) as a list of points, DESIGN §3.12: reading and writing
/// the CSV file, interpolating between points, and the plant delay.
///
/// File format (Hz at the edge, rad/s inside): a CSV text with one header row, then one row per
/// frequency. Accepted headers:
///   - `hz,re,im`                      P = re + j·im;
///   - `hz,mag_db,phase_deg`           P = 10^(mag_db/20)·e^{j·phase_deg·π/180};
///   - `hz,re,im,mag_db,phase_deg`     the output of `resetlab frf`: re and im are used, the last
///                                     two columns must be numbers but are not read.
/// Fields may be surrounded by spaces or tabs; lines may end in LF or CRLF. Blank lines and lines
/// whose first non-blank character is `#` are comments and are skipped anywhere in the file.
/// Frequencies must be > 0 and strictly increasing, every value a finite number,
/// 1e-300 ≤ |P| ≤ 1e300 (mag_db within ±6000 dB), and there must be at least 10 rows.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "resetlab/base/units.hpp"

namespace resetlab {

/// The fewest points a measured FRF may have.
inline constexpr std::size_t kMinimumFrfPoints = 10;

/// A measured frequency response: P(jω_i) at strictly increasing ω_i > 0 (rad/s).
struct MeasuredFrf {
  std::vector<double> omega;      ///< ω_i, rad/s, > 0, strictly increasing
  std::vector<Complex> response;  ///< P(jω_i), 1e-300 ≤ |P| ≤ 1e300
  std::string source;             ///< where the data came from (a file name), for messages
};

/// Parses FRF CSV text (format above). `source` names the text in messages. Throws InputError
/// naming the source, the line and what was expected, e.g.
/// "stage.csv:17: hz must be greater than the previous row's 120 Hz, got 118".
MeasuredFrf parseFrfCsv(const std::string& text, const std::string& source);

/// Reads and parses an FRF CSV file. Throws InputError if the file cannot be read or is invalid.
MeasuredFrf loadFrfCsv(const std::filesystem::path& path);

/// Writes `hz,re,im` with 17 significant digits. An FRF read by parseFrfCsv reads back bit for
/// bit: each frequency is written as an hz whose 2π·hz is exactly the stored ω. (An ω that no
/// double hz reaches — possible only for an FRF built in code — reads back within one ulp.)
std::string serializeFrfCsv(const MeasuredFrf& frf);

/// Throws InputError (naming frf.source) unless the FRF is as parseFrfCsv returns it: equal
/// lengths, at least kMinimumFrfPoints, ω finite, > 0 and strictly increasing, 1e-300 ≤ |P| ≤ 1e300.
void validate(const MeasuredFrf& frf);

/// The transport-delay factor e^{−jωτ} (ω in rad/s, τ in s): a delay keeps |P| and adds −ωτ to
/// the phase.
inline Complex delayFactor(double omega, double delaySeconds) {
  return std::polar(1.0, -omega * delaySeconds);
}

/// P(jω) between the points of a measured FRF, DESIGN §3.12: log|P| and the unwrapped phase are
/// linear in log ω between neighbouring points; at a data point the stored value is returned
/// exactly. Never extrapolates. Construction is O(n); each evaluation is a binary search,
/// O(log n), with no allocation, and is safe to call from several threads at once.
class FrfInterpolant {
public:
  /// Precomputes log ω, log|P| and the unwrapped phase. Throws InputError for an invalid FRF
  /// (see validate). The phase is unwrapped point to point, so the data must sample P densely
  /// enough that its phase moves by less than 180° between neighbouring points.
  explicit FrfInterpolant(const MeasuredFrf& frf);

  /// P(jω), ω in rad/s. Throws DesignError if ω lies outside [first, last] of the data, naming ω
  /// and the range in Hz: "the measured FRF covers 1–10000 Hz; 12000 Hz is outside it". The ends
  /// are inside, and so is ω within a relative 10⁻¹² of an end (it takes the end's value), so that
  /// a grid computed in floating point from the data's range does not fall off it by rounding.
  Complex operator()(double omega) const;
  /// The phase of P(jω), rad, continuous from the first data point (the unwrapped phase of the
  /// points, interpolated as operator() does). Throws as operator().
  double unwrappedPhaseAt(double omega) const;
  /// P(jω)·e^{−jωτ}: the measured plant with an extra transport delay τ (s).
  Complex at(double omega, double delaySeconds = 0.0) const {
    return (*this)(omega) * delayFactor(omega, delaySeconds);
  }

  /// ω (rad/s) is inside the data, with the end tolerance of operator().
  bool covers(double omega) const {
    return omega >= omega_.front() * (1.0 - kEndTolerance) && omega <= omega_.back() * (1.0 + kEndTolerance);
  }
  double lowest() const { return omega_.front(); }   ///< first ω of the data, rad/s
  double highest() const { return omega_.back(); }   ///< last ω of the data, rad/s
  const std::vector<double>& omega() const { return omega_; }
  /// The unwrapped phase at the data points, rad (the first is the principal value).
  const std::vector<double>& phase() const { return phase_; }

private:
  static constexpr double kEndTolerance = 1e-12;
  /// The points around ω and where ω lies between them in log ω (lo == hi at a point or an end).
  struct Bracket {
    std::size_t lo, hi;
    double t;
  };
  Bracket bracket(double omega) const;
  std::vector<double> omega_;
  std::vector<Complex> response_;
  std::vector<double> logOmega_;
  std::vector<double> logMagnitude_;
  std::vector<double> phase_;
  std::string source_;
};

}  // namespace resetlab
