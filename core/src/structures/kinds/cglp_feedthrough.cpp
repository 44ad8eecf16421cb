// SPDX-License-Identifier: GPL-3.0-or-later
/// @file cglp_feedthrough.cpp
/// The structure `cglp_feedthrough`: the series PID with a CgLp whose reset element has a
/// feed-through (DESIGN §3.16),
///   R: ẋ = −ω_r x + e,  u_R = ω_r x + D_r e,  x ← A_ρ x at the zero crossings of e,
///   then k_c (s/ω_l + 1)/(s/ω_f + 1),
/// in closed form from the phase θ wanted at ω_c, the corner ω_l and A_ρ = γ:
///   ω_r = ω_l / √(1 + Θ∞²),  Θ∞ = 4(1 − γ)/(π(1 + γ)),  D_r = ω_l/(ω_f − ω_l),  k_c = (ω_f − ω_l)/ω_f,
/// and ω_f the root of a quadratic: with x = 1/ω_f, G = ω_r(1 + jΘ(ω_c))/(ω_r + jω_c) the DF of R
/// without its feed-through and A = 1 + jω_c/ω_l, the DF is
///   N = A (G + ω_l x (1 − G)) (1 − jω_c x)/(1 + ω_c² x²),
/// and ∠N = θ when Im[(P + (Q − jω_c P) x − jω_c Q x²) e^{−jθ}] = 0, P = A G, Q = A ω_l (1 − G): the
/// root with ω_f > ω_l (D_r, k_c > 0). The feed-through keeps the DF gain near one. The PID's lead
/// supplies the rest of the phase margin and Kp makes |L_DF(jω_c)| = 1.
#include <cmath>
#include <complex>

#include "../common_parameters.hpp"
#include "../structure_catalog.hpp"
#include "resetlab/base/errors.hpp"
#include "resetlab/base/format.hpp"
#include "resetlab/base/units.hpp"
#include "resetlab/structures/structure_tuning.hpp"

namespace resetlab {

namespace {

// The CgLp with feed-through at ω_c (rad/s).
struct FeedthroughCglp {
  double resetCorner = 0.0;  // ω_r
  double feedthrough = 0.0;  // D_r
  double gain = 0.0;         // k_c
  double leadCorner = 0.0;   // ω_l
  double poleCorner = 0.0;   // ω_f
  double gamma = 0.0;        // A_ρ
};

FeedthroughCglp solve(double thetaDeg, double crossover, double leadCorner, double gamma) {
  FeedthroughCglp c;
  c.leadCorner = leadCorner;
  c.gamma = gamma;
  const double thetaInf = 4.0 * (1.0 - gamma) / (kPi * (1.0 + gamma));
  c.resetCorner = leadCorner / std::sqrt(1.0 + thetaInf * thetaInf);
  const double w = crossover;
  const Complex j(0.0, 1.0);
  const Complex g = c.resetCorner * (1.0 + j * theta1(-c.resetCorner, gamma, w)) / (c.resetCorner + j * w);
  const Complex a = 1.0 + j * w / leadCorner;
  const Complex p = a * g, q = a * leadCorner * (1.0 - g);
  const Complex turn = std::polar(1.0, -degToRad(thetaDeg));
  const double c0 = (p * turn).imag(), c1 = ((q - j * w * p) * turn).imag(), c2 = (-j * w * q * turn).imag();
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  double x = std::nan("");
  if (disc >= 0.0 && c2 != 0.0) {
    for (double sign : {1.0, -1.0}) {
      const double root = (-c1 + sign * std::sqrt(disc)) / (2.0 * c2);
      const Complex z = (p + (q - j * w * p) * root - j * w * q * root * root) * turn;
      if (root > 0.0 && root * leadCorner < 1.0 && z.real() > 0.0) x = root;
    }
  }
  if (!std::isfinite(x))
    throw DesignError("CgLp with feed-through: no pole ω_f above the corner " + formatPlain(radPerSecToHz(leadCorner)) +
                      " Hz gives the phase " + formatFixed(thetaDeg, 2) + "° at " + formatPlain(radPerSecToHz(crossover)) +
                      " Hz; lower the phase or move the corner");
  c.poleCorner = 1.0 / x;
  c.feedthrough = leadCorner / (c.poleCorner - leadCorner);
  c.gain = (c.poleCorner - leadCorner) / c.poleCorner;
  return c;
}

// R with its feed-through, followed by k_c (s/ω_l + 1)/(s/ω_f + 1).
Controller chainOf(const FeedthroughCglp& c) {
  Controller out;
  out.resetElement = resetElement(Eigen::MatrixXd::Constant(1, 1, -c.resetCorner), Eigen::MatrixXd::Constant(1, 1, 1.0),
                                  Eigen::MatrixXd::Constant(1, 1, c.resetCorner), Eigen::MatrixXd::Constant(1, 1, c.feedthrough),
                                  Eigen::MatrixXd::Constant(1, 1, c.gamma));
  out.linearPart = c.gain * lead(c.leadCorner, c.poleCorner);
  return out;
}

class CglpFeedthroughStructure final : public Structure {
public:
  const StructureInfo& info() const override {
    static const StructureInfo i = [] {
      StructureInfo s;
      s.kind = "cglp_feedthrough";
      s.name = "PID + CgLp with feed-through";
      s.source = "DESIGN §3.16";
      s.summary = "The PID with a CgLp whose GFORE has a feed-through D_r: [ω_r/(s + ω_r) + D_r]_γ · k_c (s/ω_l + 1)/(s/ω_f + 1), "
                  "ω_f, ω_r, D_r and k_c in closed form for the phase θ at ω_c, at a DF gain near one.";
      s.order = 25;
      s.nameStem = "cglp_ft";
      return s;
    }();
    return i;
  }

