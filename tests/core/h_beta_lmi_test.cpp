// SPDX-License-Identifier: GPL-3.0-or-later
// The multi-state H_β LMI (h_beta_lmi.hpp, DESIGN §3.19) against independent oracles: the hand
// derived β interval of a first-order loop, today's β-interval test (a frequency sweep, not an
// SDP) on every shipped design, and for two reset states a brute-force frequency-domain check of
// H_β(jω) + H_β(jω)* ≻ 0 over a grid of β and P_ρ.
#include "resetlab/stability/h_beta_lmi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "resetlab/base/errors.hpp"
#include "resetlab/design/design_io.hpp"
#include "resetlab/lti/pade.hpp"
#include "resetlab/lti/state_space.hpp"
#include "resetlab/plant/plant.hpp"
#include "resetlab/stability/stage_stability.hpp"
#include "resetlab/structures/structures.hpp"
#include "resetlab/study/study.hpp"
#include "synthetic_frf.hpp"

namespace resetlab {
namespace {

using Eigen::MatrixXd;

TEST(HBetaLmi, FirstOrderLoopIsCertifiedWithBetaInTheHandDerivedInterval) {
  // FORE 1/(s+1) reset to 0 on P = 1/(s+1): Re H_β(jω) > 0 ∀ω ⟺ β ∈ (−1, 1) (stability_test.cpp).
  Controller c;
  c.resetElement = gfore(1.0, 0.0);
  c.linearPart = tf({1.0}, {1.0});
  const HBetaLmi r = hBetaLmi(c, tf({1.0}, {1.0, 1.0}));
  ASSERT_EQ(r.verdict, HBetaVerdict::Certified) << r.reason << " / " << r.solverStatus;
  ASSERT_EQ(r.beta.size(), 1);
  EXPECT_GT(r.beta(0), -1.0);
  EXPECT_LT(r.beta(0), 1.0);
  ASSERT_TRUE(r.margin);
  EXPECT_GT(*r.margin, 0.0);
  EXPECT_NEAR(r.pRho(0, 0), 1.0, 1e-12);
  // The certificate itself: P ≻ 0, A_clᵀP + PA_cl ≺ 0, P's reset column [P_ρ; C_pᵀβ].
  const HBetaSystem s = hBetaSystem(c, tf({1.0}, {1.0, 1.0}));
  Eigen::SelfAdjointEigenSolver<MatrixXd> p(r.p), q(s.aCl.transpose() * r.p + r.p * s.aCl);
  EXPECT_GT(p.eigenvalues().minCoeff(), 0.0);
  EXPECT_LT(q.eigenvalues().maxCoeff(), 0.0);
  EXPECT_NEAR(r.p(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(r.p(1, 0), r.beta(0) * s.c1(0, 1), 1e-12);
}

TEST(HBetaLmi, UnstableClosedLoopIsRefutedWithoutTheSolver) {
  // FORE 1/(s+1), Σ_nr = 0.1 on P = 1/(s−1): (s+1)(s−1) + 0.1 has a root at +0.95, no P ≻ 0 exists.
  Controller c;
  c.resetElement = gfore(1.0, 0.0);
  c.linearPart = tf({0.1}, {1.0});
  const HBetaLmi r = hBetaLmi(c, tf({1.0}, {1.0, -1.0}));
  EXPECT_EQ(r.verdict, HBetaVerdict::NotCertified);
  EXPECT_TRUE(r.solverStatus.empty());
  EXPECT_NE(r.reason.find("A_cl has a pole"), std::string::npos) << r.reason;
}

TEST(HBetaLmi, SolverFailureIsUndecidedWithTheSolversStatus) {
  Controller c;
  c.resetElement = gfore(1.0, 0.0);
  c.linearPart = tf({1.0}, {1.0});
  HBetaLmiOptions o;
  o.maxIterations = 1;
  const HBetaLmi r = hBetaLmi(c, tf({1.0}, {1.0, 1.0}), o);
  EXPECT_EQ(r.verdict, HBetaVerdict::Undecided) << r.reason;
  EXPECT_NE(r.solverStatus.find("iteration limit"), std::string::npos) << r.solverStatus;
  EXPECT_NE(r.reason.find(r.solverStatus), std::string::npos) << r.reason;
  EXPECT_EQ(r.beta.size(), 0);
}

TEST(HBetaLmi, BadSystemsNameWhatIsWrong) {
  HBetaSystem s = hBetaSystem(gfore(1.0, 0.0), ss(tf({1.0}, {1.0, 1.0})));
  s.c1(0, 0) = 1.0;  // the reset surface may not weigh the reset state
  try {
    hBetaLmi(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reset surface"), std::string::npos) << e.what();
  }
  s = hBetaSystem(gfore(1.0, 0.0), ss(tf({1.0}, {1.0, 1.0})));
  s.b0(0, 0) = 2.0;
  EXPECT_THROW(hBetaLmi(s), InputError);
}

// Every shipped design with a parametric stage and no delay: on each controller with one reset
// state, the LMI certifies exactly when the β-interval test does, with β inside the interval.
TEST(HBetaLmi, OneResetStateAgreesWithTheBetaIntervalOnEveryShippedDesign) {
  int compared = 0, certified = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RESETLAB_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "examples.json") continue;
    const Design design = loadDesign(entry.path());
    const auto study = runStudy(design);
    if (!study->plant.model() || study->plant.delay() != 0.0) continue;
    for (const ControllerResult& c : study->controllers) {
      if (!c.ok() || !c.controller.resetElement || c.controller.resetElement->resetStateCount() != 1) continue;
      const std::string what = entry.path().filename().string() + " " + c.spec.name;
      HBetaLmi lmi;
      try {
        lmi = hBetaLmi(c.controller, *study->plant.model());
      } catch (const InputError& e) {  // the interval test does not apply either
        EXPECT_EQ(c.stability.hBeta == HBetaVerdict::Certified, false) << what << ": " << e.what();
        continue;
      }
      ++compared;
      EXPECT_NE(lmi.verdict, HBetaVerdict::Undecided) << what << ": " << lmi.reason;
      EXPECT_EQ(lmi.verdict == HBetaVerdict::Certified, c.stability.hBeta == HBetaVerdict::Certified)
          << what << ": LMI " << lmi.reason << "; interval " << c.stability.reason;
      if (lmi.verdict == HBetaVerdict::Certified && c.stability.betaInterval) {
        ++certified;
        EXPECT_GT(lmi.beta(0), c.stability.betaInterval->first) << what;
        EXPECT_LT(lmi.beta(0), c.stability.betaInterval->second) << what;
      }
    }
  }
  EXPECT_GE(compared, 10);
  EXPECT_GE(certified, 1);  // the tuned Reset PID B of h_beta_tuned_design.json
}

}  // namespace
}  // namespace resetlab

namespace resetlab {
namespace {

using Eigen::MatrixXd;
using Eigen::MatrixXcd;

// Brute force for two reset states: H_β(s) = (βc₁ + P_ρE_Iᵀ)(sI − A_cl)⁻¹E_I is strictly positive
// real for some β on a grid and P_ρ = [1 p; p q] on a grid when H_β(jω) + H_β(jω)* ≻ 0 on a dense
// grid of ω (and ω = 0), and −sym(C A_cl E_I) ≻ 0 (the ω → ∞ limit of ω²(H + H*)).
bool bruteForceCertifies(const HBetaSystem& s) {
  const Eigen::Index n = s.aCl.rows();
  Eigen::VectorXcd ev = s.aCl.eigenvalues();
  if (ev.real().maxCoeff() >= 0.0) return false;
  double lo = 1e300, hi = 0.0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    lo = std::min(lo, std::abs(ev(i)));
    hi = std::max(hi, std::abs(ev(i)));
  }
  std::vector<MatrixXcd> x;  // (jωI − A)⁻¹E_I
  x.push_back(MatrixXcd((-s.aCl).cast<std::complex<double>>().partialPivLu().solve(s.b0.cast<std::complex<double>>())));
  const int points = 600;
  for (int k = 0; k < points; ++k) {
    const double w = lo * 1e-3 * std::pow(hi / lo * 1e6, k / double(points - 1));
    MatrixXcd m = (-s.aCl).cast<std::complex<double>>();
    m.diagonal().array() += std::complex<double>(0.0, w);
    x.push_back(m.partialPivLu().solve(s.b0.cast<std::complex<double>>()));
  }
  const MatrixXd cab = s.aCl * s.b0;
  std::vector<double> betas, ps, qs;
  for (int k = -48; k <= 48; ++k) betas.push_back(std::sinh(k / 8.0) * 2.0);  // ±800, steps of 0.25 near 0
  for (int k = -6; k <= 6; ++k) ps.push_back(k / 7.0);
  for (int k = -6; k <= 6; ++k) qs.push_back(std::pow(4.0, k / 2.0));
  // Scale β by the size of c₁, so the grid covers the β that matter in the system's units.
  const double c1Scale = s.c1.norm() > 0.0 ? 1.0 / s.c1.norm() : 1.0;
  for (double q : qs)
    for (double pf : ps) {
      MatrixXd rho(2, 2);
      const double p = pf * std::sqrt(q);
      rho << 1.0, p, p, q;
      for (double b1 : betas)
        for (double b2 : betas) {
          MatrixXd c = MatrixXd::Zero(2, n);
          for (int k = 0; k < 2; ++k)
            for (int l = 0; l < 2; ++l)
              for (Eigen::Index i = 0; i < n; ++i) c(k, i) += rho(k, l) * s.b0(i, l);
          c.row(0) += b1 * c1Scale * s.c1.row(0);
          c.row(1) += b2 * c1Scale * s.c1.row(0);
          const MatrixXd limit = -(c * cab + (c * cab).transpose());
          if (Eigen::SelfAdjointEigenSolver<MatrixXd>(limit).eigenvalues().minCoeff() <= 0.0) continue;
          bool ok = true;
          for (const MatrixXcd& xi : x) {
            const MatrixXcd h = c.cast<std::complex<double>>() * xi;
            const MatrixXcd herm = h + h.adjoint();
            if (Eigen::SelfAdjointEigenSolver<MatrixXcd>(herm).eigenvalues().minCoeff() <= 0.0) {
              ok = false;
              break;
            }
          }
          if (ok) return true;
        }
    }
  return false;
}

// A SORE ω_n²/(s² + 2ζω_n s + ω_n²), both states reset by γ: x = [x₁; ẋ₁/ω_n], u = x₁.
ResetElement sore(double wn, double zeta, double gamma) {
  MatrixXd a(2, 2), b(2, 1), c(1, 2), d = MatrixXd::Zero(1, 1);
  a << 0.0, wn, -wn, -2.0 * zeta * wn;
  b << 0.0, wn;
  c << 1.0, 0.0;
  return resetElement(a, b, c, d, gamma * MatrixXd::Identity(2, 2));
}

struct TwoStateCase {
  const char* name;
  ResetElement element;
  TransferFunction post, plant;
};

TEST(HBetaLmi, TwoResetStatesAgreeWithABruteForceFrequencyCheck) {
  Eigen::MatrixXd a(2, 2), b(2, 1), c(1, 2), d(1, 1), rho(2, 2);
  a << -1.0, 0.0, 0.0, -2.0;
  b << 1.0, 1.0;
  c << 1.0, 1.0;
  d << 0.0;
  rho << 0.0, 0.0, 0.0, 0.0;
  // Certified and refuted cases; the last is refuted by the SDP itself (A_cl is Hurwitz).
  const std::vector<TwoStateCase> cases{
      {"two GFOREs on 1/(s+1)", resetElement(a, b, c, d, rho), tf({1.0}, {1.0}), tf({1.0}, {1.0, 1.0})},
      {"SORE ω_n = 1, ζ = 0.7 on 2/(s+1)²", sore(1.0, 0.7, 0.0), tf({2.0}, {1.0}), tf({1.0}, {1.0, 2.0, 1.0})},
      {"SORE ω_n = 1, ζ = 1 on 0.2/(s(s+1))", sore(1.0, 1.0, 0.0), tf({0.2}, {1.0}), tf({1.0}, {1.0, 1.0, 0.0})},
      {"SORE ω_n = 1, ζ = 0.7 on 0.8/(s² + 0.1s + 4)", sore(1.0, 0.7, 0.0), tf({0.2}, {1.0}), tf({4.0}, {1.0, 0.1, 4.0})},
  };
  int certified = 0, refuted = 0;
  for (const TwoStateCase& k : cases) {
    Controller ctl;
    ctl.resetElement = k.element;
    ctl.linearPart = k.post;
    const HBetaSystem s = hBetaSystem(ctl, k.plant);
    const HBetaLmi lmi = hBetaLmi(s);
    ASSERT_NE(lmi.verdict, HBetaVerdict::Undecided) << k.name << ": " << lmi.reason;
    EXPECT_EQ(lmi.verdict == HBetaVerdict::Certified, bruteForceCertifies(s)) << k.name << ": " << lmi.reason;
    (lmi.verdict == HBetaVerdict::Certified ? certified : refuted) += 1;
  }
  EXPECT_EQ(certified, 3);
  EXPECT_EQ(refuted, 1);
  Controller lastController;
  lastController.resetElement = cases.back().element;
  lastController.linearPart = cases.back().post;
  const HBetaLmi last = hBetaLmi(hBetaSystem(lastController, cases.back().plant));
  EXPECT_FALSE(last.solverStatus.empty());
  ASSERT_TRUE(last.margin);
  EXPECT_LT(*last.margin, 0.0);
}

}  // namespace
}  // namespace resetlab

