// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Locating a magnetic dipole target with a static array: closed-form Euler localisation,
// a Ceres dipole fit to every sensor component, and invariant-based ranges (NSS, STAR).
// Array frame (see geometry.h), positions in m, fields in nT, moments in A m^2.
// No exceptions cross this API: see LocateResult::status.
#include <Eigen/Core>
#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tensorcal/dataset.h"
#include "tensorcal/geometry.h"
#include "tensorcal/model.h"
#include "tensorcal/simulation.h"
#include "tensorcal/status.h"
#include "tensorcal/tensor.h"

namespace tensorcal {

enum class LocateMethod {
    Euler,  // x_src = x_obs + 3 G^-1 B at the array centre (needs the background)
    Fit,    // least-squares dipole (+ uniform background) to all sensor components
    Star,   // range only, from invariants (NSS bracket at one point; STAR needs several)
};

const char* toString(LocateMethod m);
bool parseLocateMethod(const std::string& text, LocateMethod* out);

// ---- Closed form at one point --------------------------------------------------------

// Euler homogeneity (degree -3) gives G r = -3 B with r = x_obs - x_src, so
// x_src = x_obs + 3 G^-1 B (Nara et al. 2006). B must be the anomaly (target only).
// Accuracy with a cross of baseline L: the tensor comes from central differences and B from
// the mean of the four sensors, so to leading order
//   dG(column j) = (L^2/24) d^3B/dx_j^3,   dB = (L^2/16) (d^2/dx^2 + d^2/dy^2) B,
//   dx_src = G^-1 (3 dB + dG r),
// which for a dipole in a well-conditioned direction is bounded by about 2.3 (L/r)^2 r
// (0.048 m at the paper's Table 2 geometry, L/r = 0.10; the leading-order formula gives
// 0.0115 m there and the simulated error is 0.0116 m); the dead zone multiplies it by
// G's condition number.
struct EulerEstimate {
    bool ok = false;
    Eigen::Vector3d position_m = Eigen::Vector3d::Constant(kNotMeasured);
    Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Constant(kNotMeasured);
    double distance_m = kNotMeasured;
    double condition_number = kNotMeasured;  // of the symmetrised tensor G
    double fd_error_m = kNotMeasured;        // 2.3 (L/r)^2 r: expected truncation error
};

// G in nT/m (symmetrised before use), B anomaly in nT, both at x_obs.
EulerEstimate eulerLocate(const Eigen::Matrix3d& G_nT_m, const Eigen::Vector3d& B_nT,
                          const Eigen::Vector3d& x_obs_m, double baseline_m);

// Moment from the anomaly B at offset r = x_obs - x_src: m = (4 pi r^3/mu0)[(3/2)(B.u)u - B].
Eigen::Vector3d dipoleMoment_Am2(const Eigen::Vector3d& B_nT, const Eigen::Vector3d& r_m);

// Clark's normalised source strength sqrt(-l2^2 - l1 l3) of the symmetrised tensor,
// nT/m; exactly 3 mu0 |m| / (4 pi r^4) for a dipole.
double normalizedSourceStrength(const Eigen::Matrix3d& G_nT_m);

// ---- Inputs ---------------------------------------------------------------------------

// A static array: samples with the target present, and optionally without it.
struct LocateInput {
    ArrayGeometry geometry = crossGeometry();
    std::vector<Readings> target_nT;      // raw (uncorrected) readings
    std::vector<Readings> background_nT;  // raw readings without the target; may be empty
};

// Target and background from logs: a `segment` column with the names "target" and
// "background" splits one log; otherwise every complete sample of `target` is target data and
// `background` (optional) supplies the background. BadInput names what is missing.
Status makeLocateInput(const Dataset& target, const Dataset* background, LocateInput* out);

// ---- The solver -----------------------------------------------------------------------

struct LocateOptions {
    LocateMethod method = LocateMethod::Fit;
    ArrayCorrection correction;  // applied to every reading first; empty = identity
    // Fit a uniform background field too. Unset: only when no background log is given.
    std::optional<bool> fit_background;
    // Noise sd per component and sample, nT; 0 = from the scatter of the samples (pooled),
    // or from the fit residual when there is a single sample.
    double noise_nT = 0.0;
    int max_iterations = 200;
    int restarts = 6;  // best seeds of a direction x range grid refined besides the closed form
    const std::atomic<bool>* cancel = nullptr;