  const std::vector<ParameterDescriptor>& parameters() const override {
    static const std::vector<ParameterDescriptor> p = [] {
      ParameterDescriptor theta;
      theta.key = "cglp_phase_deg";
      theta.symbol = "θ";
      theta.unit = "°";
      theta.description = "The phase θ of the CgLp's describing function at ω_c: ω_f is solved for it in closed form; "
                          "the PID's linear lead supplies the rest of the phase margin.";
      theta.range = {0.0, 90.0, false, false};
      theta.defaultValue = 20.0;
      theta.sliderLow = 1.0;
      theta.sliderHigh = 60.0;
      theta.decimals = 1;
      theta.tuningName = "cglp_phase_deg";
      theta.tuningBounds = [](double x, double) { return std::pair{std::min(5.0, x), std::max(40.0, x)}; };
      ParameterDescriptor corner = detail::integratorRatioParameter();
      corner.key = corner.tuningName = "cglp_corner_ratio";
      corner.symbol = "CgLp ω_l/ω_c";
      corner.description = "The corner ω_l of the CgLp's lead (s/ω_l + 1), relative to ω_c; the reset element's corner "
                           "ω_r follows from it and γ.";
      corner.defaultValue = 0.7;
      corner.sliderLow = 0.1;
      corner.sliderHigh = 2.0;
      ParameterDescriptor gamma = detail::gammaParameter(
          detail::GammaRule::NumberOnly, "A_ρ = γ of the CgLp's reset element: γ = 0 resets to zero.", false, 0.0);
      gamma.range = {-1.0, 1.0, false, false};
      gamma.expected = "a number in (-1, 1)";
      return std::vector<ParameterDescriptor>{
          detail::crossoverParameter(),
          detail::phaseMarginParameter("the PID's linear lead, after the CgLp's θ"),
          detail::integratorRatioParameter(),
          detail::lowPassRatioParameter(),
          theta,
          corner,
          gamma,
      };
    }();
    return p;
  }

  TunedController tuneChain(const ControllerSpec& spec, const TuningContext& context) const override {
    const double crossover = hzToRadPerSec(spec.crossoverHz);
    const Parameters& q = spec.parameters;
    const FeedthroughCglp c = solve(q.number("cglp_phase_deg", 20.0), crossover,
                                    q.number("cglp_corner_ratio", 0.7) * crossover, q.number("gamma", 0.0));
    Controller cglp = chainOf(c);
    cglp.shapingFilter = spec.shapingFilter;
    const PidParameters pid = tunePidAround(context.plant, crossover, spec.phaseMarginDeg, detail::ratiosOf(spec), cglp,
                                            "PID + CgLp with feed-through");
    TunedController t;
    t.controller = cglp;
    t.controller.linearPart = cglp.linearPart * makePid(pid).linearPart;
    t.kp = pid.kp;
    t.gamma = c.gamma;
    t.values = detail::pidCorners(pid);
    t.values.push_back(detail::cornerHz("cglp.reset_corner_hz", "CgLp f_r", c.resetCorner));
    t.values.push_back(detail::cornerHz("cglp.lead_corner_hz", "CgLp f_l", c.leadCorner));
    t.values.push_back(detail::cornerHz("cglp.pole_corner_hz", "CgLp f_f", c.poleCorner));
    t.values.push_back({"cglp.feedthrough", "CgLp D_r", "", c.feedthrough, {}});
    t.values.push_back({"cglp.gain", "CgLp k_c", "", c.gain, {}});
    t.labels.reset = "GFORE + D_r";
    t.labels.post = "k_c lead · PID";
    t.lead.reset = cglp;
    t.gainRule = "|L_DF(jω_c)| = 1";
    return t;
  }
};

}  // namespace

}  // namespace resetlab

RESETLAB_REGISTER_STRUCTURE(cglp_feedthrough, CglpFeedthroughStructure)