namespace resetlab {
namespace {

// The SORE-based example: both of its SOREs reset two states, so the LMI gives the verdict.
TEST(HBetaLmi, SoreDesignGetsAVerdictFromTheLmi) {
  const auto study = runStudy(loadDesign(std::string(RESETLAB_EXAMPLES_DIR) + "/sore_design.json"));
  int sores = 0;
  for (const ControllerResult& c : study->controllers) {
    ASSERT_TRUE(c.ok()) << c.spec.name << ": " << *c.error;
    if (!c.controller.resetElement) continue;
    ++sores;
    EXPECT_EQ(c.controller.resetElement->resetStateCount(), 2) << c.spec.name;
    ASSERT_TRUE(c.stability.lmi) << c.spec.name << ": " << c.stability.reason;
    EXPECT_EQ(c.stability.hBeta, c.stability.lmi->verdict) << c.spec.name;
    EXPECT_NE(c.stability.hBeta, HBetaVerdict::NotChecked) << c.spec.name;
    EXPECT_NE(c.stability.hBeta, HBetaVerdict::Undecided) << c.spec.name << ": " << c.stability.reason;
    EXPECT_NE(c.stability.reason.find("2 reset states, H_β LMI"), std::string::npos) << c.stability.reason;
  }
  EXPECT_EQ(sores, 2);
}

// A stage given by data has no state space of its own: the LMI runs on the model the sampled loop
// simulates (DESIGN §3.17), with the delay as its Padé approximant. Oracles: on noise-free samples
// of the default stage, the verdicts of the parametric stage; on the two-mass stage with its
// 0.1 ms delay, the brute-force frequency check of H_β on the same model and approximant.
TEST(HBetaLmi, OnAMeasuredStageTheLmiRunsOnTheModelTheLoopSimulates) {
  const Design sore = loadDesign(std::string(RESETLAB_EXAMPLES_DIR) + "/sore_design.json");
  const auto parametric = runStudy(sore);
  Design measured = sore;
  measured.plant.kind = PlantKind::MeasuredFrf;
  measured.plant.fitDelay = false;
  measured.plant.frfFile = "default_stage.csv";
  measured.plant.frf = std::make_shared<const MeasuredFrf>(testing::sampledFrf(
      defaultStage().transferFunction(), testing::logspaceHz(0.01, 1.0e4, 3000), 0.0,
      "default_stage.csv"));
  const auto fromData = runStudy(measured);
  for (const char* name : {"reset_sore", "cglp2"}) {
    const ControllerResult* m = parametric->find(name);
    const ControllerResult* d = fromData->find(name);
    ASSERT_TRUE(m && m->ok()) << name << ": " << (m ? m->error.value_or("") : "missing");
    ASSERT_TRUE(d && d->ok()) << name << ": " << (d ? d->error.value_or("") : "missing");
    ASSERT_TRUE(d->stability.lmi) << name << ": " << d->stability.reason;
    EXPECT_EQ(d->stability.hBeta, m->stability.hBeta) << name << "\n data: " << d->stability.reason
                                                      << "\n model: " << m->stability.reason;
    EXPECT_EQ(d->stability.baseLinearStable, m->stability.baseLinearStable) << name;
    EXPECT_NE(d->stability.reason.find("full-order model of order 2"), std::string::npos) << d->stability.reason;
  }

  Design twoMass = sore;
  twoMass.plant.kind = PlantKind::MeasuredFrf;
  twoMass.plant.frfFile = "two_mass.csv";
  twoMass.plant.frf = std::make_shared<const MeasuredFrf>(testing::sampledFrf(
      testing::TwoMassStage{}.transferFunction(), testing::logspaceHz(0.01, 1.0e4, 3000),
      testing::kExampleDelay, "two_mass.csv"));
  const auto withDelay = runStudy(twoMass);
  ASSERT_TRUE(withDelay->simulated);
  const TransferFunction model = withDelay->simulated->dynamics().transferFunction() *
                                 padeDelay(withDelay->simulated->delay, kCertificatePadeOrder);
  for (const char* name : {"reset_sore", "cglp2"}) {
    const ControllerResult* d = withDelay->find(name);
    ASSERT_TRUE(d && d->ok()) << name;
    ASSERT_TRUE(d->stability.lmi) << name << ": " << d->stability.reason;
    ASSERT_NE(d->stability.hBeta, HBetaVerdict::Undecided) << d->stability.reason;
    EXPECT_NE(d->stability.reason.find("Padé approximant of order 3"), std::string::npos) << d->stability.reason;
    EXPECT_EQ(d->stability.hBeta == HBetaVerdict::Certified, bruteForceCertifies(hBetaSystem(d->controller, model)))
        << name << ": " << d->stability.reason;
  }
}

TEST(HBetaLmi, SoreBadInputNamesTheKey) {
  for (const char* kind : {"sore", "cglp_second_order"}) {
    for (const char* bad : {"0", "-0.5"}) {
      const std::string text = std::string(R"({"schema": "resetlab.design/1", "controllers": [{"name": "s", "kind": ")") +
                               kind + R"(", "sore_damping": )" + bad + "}]}";
      try {
        parseDesign(text);
        FAIL() << kind << " accepted sore_damping " << bad;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("sore_damping"), std::string::npos) << e.what();
      }
    }
  }
  try {
    parseDesign(R"({"schema": "resetlab.design/1", "controllers": [{"name": "s", "kind": "sore", "sore_natural_ratio": 0}]})");
    FAIL() << "sore accepted sore_natural_ratio 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sore_natural_ratio"), std::string::npos) << e.what();
  }
  EXPECT_THROW(soreElement(0.0, 0.7, 0.0), InputError);
  EXPECT_THROW(soreElement(1.0, 0.0, 0.0), InputError);
}

}  // namespace
}  // namespace resetlab