    bool isValid(std::string* why) const;
};

// 1-sigma uncertainty ellipsoid of the position: semi_axes_m sorted descending, column k of
// axes is the direction of semi-axis k. Scale by sqrt(chi2_3(p)) for a p-probability region
// (2.7955 for 95 %, 3.7625 for 99.73 %).
struct Ellipsoid {
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Constant(kNotMeasured);
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
Ellipsoid ellipsoidFromCovariance(const Eigen::Vector3d& centre_m, const Eigen::Matrix3d& cov_m2);

// 1-sigma ellipse of the projection of `cov` on axes (i, j): semi-axes (major, minor) and the
// angle of the major axis from axis i towards axis j, radians.
struct Ellipse2D {
    double major_m = 0.0, minor_m = 0.0, angle_rad = 0.0;
};
Ellipse2D projectedEllipse(const Eigen::Matrix3d& cov_m2, int i, int j);

struct LocateResult {
    Status status;
    LocateMethod method = LocateMethod::Fit;
    Eigen::Vector3d position_m = Eigen::Vector3d::Constant(kNotMeasured);  // array frame
    Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Constant(kNotMeasured);
    Eigen::Vector3d position_sd_m = Eigen::Vector3d::Constant(kNotMeasured);
    Eigen::Matrix3d position_cov_m2 = Eigen::Matrix3d::Constant(kNotMeasured);
    Ellipsoid ellipsoid;
    double distance_m = kNotMeasured;  // from the array centre
    // Range bracket from NSS and |B| (needs the background): r in [min, max].
    std::optional<std::pair<double, double>> range_bracket_m;
    std::optional<Eigen::Vector3d> background_nT;  // when fitted
    std::optional<EulerEstimate> euler;            // closed form, when available
    bool background_subtracted = false;
    bool background_fitted = false;
    double noise_nT = 0.0;          // per component and sample, as used for the covariance
    double residual_rms_nT = 0.0;   // of the averaged readings after the fit
    double condition_number = 0.0;  // of the whitened fit Jacobian
    int target_samples = 0, background_samples = 0;
    int seeds_tried = 0;
    std::vector<Message> warnings;  // renderEnglish() for the English lines
};

LocateResult locate(const LocateInput& input, const LocateOptions& options);

// ---- Before / after calibration, for views and the report -----------------------------

struct PositioningSummary {
    std::optional<DipoleTarget> truth;  // when known (simulation)
    LocateResult uncorrected;           // identity correction
    LocateResult corrected;             // the calibration applied
    bool has_correction = false;
    // Distance from the truth, m (NaN without truth or position).
    double errorUncorrected_m() const;
    double errorCorrected_m() const;
};

PositioningSummary summarizePositioning(const LocateInput& input, const LocateOptions& options,
                                        const std::optional<DipoleTarget>& truth = {});

// One plain-text row for printing in a report or a table. `id` names the row for views that
// label it in another language; `label` is the English text printed.
struct SummaryRow {
    std::string id;  // "method", "true_position", "true_moment", or "<stage>.<quantity>" with
                     // stage before / after / uncorrected and quantity status, position,
                     // position_sd, distance, distance_error, moment, moment_norm, residual_rms,
                     // warnings
    std::string label;
    std::string value;
};
std::vector<SummaryRow> summaryRows(const PositioningSummary& s);

// The paper's Table 2 case for demos and tests: a static array (identity attitude) with
// `samples` readings of the target, another `samples` of background only (segment column
// "background" / "target" in one log), the paper's Table 1 errors on sensors 3 and 4.
SimulationOptions paperTable2Simulation(int samples = 20, double noise_nT = 0.0,
                                        std::uint64_t seed = 1);
// Simulates it and returns one log with both segments plus the truth correction.
SimulationResult simulatePaperTable2(int samples = 20, double noise_nT = 0.0,
                                     std::uint64_t seed = 1);

}  // namespace tensorcal
