// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file benchmarks.hpp
/// Throughput measurements for the performance targets of DESIGN §7 (used by `resetlab bench`).
/// Each returns the median over `repeats` runs of the rate on the calling thread (one core),
/// measured with std::chrono::steady_clock. These are measurements, not checks.
#include <cstddef>
#include <string>
#include <vector>

namespace resetlab {

/// The median of `values` (not empty): the middle value, or the mean of the two middle ones.
double median(std::vector<double> values);

/// sim_samples_per_s: simulateClosedLoop (full recording of t, r, y, e, u, reset) of the paper's
/// Reset PID A, tuned on the default stage at 20 kHz, over `samples` samples of a 400 nm, 50 Hz
/// sine reference with ±50 nm uniform measurement noise (so the reset fires as in the
/// experiments). Includes the discretisation; the recording buffers are reused between runs (the
/// form that fills a SimulationResult in place), so the first-touch cost of fresh memory, which
/// depends on the operating system rather than on the simulation, is not counted.
/// Throws InputError if repeats < 1 or samples < 1.
double measureSimulationSamplesPerSecond(int repeats = 7, std::size_t samples = 1'000'000);

/// sim_rig_samples_per_s: the same run with the rig and a reset band (DESIGN §7: ≥ 90 % of
/// sim_samples_per_s): Reset PID A with a 10 nm band, a 1 nm sensor resolution, a ±10 N force
/// limit with a 16-bit DAC and one sample of computation delay. Throws as above.
double measureRigSimulationSamplesPerSecond(int repeats = 7, std::size_t samples = 1'000'000);

/// higs_pid_sim_samples_per_s, higs_lead_sim_samples_per_s: the same run (DESIGN §7: ≥ 80 % of the
/// Reset PID's) of a structure with a HIGS, `kind` ("higs_pid": the chain kernel, C_par = 1;
/// "higs_lead": the series kernel), with its defaults tuned on the default stage. Throws
/// InputError if repeats < 1, samples < 1 or the structure has no HIGS.
double measureHigsSimulationSamplesPerSecond(const std::string& kind, int repeats = 7,
                                             std::size_t samples = 1'000'000);

/// df_points_per_s: the batch sidf() (order 1) of a one-state GFORE (ω_r = 2π·100 rad/s,
/// γ = 0.5) over `points` log-spaced frequencies from 2π·0.1 to 2π·10⁵ rad/s.
/// Throws InputError if repeats < 1 or points < 2.
double measureDescribingFunctionPointsPerSecond(int repeats = 7, std::size_t points = 1'000'000);

/// pseudo_sensitivity_ms: the median wall time, in milliseconds, of one closedLoopHarmonics() of
/// the paper's Reset PID A on the default stage (lureForm built once, outside the timing) over 200
/// log-spaced frequencies from 2π·1 to 2π·2000 rad/s with N = 15 (8 odd harmonics).
/// Throws InputError if repeats < 1.
double measurePseudoSensitivityMs(int repeats = 7);

/// lmi_certificate_ms: the slower of the median wall times, in milliseconds, of the H_β LMI
/// (h_beta_lmi.hpp: balancing, the SDP solved by DSDP even though their A_cl are not Hurwitz, and
/// the check of its matrices) of the paper's Reset PID A and B on the default stage (one reset
/// state, five closed-loop states). Throws InputError if repeats < 1.
double measureLmiCertificateMs(int repeats = 7);

/// analyze_frf_ms: the median wall time, in milliseconds, of the frequency analysis of the built-in
/// design on a 5000-point measured FRF (the default stage with a 0.1 ms delay, 1 Hz–10 kHz, held in
/// memory, so no file is read): the mass-spring-damper fit, the tuning, loop metrics and
/// stability from the data (Nyquist, FRF H_β) and the closed-loop harmonics — what `analyze`
/// computes on the data. The sampled runs and the identification sweep, which simulate the fitted
/// model, are what analyze_ms measures. Throws InputError if repeats < 1.
double measureAnalyzeFrfMs(int repeats = 7);

/// vector_fit_ms: the median wall time, in milliseconds, of fitFullOrderModel (vector_fit.hpp) at
/// order 10 on a 4000-point FRF (1 Hz–10 kHz, held in memory) of a 10-state stage: the default
/// stage's suspension plus four lightly damped modes (800 Hz, 1.6, 3.1 and 6 kHz), weighted towards
/// 75–400 Hz. Throws InputError if repeats < 1, DesignError if the fit misses the data by more
/// than 10⁻³ dB.
double measureVectorFitMs(int repeats = 7);

/// tune_evals_per_s: candidate evaluations per second of autotune() on the built-in paper
/// design: Reset PID B, the weighted objective, the default variables (γ, α, f_c), bounds and
/// constraints, seed 1, `budget` evaluations; every candidate is tuned, analysed and simulated
/// (tracking and noise run) through the study pipeline. Unlike the rates above this one runs on
/// all parallelThreads() threads, as `resetlab tune` does: evaluations over the wall time of the
/// whole run, the median over `repeats` runs. Throws InputError if repeats < 1 or budget < 10.
double measureTuneEvaluationsPerSecond(int repeats = 7, int budget = 1000);

}  // namespace resetlab
