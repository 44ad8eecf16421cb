// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/measured_frf.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "resetlab/base/errors.hpp"
#include "resetlab/plant/plant.hpp"
#include "synthetic_frf.hpp"
#include "test_helpers.hpp"

namespace resetlab {
namespace {

// Ten rows of hz,re,im at 10, 20, …, 100 Hz with P = 1/row + j (any non-zero values will do).
std::string tenRows(const std::string& header = "hz,re,im") {
  std::string text = header + "\n";
  for (int i = 1; i <= 10; ++i) text += std::to_string(10 * i) + "," + std::to_string(1.0 / i) + ",1\n";
  return text;
}

// The text with line `line` (1-based) replaced.
std::string withLine(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  std::size_t start = 0;
  for (int n = 1; start < text.size(); ++n) {
    const std::size_t end = text.find('\n', start);
    out += (n == line ? replacement : text.substr(start, end - start)) + "\n";
    start = end + 1;
  }
  return out;
}

TEST(FrfCsv, ReadsReImRows) {
  const MeasuredFrf frf = parseFrfCsv(tenRows(), "stage.csv");
  ASSERT_EQ(frf.omega.size(), 10u);
  EXPECT_EQ(frf.omega[0], hzToRadPerSec(10.0));
  EXPECT_EQ(frf.omega[9], hzToRadPerSec(100.0));
  EXPECT_EQ(frf.response[1], Complex(0.5, 1.0));
  EXPECT_EQ(frf.source, "stage.csv");
}

TEST(FrfCsv, ReadsMagnitudeAndPhaseRows) {
  // −20 dB at −90° is 0.1·e^{−jπ/2} = −0.1j.
  std::string text = "hz,mag_db,phase_deg\n";
  for (int i = 1; i <= 10; ++i) text += std::to_string(i) + ",-20,-90\n";
  const MeasuredFrf frf = parseFrfCsv(text, "stage.csv");
  ASSERT_EQ(frf.response.size(), 10u);
  EXPECT_NEAR(frf.response[3].real(), 0.0, 1e-16);
  EXPECT_NEAR(frf.response[3].imag(), -0.1, 1e-16);
}

TEST(FrfCsv, ReadsTheFiveColumnsOfResetlabFrfUsingReAndIm) {
  // The mag_db and phase_deg columns disagree with re, im on purpose: re and im are what counts.
  std::string text = "hz,re,im,mag_db,phase_deg\n";
  for (int i = 1; i <= 10; ++i) text += std::to_string(i) + ",3,4,-100,45\n";
  const MeasuredFrf frf = parseFrfCsv(text, "loop.csv");
  EXPECT_EQ(frf.response[0], Complex(3.0, 4.0));
}

TEST(FrfCsv, AcceptsWhitespaceCrlfCommentsAndAByteOrderMark) {
  std::string text = "\xEF\xBB\xBF# measured on rig 2\r\n  HZ , Re , Im  \r\n";
  for (int i = 1; i <= 10; ++i) text += " " + std::to_string(i) + " ,\t+1.5e-3 , -2 \r\n";
  text += "# end\r\n\r\n";
  const MeasuredFrf frf = parseFrfCsv(text, "stage.csv");
  ASSERT_EQ(frf.omega.size(), 10u);
  EXPECT_EQ(frf.response[9], Complex(1.5e-3, -2.0));
}

struct BadInput {
  const char* name;
  std::string text;
  std::string expected;  // the message contains it
};

std::string caseName(const BadInput& c) { return c.name; }
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class FrfCsvRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(FrfCsvRejects, WithFileLineAndExpectation) {
  try {
    parseFrfCsv(GetParam().text, "stage.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expected), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    BadFiles, FrfCsvRejects,
    ::testing::Values(
        BadInput{"Empty", "", "stage.csv:1: expected the header hz,re,im or hz,mag_db,phase_deg"},
        BadInput{"OnlyComments", "# nothing\n\n", "stage.csv:2: expected the header"},
        BadInput{"UnknownHeader", withLine(tenRows(), 1, "hz,real,imag"), "stage.csv:1: expected the header"},
        BadInput{"NotANumber", withLine(tenRows(), 5, "40,abc,1"), "stage.csv:5: re must be a number, got \"abc\""},
        BadInput{"TrailingGarbage", withLine(tenRows(), 5, "40,1.0x,1"), "stage.csv:5: re must be a number, got \"1.0x\""},
        BadInput{"NaN", withLine(tenRows(), 4, "30,nan,1"), "stage.csv:4: re must be a finite number, got \"nan\""},
        BadInput{"Infinity", withLine(tenRows(), 4, "30,1,-inf"), "stage.csv:4: im must be a finite number"},
        BadInput{"Overflow", withLine(tenRows(), 4, "30,1e400,1"), "stage.csv:4: re must be a number within the range"},
        BadInput{"EmptyField", withLine(tenRows(), 3, "20,1,"), "stage.csv:3: im is empty; expected a number"},
        BadInput{"TooFewFields", withLine(tenRows(), 6, "50,1"), "stage.csv:6: expected 3 comma-separated fields"},
        BadInput{"TooManyFields", withLine(tenRows(), 6, "50,1,2,3"), "stage.csv:6: expected 3 comma-separated fields"},
        BadInput{"ZeroHz", withLine(tenRows(), 2, "0,1,1"), "stage.csv:2: hz must be > 0, got 0"},
        BadInput{"NegativeHz", withLine(tenRows(), 2, "-5,1,1"), "stage.csv:2: hz must be > 0, got -5"},
        BadInput{"Decreasing", withLine(withLine(tenRows(), 6, "120,1,1"), 7, "118,1,1"),
                 "stage.csv:7: hz must be greater than the previous row's 120 Hz, got 118"},
        BadInput{"Repeated", withLine(tenRows(), 3, "10,1,1"),
                 "stage.csv:3: hz must be greater than the previous row's 10 Hz, got 10"},
        BadInput{"HugeHz", withLine(tenRows(), 11, "1e308,1,1"), "stage.csv:11: hz is too large"},
        BadInput{"ZeroResponse", withLine(tenRows(), 8, "70,0,0"), "stage.csv:8: re and im must not both be 0"},
        BadInput{"OverflowingMagnitude", "hz,mag_db,phase_deg\n1,7000,0\n",
                 "stage.csv:2: mag_db must be between -6000 and 6000 dB, got 7000"},
        BadInput{"TinyResponse", withLine(tenRows(), 8, "70,1e-310,0"), "stage.csv:8: |re + j·im| must be between"},
        BadInput{"FewerThanTenRows", withLine(tenRows(), 11, "# the last row is gone"),
                 "stage.csv:11: expected at least 10 data rows, got 9"},
        BadInput{"FiveColumnsNeedNumbersEverywhere", "hz,re,im,mag_db,phase_deg\n1,1,1,,\n",
                 "stage.csv:2: mag_db is empty; expected a number"}),
    testing::CaseNames());

TEST(FrfCsv, MissingFileNamesThePath) {
  try {
    loadFrfCsv("/nonexistent/stage.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/stage.csv: cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadFrfCsv(std::filesystem::temp_directory_path()), InputError);
}

TEST(FrfCsv, LoadsAFileAndNamesItInMessages) {
  const auto path = std::filesystem::temp_directory_path() / "resetlab_frf_test_stage.csv";
  { std::ofstream(path) << withLine(tenRows(), 4, "30,x,1"); }
  try {
    loadFrfCsv(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":4: re must be a number"), std::string::npos) << e.what();
  }
  { std::ofstream(path) << tenRows(); }
  EXPECT_EQ(loadFrfCsv(path).omega.size(), 10u);
  std::filesystem::remove(path);
}

TEST(FrfCsv, SerializeThenParseIsExact) {
  // Awkward frequencies and values, including ones whose hz → ω → hz conversion is not the
  // identity in floating point.
  MeasuredFrf frf;
  frf.source = "round-trip";
  const std::vector<double> hz = testing::logspaceHz(0.1234567, 98765.4321, 1000);
  for (std::size_t i = 0; i < hz.size(); ++i) {
    frf.omega.push_back(hzToRadPerSec(hz[i]));
    frf.response.emplace_back(std::cos(0.37 * static_cast<double>(i)) * 1e-7, -1.0 / (1.0 + static_cast<double>(i)));
  }
  const MeasuredFrf back = parseFrfCsv(serializeFrfCsv(frf), "round-trip");
  ASSERT_EQ(back.omega.size(), frf.omega.size());
  for (std::size_t i = 0; i < frf.omega.size(); ++i) {
    ASSERT_EQ(back.omega[i], frf.omega[i]) << "row " << i;
    ASSERT_EQ(back.response[i], frf.response[i]) << "row " << i;
  }
  // And a file read back from its own serialisation is unchanged as text.
  const std::string text = serializeFrfCsv(back);
  EXPECT_EQ(serializeFrfCsv(parseFrfCsv(text, "again")), text);
}

TEST(FrfCsv, ValidateRejectsAnInconsistentFrfBuiltInCode) {
  MeasuredFrf frf = parseFrfCsv(tenRows(), "code");
  frf.response.pop_back();
  EXPECT_THROW(validate(frf), InputError);
  frf = parseFrfCsv(tenRows(), "code");
  std::swap(frf.omega[2], frf.omega[3]);
  EXPECT_THROW(FrfInterpolant{frf}, InputError);
}

TEST(FrfInterpolation, ReturnsTheDataExactlyAtTheDataPoints) {
  const MeasuredFrf frf = testing::sampledFrf(defaultStage().transferFunction(), testing::logspaceHz(1.0, 1e4, 300));
  const FrfInterpolant p(frf);
  for (std::size_t i = 0; i < frf.omega.size(); ++i) ASSERT_EQ(p(frf.omega[i]), frf.response[i]) << "point " << i;
}

TEST(FrfInterpolation, IsExactForAPowerLaw) {
  // K (jω)^ν has log|P| = log K + ν log ω and phase νπ/2: both linear in log ω, so the rule of
  // DESIGN §3.12 reproduces it between points, however sparse.
  struct PowerLaw {
    Complex at(double w) const { return 3.0 * std::pow(Complex(0.0, w), -1.7); }
  };
  const FrfInterpolant p(testing::sampledFrf(PowerLaw{}, testing::logspaceHz(1.0, 1e4, 10)));
  for (double w : logspace(hzToRadPerSec(1.0), hzToRadPerSec(1e4), 777))
    ASSERT_TRUE(testing::complexNear(p(w), PowerLaw{}.at(w), 1e-12)) << "at " << w << " rad/s";
}

TEST(FrfInterpolation, ErrorOnADenseMassSpringDamperIsWithinTheInterpolationBound) {
  // g(u) = ln P(j e^u) is interpolated linearly in u = ln ω with step h; the remainder of linear
  // interpolation bounds |g − ĝ| by (h²/8)·√2·max|g''| on the segment (real and imaginary parts
  // apart). For P = 1/D, D = ms² + cs + k, s = j e^u (ds/du = s):
  //   g'' = −(4ms² + cs)/D + (s(2ms + c)/D)².
  const MassSpringDamper m = defaultStage();
  const TransferFunction g = m.transferFunction();
  const MeasuredFrf frf = testing::sampledFrf(g, testing::logspaceHz(1.0, 1e4, 2000));
  const FrfInterpolant p(frf);
  const auto secondDerivative = [&](double w) {
    const Complex s(0.0, w), d = m.mass * s * s + m.damping * s + m.stiffness;
    const Complex first = s * (2.0 * m.mass * s + m.damping) / d;
    return std::abs(-(4.0 * m.mass * s * s + m.damping * s) / d + first * first);
  };
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < frf.omega.size(); ++i) {
    const double a = frf.omega[i], b = frf.omega[i + 1], h = std::log(b / a);
    double curvature = 0.0;
    for (int k = 0; k <= 16; ++k) curvature = std::max(curvature, secondDerivative(a * std::exp(h * k / 16.0)));
    const double bound = 1.05 * h * h / 8.0 * std::sqrt(2.0) * curvature;
    for (double t : {0.25, 0.5, 0.75}) {
      const double w = a * std::exp(h * t);
      const double error = std::abs(std::log(p(w) / g.at(w)));
      ASSERT_LE(error, bound) << "at " << radPerSecToHz(w) << " Hz";
      worst = std::max(worst, error);
    }
  }
  // On 2000 points over four decades the worst relative error, at the ζ = 0.02 resonance, is
  // below 1 %; away from it far smaller.
  EXPECT_LT(worst, 0.01);
}

TEST(FrfInterpolation, NeverExtrapolates) {
  const FrfInterpolant p(testing::sampledFrf(defaultStage().transferFunction(), testing::logspaceHz(1.0, 1e4, 50),
                                             0.0, "stage.csv"));
  EXPECT_NO_THROW(p(hzToRadPerSec(1.0)));
  EXPECT_NO_THROW(p(hzToRadPerSec(1e4)));
  try {
    p(hzToRadPerSec(12000.0));
    FAIL() << "extrapolated";
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("covers 1–10000 Hz; 12000 Hz is outside it"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stage.csv"), std::string::npos) << e.what();
  }
  EXPECT_THROW(p(hzToRadPerSec(0.999)), DesignError);
  // Rounding at the ends (a relative 1e-12) is not extrapolation.
  EXPECT_EQ(p(hzToRadPerSec(1e4) * (1.0 + 1e-13)), p(hzToRadPerSec(1e4)));
  EXPECT_FALSE(p.covers(hzToRadPerSec(0.5)));
}

TEST(FrfInterpolation, ADelayAddsExactlyMinusOmegaTau) {
  const FrfInterpolant p(testing::sampledFrf(defaultStage().transferFunction(), testing::logspaceHz(1.0, 1e4, 200)));
  const double tau = 1e-4;
  for (double hz : {1.0, 55.5, 150.0, 1234.5, 4999.0}) {
    const double w = hzToRadPerSec(hz);
    const Complex ratio = p.at(w, tau) / p(w);
    EXPECT_NEAR(std::abs(ratio), 1.0, 1e-15);
    // −ωτ up to a whole number of turns.
    EXPECT_NEAR(std::remainder(std::arg(ratio) + w * tau, 2.0 * kPi), 0.0, 1e-12) << hz << " Hz";
    EXPECT_EQ(delayFactor(w, tau), std::polar(1.0, -w * tau));
  }
}

}  // namespace
}  // namespace resetlab
