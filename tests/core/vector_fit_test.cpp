// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/plant/vector_fit.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "synthetic_frf.hpp"

namespace resetlab {
namespace {

// A modal stage: a suspended rigid body and three lightly damped modes,
//   P(s) = Σ_k (1/m_k) / (s² + 2ζ_k ω_k s + ω_k²),
// whose poles are −ζω ± jω√(1 − ζ²) and whose residue at the upper pole is (1/m)/(2j Im p).
struct Mode {
  double hz, zeta, inverseMass;
};
const Mode kModes[] = {{10.0, 0.05, 1.0 / 1.759}, {800.0, 0.01, -1.0 / 0.2}, {2100.0, 0.015, 1.0 / 0.5},
                       {4700.0, 0.02, -1.0 / 0.8}};

PoleResidueModel modalStage() {
  PoleResidueModel m;
  for (const Mode& mode : kModes) {
    const double w = hzToRadPerSec(mode.hz);
    const Complex p(-mode.zeta * w, w * std::sqrt(1.0 - mode.zeta * mode.zeta));
    m.poles.push_back(p);
    m.residues.push_back(mode.inverseMass / Complex(0.0, 2.0 * p.imag()));
  }
  return m;
}

// The model as an FRF response type for sampledFrf.
struct Sampled {
  PoleResidueModel model;
  Complex at(double w) const { return model.at(w); }
};

MeasuredFrf modalData(double noise = 0.0) {
  MeasuredFrf frf = testing::sampledFrf(Sampled{modalStage()}, testing::logspaceHz(1.0, 1.0e4, 2000), 0.0, "modal.csv");
  if (noise > 0.0) testing::addComplexNoise(frf.response, noise, 7);
  return frf;
}

std::vector<Complex> sortedPoles(const PoleResidueModel& m) {
  std::vector<Complex> p = m.allPoles();
  std::sort(p.begin(), p.end(), [](Complex a, Complex b) {
    return std::abs(a) != std::abs(b) ? std::abs(a) < std::abs(b) : a.imag() < b.imag();
  });
  return p;
}

FullOrderFitOptions order(int n) {
  FullOrderFitOptions o;
  o.order = n;
  return o;
}

TEST(VectorFit, TheModalStageResponseIsItsRealisation) {
  // The block-diagonal realisation against the pole–residue sum (two independent evaluations).
  const PoleResidueModel m = modalStage();
  const StateSpace sys = m.stateSpace();
  ASSERT_EQ(sys.order(), 8);
  for (double hz : {1.0, 55.0, 800.0, 3000.0, 1.0e4}) {
    const double w = hzToRadPerSec(hz);
    EXPECT_LT(std::abs(sys.at(w) - m.at(w)) / std::abs(m.at(w)), 1e-12) << hz;
  }
}

TEST(VectorFit, NoiseFreeSamplesOfAnEighthOrderModalStageGiveBackItsPolesAndItsFrf) {
  const MeasuredFrf data = modalData();
  const FullOrderFit fit = fitFullOrderModel(data, 0.0, 50.0, 400.0, order(8));
  ASSERT_EQ(fit.order(), 8);
  const std::vector<Complex> got = sortedPoles(fit.model), truth = sortedPoles(modalStage());
  ASSERT_EQ(got.size(), truth.size());
  for (std::size_t k = 0; k < got.size(); ++k)
    EXPECT_LT(std::abs(got[k] - truth[k]) / std::abs(truth[k]), 1e-6) << "pole " << k << ": " << got[k] << " vs " << truth[k];
  double worst = 0.0;
  for (std::size_t i = 0; i < data.omega.size(); ++i)
    worst = std::max(worst, std::abs(fit.model.at(data.omega[i]) - data.response[i]) / std::abs(data.response[i]));
  EXPECT_LT(worst, 1e-8);
  EXPECT_FALSE(fit.orderChosen);
  EXPECT_EQ(fit.all.points, 2000u);
}

TEST(VectorFit, TheLowestOrderMeetingTheTargetIsChosen) {
  // The three modes above 800 Hz are outside the band, but 800 Hz is near it: the mass-spring-
  // damper alone (order 2) misses 400 Hz by more than 0.5 dB; the full model meets the target.
  FullOrderFitOptions automatic;
  const FullOrderFit fit = fitFullOrderModel(modalData(), 0.0, 50.0, 400.0, automatic);
  EXPECT_TRUE(fit.orderChosen);
  EXPECT_LE(fit.band.magnitudeDb, 0.5);
  EXPECT_LE(fit.band.phaseDeg, phaseTargetDeg(0.5));
  const FullOrderFit lower = fitFullOrderModel(modalData(), 0.0, 50.0, 400.0, order(fit.order() - 2));
  EXPECT_TRUE(lower.band.magnitudeDb > 0.5 || lower.band.phaseDeg > phaseTargetDeg(0.5));
}

TEST(VectorFit, WithOnePercentNoiseTheErrorStaysAtTheNoiseLevelAndEveryPoleIsStable) {
  const double sigma = 0.01;
  const MeasuredFrf noisy = modalData(sigma), clean = modalData();
  const FullOrderFit fit = fitFullOrderModel(noisy, 0.0, 50.0, 400.0, order(8));
  EXPECT_TRUE(fit.model.stable());
  double residual = 0.0, error = 0.0;
  for (std::size_t i = 0; i < noisy.omega.size(); ++i) {
    const Complex g = fit.model.at(noisy.omega[i]);
    residual += std::norm((g - noisy.response[i]) / noisy.response[i]);
    error += std::norm((g - clean.response[i]) / clean.response[i]);
  }
  residual = std::sqrt(residual / 2000.0);
  error = std::sqrt(error / 2000.0);
  // The residual is the noise (RMS σ); the model itself is closer to the truth than the data are.
  EXPECT_GT(residual, 0.9 * sigma);
  EXPECT_LT(residual, 1.1 * sigma);
  EXPECT_LT(error, 0.3 * sigma);
}

TEST(VectorFit, BadOrdersAndTargetsNameTheKey) {
  const MeasuredFrf data = modalData();
  for (int n : {0, -1, kMaxModelOrder + 1}) {
    try {
      (void)fitFullOrderModel(data, 0.0, 50.0, 400.0, order(n));
      ADD_FAILURE() << n;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plant.model_order"), std::string::npos) << e.what();
    }
  }
  for (double t : {0.0, -1.0, std::nan("")}) {
    FullOrderFitOptions o;
    o.targetDb = t;
    try {
      (void)fitFullOrderModel(data, 0.0, 50.0, 400.0, o);
      ADD_FAILURE() << t;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plant.model_error_db"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)vectorFit(data.omega, data.response, std::vector<double>(3, 1.0), 4), InputError);
}

TEST(VectorFit, AnFrfNoOrderFitsNamesTheWorstFrequency) {
  // 1 % noise is about 0.09 dB RMS per point: no model is within 0.02 dB of every point in the band.
  const MeasuredFrf data = modalData(0.01);
  FullOrderFitOptions o;
  o.maxOrder = 10;
  o.targetDb = 0.02;
  try {
    (void)fitFullOrderModel(data, 0.0, 50.0, 400.0, o);
    ADD_FAILURE() << "fitted";
  } catch (const DesignError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no model order up to 10 fits the measured FRF within 0.02 dB"), std::string::npos) << m;
    // "… is off by X dB at F Hz" (or X° at F Hz): F is one of the data's frequencies in the band.
    const std::size_t at = m.rfind(" at "), hz = m.rfind(" Hz");
    ASSERT_TRUE(at != std::string::npos && hz != std::string::npos && hz > at) << m;
    const std::string named = m.substr(at + 4, hz - at - 4);
    bool found = false;
    for (double w : data.omega) {
      const double f = radPerSecToHz(w);
      found |= f >= 50.0 && f <= 400.0 && formatPlain(f) == named;
    }
    EXPECT_TRUE(found) << named << " in " << m;
  }
}

}  // namespace
}  // namespace resetlab
