// SPDX-License-Identifier: GPL-3.0-or-later
// The translatable copy of core's message catalogue: the sources lupdate reads.
#include "text/message_table.h"

#include <QCoreApplication>

namespace tensorcal::ui {
namespace {

// One entry per code of core/include/tensorcal/message_codes.inc (test_message_text checks
// that none is missing, that each source is core's English and each translation keeps its
// placeholders).
const MessageEntry kTable[] = {
    {MessageCode::CalTooFewSamples,
     QT_TRANSLATE_NOOP(
         "Messages", "{n} complete {n|sample|samples} for {p} parameters: at least {min} needed")},
    {MessageCode::CalTooFewScalarSamples,
     QT_TRANSLATE_NOOP("Messages",
                       "{n} {n|sample|samples} for {p} parameters: at least {min} needed")},
    {MessageCode::CalI1SpuriousMinima,
     QT_TRANSLATE_NOOP("Messages",
                       "objective i1: I1 of the measured, non-symmetric tensor is 0 on "
                       "a large set where the tensor is not 0; LM often stalls in "
                       "these spurious minima (ct converges)")},
    {MessageCode::CalDaAtBound,
     QT_TRANSLATE_NOOP("Messages",
                       "dragonfly result at the bound of {parameter} (box [{lower}, "
                       "{upper}] in scaled units): consider wider DA bounds")},
    {MessageCode::CalSdFromComponents,
     QT_TRANSLATE_NOOP("Messages",
                       "standard deviations from the components residual (the "
                       "invariant residual is not differentiable where the tensor is "
                       "0)")},
    {MessageCode::CalNoTotalField,
     QT_TRANSLATE_NOOP("Messages",
                       "no total field given (--field) and no f_ref column: F = median "
                       "|B| = {F} nT, so the absolute scale of the sensor is not "
                       "determined")},
    {MessageCode::CalEllipsoidFitFailed,
     QT_TRANSLATE_NOOP("Messages",
                       "ellipsoid fit failed (readings do not span an ellipsoid): LM "
                       "starts from a sphere")},
    {MessageCode::CalPipelineNotScalar,
     QT_TRANSLATE_NOOP("Messages",
                       "pipeline '{pipeline}' does not apply to the scalar model: LM "
                       "from the ellipsoid fit")},
    {MessageCode::CalLmIterationLimit,
     QT_TRANSLATE_NOOP("Messages", "LM stopped at the iteration limit ({max})")},
    {MessageCode::CalLmJacobianNotFinite,
     QT_TRANSLATE_NOOP("Messages", "Jacobian not finite during LM")},
    {MessageCode::CalLmResidualNotFinite,
     QT_TRANSLATE_NOOP("Messages", "residual not finite at the start")},
    {MessageCode::CalLmFailed, QT_TRANSLATE_NOOP("Messages", "LM failed: {reason}")},
    {MessageCode::CalCancelled, QT_TRANSLATE_NOOP("Messages", "calibration cancelled")},
    {MessageCode::CalDaCancelled, QT_TRANSLATE_NOOP("Messages", "dragonfly cancelled")},
    {MessageCode::CalStopCostSettled,
     QT_TRANSLATE_NOOP(
         "Messages", "stopped: the cost no longer decreased (relative change below {tolerance})")},
    {MessageCode::CalStopStepsSmall,
     QT_TRANSLATE_NOOP("Messages",
                       "stopped: steps became negligibly small (relative step below {tolerance})")},
    {MessageCode::CalStopGradientSmall,
     QT_TRANSLATE_NOOP(
         "Messages", "stopped: the slope of the cost became negligibly small (below {tolerance})")},
    {MessageCode::CalStopNoBetterStep,
     QT_TRANSLATE_NOOP("Messages", "stopped: no step could decrease the cost further")},
    {MessageCode::CalStopWeightsSettled,
     QT_TRANSLATE_NOOP("Messages",
                       "stopped: the robust weights settled (largest change below {tolerance})")},
    {MessageCode::CalStopIterationLimit,
     QT_TRANSLATE_NOOP("Messages", "stopped at the iteration limit ({max}) before converging")},
    {MessageCode::CalStopSolverFailed,
     QT_TRANSLATE_NOOP("Messages",
                       "stopped: the solver failed (its own reason is in the stage details)")},
    {MessageCode::CalStopConverged, QT_TRANSLATE_NOOP("Messages", "stopped: converged")},
    {MessageCode::CalAllDetermined,
     QT_TRANSLATE_NOOP("Messages",
                       "all {p} parameters determined (rank {rank} of {p}, condition "
                       "number {condition})")},
    {MessageCode::CalRank, QT_TRANSLATE_NOOP("Messages", " (rank {rank} of {p})")},
    {MessageCode::CalColumnInseparable,
     QT_TRANSLATE_NOOP("Messages",
                       "the {axis} column of P{sensor} cannot be separated from "
                       "Q{sensor} (the field's {axis} component hardly varies: "
                       "rotations about {axis} only?)")},
    {MessageCode::CalNotDetermined, QT_TRANSLATE_NOOP("Messages", "{names} not determined")},
    {MessageCode::CalSensorNotDetermined,
     QT_TRANSLATE_NOOP("Messages", "sensor {sensor}: {names} not determined")},
    {MessageCode::CalScalarDetermined,
     QT_TRANSLATE_NOOP("Messages",
                       "sensor {sensor}: offset, scale and non-orthogonality "
                       "determined (condition number {condition})")},
    {MessageCode::CalScalarRotation,
     QT_TRANSLATE_NOOP("Messages",
                       "its rotation is not observable from |B| (P reported upper "
                       "triangular, in the sensor's own x axis and x-y plane)")},
    {MessageCode::CalFullAligned,
     QT_TRANSLATE_NOOP("Messages",
                       "sensors 2-4 aligned to sensor 1 (the array frame is sensor 1's "
                       "frame)")},
    {MessageCode::CalNotIdentifiable, QT_TRANSLATE_NOOP("Messages", "not identifiable: {verdict}")},
    {MessageCode::CalReasonUniform,
     QT_TRANSLATE_NOOP("Messages",
                       "uniform field: closed-form linear least squares on the tensor "
                       "components (the global optimum of sum C_T^2), then an LM "
                       "polish on the {objective} residual")},
    {MessageCode::CalReasonNonUniform,
     QT_TRANSLATE_NOOP("Messages",
                       "non-uniform field: the tensor is not 0, only its invariants "
                       "are constant, so DA global search then LM on the {objective} "
                       "residual with the constant c estimated (C_T is the invariant "
                       "that converges; I1 of the measured tensor has spurious minima)")},
    {MessageCode::CalReasonLinear,
     QT_TRANSLATE_NOOP("Messages", "requested: closed-form linear least squares")},
    {MessageCode::CalReasonRequested, QT_TRANSLATE_NOOP("Messages", "requested: {pipeline}")},
    {MessageCode::CalReasonScalar,
     QT_TRANSLATE_NOOP("Messages",
                       "scalar model: LM on |P B + Q| - F from an algebraic ellipsoid "
                       "fit")},
    {MessageCode::CalReasonFull,
     QT_TRANSLATE_NOOP("Messages",
                       "full model: sensor 1 by LM on |P B + Q| - F (ellipsoid-fit "
                       "start), then sensors 2-4 aligned to corrected sensor 1 by "
                       "closed-form linear least squares (uniform field)")},
    {MessageCode::CalTruthVerdict,
     QT_TRANSLATE_NOOP("Messages",
                       "simulation truth: the corrections that undo the simulated "
                       "sensor errors")},
    {MessageCode::CalOtherLog,
     QT_TRANSLATE_NOOP("Messages",
                       "The calibration was computed from another log (SHA-256 "
                       "{sha256}...): the statistics are those of this log.")},
    {MessageCode::PosWeakSignal,
     QT_TRANSLATE_NOOP("Messages",
                       "gradient signal over one baseline ({signal} nT) is under 20 "
                       "times the noise ({noise} nT): the target is too far for the "
                       "baseline")},
    {MessageCode::PosUncorrected,
     QT_TRANSLATE_NOOP("Messages",
                       "no calibration and no background log: uncorrected sensor "
                       "errors enter the gradient directly")},
    {MessageCode::PosDeadZone,
     QT_TRANSLATE_NOOP("Messages",
                       "tensor ill-conditioned (condition {condition}): the moment is "
                       "nearly perpendicular to the line of sight (dead zone)")},
    {MessageCode::PosNearTarget,
     QT_TRANSLATE_NOOP("Messages",
                       "target within {baselines} baselines: closed-form "
                       "finite-difference error ~{error} m")},
    {MessageCode::PosStarOnePosition,
     QT_TRANSLATE_NOOP("Messages",
                       "STAR (4 C_T / |grad C_T|) needs the tensor at several points "
                       "and this log has one array position: range bracketed from NSS "
                       "and |B| (within a factor of 2), no position")},
    {MessageCode::PosTruncation,
     QT_TRANSLATE_NOOP("Messages",
                       "closed-form truncation error expected ~{error} m (2.3 (L/r)^2 "
                       "r)")},
    {MessageCode::PosOneSample,
     QT_TRANSLATE_NOOP("Messages", "one sample: noise estimated from the fit residual")},
    {MessageCode::PosSingularFit,
     QT_TRANSLATE_NOOP("Messages",
                       "the data do not determine the position (singular fit Jacobian)")},
    {MessageCode::PosPoorlyDetermined,
     QT_TRANSLATE_NOOP("Messages", "position poorly determined: sd {sd} m at {distance} m")},
    {MessageCode::PosZAmbiguous,
     QT_TRANSLATE_NOOP("Messages",
                       "z sign ambiguous: the mirror position (z = {z} m) fits within "
                       "3 sigma of the noise (the array is planar; a background log "
                       "resolves it)")},
    {MessageCode::PosResidualLarge,
     QT_TRANSLATE_NOOP("Messages",
                       "fit residual {residual} nT is {ratio} times the noise: the "
                       "data do not fit one dipole (sensor errors, a second source, or "
                       "motion)")},
    {MessageCode::PosTwoPassLog,
     QT_TRANSLATE_NOOP("Messages",
                       "a two-pass log cannot be split by segment for positioning: log "
                       "target and background as separate files")},
    {MessageCode::PosNoTargetSegment,
     QT_TRANSLATE_NOOP("Messages",
                       "the log has a segment column with \"background\" but no "
                       "segment named \"target\"")},
    {MessageCode::PosBackgroundLayout,
     QT_TRANSLATE_NOOP("Messages", "the background log's layout differs from the target log's")},
    {MessageCode::PosBackgroundIncomplete,
     QT_TRANSLATE_NOOP("Messages", "the background log has no sample with every sensor measured")},
    {MessageCode::PosNoCompleteTarget,
     QT_TRANSLATE_NOOP("Messages",
                       "no target sample with every sensor measured (segment "
                       "\"target\")")},
    {MessageCode::PosNeedsCross,
     QT_TRANSLATE_NOOP("Messages", "positioning needs a four-sensor tensor array (layout=cross)")},
    {MessageCode::PosNoTargetSamples, QT_TRANSLATE_NOOP("Messages", "no target samples")},
    {MessageCode::PosArrayMoves,
     QT_TRANSLATE_NOOP("Messages",
                       "the array moves in the {data} data: sensor 1's field direction turns by "
                       "up to {angle} deg between samples {first} and {last}, where the noise "
                       "explains {limit} deg; locating needs the array and the target still: use "
                       "a static stretch (mark the target and background while the array is "
                       "still)")},
    {MessageCode::PosCorrectionTooSmall,
     QT_TRANSLATE_NOOP("Messages", "the correction has fewer than 4 sensors")},
    {MessageCode::PosTargetNotFinite,
     QT_TRANSLATE_NOOP("Messages", "target readings are not finite")},
    {MessageCode::PosRangeNeedsAnomaly,
     QT_TRANSLATE_NOOP("Messages",
                       "range from invariants needs the anomaly: give a background log "
                       "(or a \"background\" segment)")},
    {MessageCode::PosEulerNeedsAnomaly,
     QT_TRANSLATE_NOOP("Messages",
                       "the closed form needs the anomaly B: give a background log (or "
                       "a \"background\" segment), or use the fit")},
    {MessageCode::PosTensorSingular,
     QT_TRANSLATE_NOOP("Messages", "the tensor is singular: no closed-form position")},
    {MessageCode::PosCancelled, QT_TRANSLATE_NOOP("Messages", "cancelled")},
    {MessageCode::PosFitNoSolution,
     QT_TRANSLATE_NOOP("Messages", "the dipole fit found no solution")},
    {MessageCode::GuideNoSteps, QT_TRANSLATE_NOOP("Messages", "The plan has no steps.")},
    {MessageCode::GuideStep, QT_TRANSLATE_NOOP("Messages", "Step {number} of {of}: {action}")},
    {MessageCode::GuidePassAStep,
     QT_TRANSLATE_NOOP("Messages", "Pass A (sensors at 1 & 3), step {number} of {of}: {action}")},
    {MessageCode::GuidePassBStep,
     QT_TRANSLATE_NOOP("Messages", "Pass B (sensors at 2 & 4), step {number} of {of}: {action}")},
    {MessageCode::GuideTurn,
     QT_TRANSLATE_NOOP("Messages", "turn the table to {heading}\u00b0, hold {hold} s.")},
    {MessageCode::GuideTiltTurn,
     QT_TRANSLATE_NOOP("Messages",
                       "tilt the vertical axis to {tilt}\u00b0 about {axis}, turn the "
                       "table to {heading}\u00b0, hold {hold} s.")},
    {MessageCode::GuideNext, QT_TRANSLATE_NOOP("Messages", "Next: {step}")},
    {MessageCode::GuideChangeSensors,
     QT_TRANSLATE_NOOP("Messages",
                       "Pass A done. Move the sensors to positions 2 & 4, then repeat "
                       "the steps. {next}")},
    {MessageCode::GuideHoldStill,
     QT_TRANSLATE_NOOP("Messages", "Hold still: {held} of {hold} s. {next}")},
    {MessageCode::GuideAllRecorded,
     QT_TRANSLATE_NOOP("Messages",
                       "{n|The one step|All {n} steps} recorded: open the Calibrate tab.")},
    {MessageCode::GuideAllRecordedNotEnough,
     QT_TRANSLATE_NOOP("Messages",
                       "{n|The one step|All {n} steps} recorded, but the data are not enough "
                       "yet: see the box below.")},
    {MessageCode::GuideOffPlan,
     QT_TRANSLATE_NOOP("Messages",
                       "This attitude matches no step of the plan within {tolerance}: it counts "
                       "as an extra orientation. {next}")},
    {MessageCode::GuideRotationRepeat,
     QT_TRANSLATE_NOOP("Messages", "Rotation {rotation}, at another temperature: {next}")},
    {MessageCode::GuideTempSpan,
     QT_TRANSLATE_NOOP("Messages",
                       "Temperature span so far {span_C} degC ({low_C} to {high_C} degC): "
                       "enough for the temperature term (at least {min_C} degC).")},
    {MessageCode::GuideTempSpanTooSmall,
     QT_TRANSLATE_NOOP("Messages",
                       "Temperature span so far {span_C} degC ({low_C} to {high_C} degC): the "
                       "temperature term needs at least {min_C} degC, else its coefficients "
                       "are not identifiable. Repeat the rotation at another temperature.")},
    {MessageCode::GuideEnough,
     QT_TRANSLATE_NOOP("Messages",
                       "Enough data: {n} orientations, coverage {coverage} %, quick "
                       "calibration identifiable (max C_T {ct_before} -> {ct_after} "
                       "nT/m).")},
    {MessageCode::GuideEnoughOneSensor,
     QT_TRANSLATE_NOOP("Messages",
                       "Enough data: {n} orientations, coverage {coverage} %. One sensor: no "
                       "gradient tensor, so no quick C_T check.")},
    {MessageCode::GuideNotEnough, QT_TRANSLATE_NOOP("Messages", "Not enough data yet: {missing}.")},
    {MessageCode::GuideQuickNotIdentifiable,
     QT_TRANSLATE_NOOP("Messages",
                       "the quick calibration is not identifiable yet (turn about "
                       "another axis)")},
    {MessageCode::GuideOrientationsNeeded,
     QT_TRANSLATE_NOOP("Messages", "{n} of {min} orientations recorded")},
    {MessageCode::GuideCoverageNeeded,
     QT_TRANSLATE_NOOP("Messages", "coverage {coverage} % of the {min} % needed")},
    {MessageCode::PlanBadLine, QT_TRANSLATE_NOOP("Messages", "{file}, line {line}: {reason}")},
    {MessageCode::PlanUnknownKeyword,
     QT_TRANSLATE_NOOP(
         "Messages",
         "unknown keyword '{word}' (a line is hold_s, move_s, two_pass, tolerance_deg or "
         "step)")},
    {MessageCode::PlanBadTolerance,
     QT_TRANSLATE_NOOP(
         "Messages",
         "tolerance_deg needs one angle in degrees above 0 and at most 45, got '{text}'")},
    {MessageCode::PlanBadSeconds,
     QT_TRANSLATE_NOOP(
         "Messages",
         "{key} needs one number of seconds (hold_s above 0, move_s 0 or more), got '{text}'")},
    {MessageCode::PlanBadYesNo,
     QT_TRANSLATE_NOOP("Messages", "two_pass needs yes or no, got '{text}'")},
    {MessageCode::PlanBadStep,
     QT_TRANSLATE_NOOP("Messages",
                       "a step is 'step x|y TILT HEADING' (tilt axis, then degrees: tilt within "
                       "180, heading within 360), got '{text}'")},
    {MessageCode::PlanTooManySteps, QT_TRANSLATE_NOOP("Messages", "more than {max} steps")},
    {MessageCode::PlanNoSteps,
     QT_TRANSLATE_NOOP("Messages", "{file} lists no step (a line 'step x 0 0' is one)")},
    {MessageCode::PlanCannotRead, QT_TRANSLATE_NOOP("Messages", "{file} cannot be read: {reason}")},
    {MessageCode::PlanTooLarge,
     QT_TRANSLATE_NOOP("Messages", "{file} is larger than {max_kB} kB: not a plan")},
    {MessageCode::CalImprecise,
     QT_TRANSLATE_NOOP("Messages",
                       "{n} {n|parameter is|parameters are} determined but imprecise "
                       "(noise-limited, not a missing rotation): {list}")},
    {MessageCode::CalNotConverged,
     QT_TRANSLATE_NOOP("Messages",
                       "the {stage} stage stopped without meeting its tolerances: {reason}")},
    {MessageCode::CalMadeWorse,
     QT_TRANSLATE_NOOP("Messages",
                       "the correction makes the data worse: {quantity} RMS {after} {unit} after, "
                       "{before} {unit} before")},
    {MessageCode::CalOutliers,
     QT_TRANSLATE_NOOP(
         "Messages",
         "{n} {n|sample|samples} with a residual beyond the outlier threshold (chi-square 0.9999 "
         "of the MAD noise {sigma} {unit}) down-weighted by the {loss} loss; {where}: {list}")},
    {MessageCode::CalRobustNotApplied,
     QT_TRANSLATE_NOOP("Messages",
                       "robust loss not applied to the {objective} objective: the fit is least "
                       "squares, so outliers weigh fully")},
    {MessageCode::CalOverfitting,
     QT_TRANSLATE_NOOP(
         "Messages",
         "overfitting: the held-out residual ({held_out} {unit} RMS) is {ratio} times the "
         "in-sample one ({in_sample} {unit}); more attitudes would fix it")},
    {MessageCode::CalNoiseFloor,
     QT_TRANSLATE_NOOP("Messages",
                       "held-out {quantity} RMS {held_out} {unit}: at the noise floor ({floor} "
                       "{unit} from the estimated sensor noise)")},
    {MessageCode::CalAboveNoiseFloor,
     QT_TRANSLATE_NOOP("Messages",
                       "held-out {quantity} RMS {held_out} {unit}: {ratio} times the noise floor "
                       "({floor} {unit} from the estimated sensor noise): model error remains")},
    {MessageCode::CalAdviceAboveFloor,
     QT_TRANSLATE_NOOP("Messages", "above the noise floor: {advice}")},
    {MessageCode::CalAdviceSiteGradient,
     QT_TRANSLATE_NOOP("Messages", "the log has attitudes: estimate the site gradient")},
    {MessageCode::CalAdviceTemperature,
     QT_TRANSLATE_NOOP("Messages", "the log has temperatures: add the temperature term")},
    {MessageCode::CalAdviceTermsInFit,
     QT_TRANSLATE_NOOP("Messages",
                       "the site terms the log allows are in the fit: look for iron that moved "
                       "near the array, or hold each attitude longer")},
    {MessageCode::CalAdviceNoSiteTerms,
     QT_TRANSLATE_NOOP("Messages",
                       "the log has neither attitudes nor temperatures: log them to estimate "
                       "the site gradient or the temperature term")},
    {MessageCode::CalNoiseFloorUnknown,
     QT_TRANSLATE_NOOP("Messages",
                       "held-out {quantity} RMS {held_out} {unit}: the noise floor is unknown "
                       "(consecutive samples do not resolve the sensor noise: the attitude "
                       "changes too much between samples); hold each attitude for a few "
                       "samples, or turn slower, to measure it")},
    {MessageCode::CalFieldFromEllipsoid,
     QT_TRANSLATE_NOOP(
         "Messages",
         "no total field given (--field) and no f_ref column: F = {field} nT, the geometric-mean "
         "radius of the fitted ellipsoid (det P = 1: the sensor keeps its own mean gain), so the "
         "absolute scale of the sensor is not determined")},
    {MessageCode::PrepSamplesUsed,
     QT_TRANSLATE_NOOP("Messages", "calibrated on {kept} of {n} {n|sample|samples}")},
    {MessageCode::PrepWindow,
     QT_TRANSLATE_NOOP("Messages",
                       "time window {t0} s to {t1} s ({n} {n|sample|samples} outside it)")},
    {MessageCode::PrepExcludedOperator,
     QT_TRANSLATE_NOOP("Messages",
                       "excluded by the operator: {t0} s to {t1} s ({n} {n|sample|samples})")},
    {MessageCode::PrepExcludedMoving,
     QT_TRANSLATE_NOOP("Messages",
                       "excluded as moving: {t0} s to {t1} s ({n} {n|sample|samples})")},
    {MessageCode::PrepExcludedOutliers,
     QT_TRANSLATE_NOOP("Messages",
                       "excluded as outliers of an earlier fit: {n} {n|sample|samples}")},
    {MessageCode::PrepMovingThreshold,
     QT_TRANSLATE_NOOP(
         "Messages",
         "moving segments detected with a stillness threshold of {still} nT (from the noise)")},
    {MessageCode::PrepNoStaticSegment,
     QT_TRANSLATE_NOOP("Messages",
                       "no static segment found (stillness threshold {still} nT): no sample was "
                       "excluded as moving")},
    {MessageCode::PrepRowsSkipped,
     QT_TRANSLATE_NOOP("Messages",
                       "{n} {n|unreadable row was|unreadable rows were} skipped (lines {lines})")},
    {MessageCode::JournalRecovered,
     QT_TRANSLATE_NOOP("Messages", "Recovered {n} {n|sample|samples} from {file}.")},
    {MessageCode::JournalRowCutOff,
     QT_TRANSLATE_NOOP("Messages",
                       "The final row (line {line}) was cut off by the interruption and was "
                       "dropped.")},
    {MessageCode::JournalRowsSkipped,
     QT_TRANSLATE_NOOP("Messages",
                       "{n} unreadable {n|row was|rows were} skipped (first: {first}).")},
    {MessageCode::PrepNothingKept,
     QT_TRANSLATE_NOOP("Messages",
                       "the time window and exclusions leave no sample of {n} {n|sample|samples}")},
    {MessageCode::SiteNeedsAttitude,
     QT_TRANSLATE_NOOP("Messages",
                       "the site gradient needs the array's attitude: the log has no qw,qx,qy,qz "
                       "columns (log them from the turntable encoder or an IMU, or use --attitude "
                       "plan for a guided turntable log with a step column)")},
    {MessageCode::SiteTempSpanTooSmall,
     QT_TRANSLATE_NOOP(
         "Messages",
         "temperature coefficients not identifiable: the samples span {span_C} degC, less than "
         "{min_C} degC (log a warm-up, or a second rotation at another temperature)")},
    {MessageCode::SiteAttitudesWouldHelp,
     QT_TRANSLATE_NOOP(
         "Messages",
         "logging the array's attitude (qw,qx,qy,qz, or a guided log's step with --attitude plan) "
         "makes the site gradient identifiable: calibrate with --site-gradient")},
    {MessageCode::SiteReasonGradient,
     QT_TRANSLATE_NOOP(
         "Messages",
         "site terms: closed-form linear least squares on the tensor components jointly with the "
         "site gradient G_lab (attitudes: {attitude}), then a Gauss-Newton polish")},
    {MessageCode::SiteReasonTemperature,
     QT_TRANSLATE_NOOP("Messages",
                       "site terms: closed-form linear least squares on the tensor components "
                       "jointly with the temperature terms ({model}), then a Gauss-Newton polish")},
    {MessageCode::SiteReasonBoth,
     QT_TRANSLATE_NOOP("Messages",
                       "site terms: closed-form linear least squares on the tensor components "
                       "jointly with the site gradient G_lab (attitudes: {attitude}) and the "
                       "temperature terms ({model}), then a Gauss-Newton polish")},
    {MessageCode::SiteNeedsPaper,
     QT_TRANSLATE_NOOP("Messages",
                       "the site gradient and temperature terms need the paper model on the cross "
                       "layout (the full and scalar models: not yet)")},
    {MessageCode::SiteNeedsComponents,
     QT_TRANSLATE_NOOP(
         "Messages",
         "the site gradient and temperature terms are fitted on the tensor components; objective "
         "{objective} would not see them (leave the objective automatic)")},
    {MessageCode::SiteNoBalance,
     QT_TRANSLATE_NOOP("Messages",
                       "attitude balance (cells) is not available with the site gradient and "
                       "temperature terms: their fit is not weighted (use balance none)")},
    {MessageCode::SiteGradientNotRemoved,
     QT_TRANSLATE_NOOP("Messages",
                       "the calibration has a site gradient but this log has no attitudes: C_T "
                       "after includes the site's own gradient")},
    {MessageCode::GeomagDateOutOfRange,
     QT_TRANSLATE_NOOP("Messages",
                       "the date {date} is outside IGRF-14 ({first} to {last}): the model is "
                       "not extrapolated")},
    {MessageCode::GeomagLatitudeOutOfRange,
     QT_TRANSLATE_NOOP("Messages", "latitude {lat} is outside -90 to 90 degrees")},
    {MessageCode::GeomagAltitudeOutOfRange,
     QT_TRANSLATE_NOOP("Messages",
                       "height {alt} is outside -100 km to 1000 km above the WGS84 ellipsoid")},
    {MessageCode::ExportNotIdentifiable,
     QT_TRANSLATE_NOOP("Messages",
                       "{file} is marked not identifiable: the data did not determine this "
                       "calibration; the export says so")},
    {MessageCode::ExportMadeWorse,
     QT_TRANSLATE_NOOP("Messages",
                       "{file}: this calibration made C_T worse (RMS {before} -> {after} nT/m)")},
    {MessageCode::ExportNotCalibrated,
     QT_TRANSLATE_NOOP("Messages",
                       "{file}: the calibration's outcome is {outcome}, not calibrated: do not use "
                       "it; the export says so")},
    {MessageCode::XyzNoTensorRows,
     QT_TRANSLATE_NOOP("Messages",
                       "no row of {file} has every sensor measured: the tensor and C_T columns are "
                       "all dummies (*)")},
    {MessageCode::RegDatabaseError, QT_TRANSLATE_NOOP("Messages", "register {path}: {reason}")},
    {MessageCode::RegNotARegister,
     QT_TRANSLATE_NOOP("Messages", "{path} is not a TensorCal register: {reason}")},
    {MessageCode::RegNewerSchema,
     QT_TRANSLATE_NOOP("Messages",
                       "the register {path} has schema version {found}, newer than this "
                       "program's {known}: use a newer TensorCal")},
    {MessageCode::RegNoInstrument,
     QT_TRANSLATE_NOOP("Messages",
                       "{file} names no instrument (no session.instrument): give --instrument")},
    {MessageCode::RegDuplicate,
     QT_TRANSLATE_NOOP("Messages",
                       "{file} is already in the register as calibration {id} of {instrument}")},
    {MessageCode::RegNoCalibration,
     QT_TRANSLATE_NOOP("Messages", "no calibration {id} in the register")},
    {MessageCode::RegTooFewCalibrations,
     QT_TRANSLATE_NOOP("Messages",
                       "{instrument} has {n} {n|calibration|calibrations} in the register: a "
                       "diff needs two")},
    {MessageCode::RegNoPrevious,
     QT_TRANSLATE_NOOP("Messages", "no earlier calibration of {instrument} in the register")},
    {MessageCode::RegUnknownParameter,
     QT_TRANSLATE_NOOP("Messages", "no parameter {name} in the calibrations of {instrument}")},
    {MessageCode::RegBadLimits, QT_TRANSLATE_NOOP("Messages", "{file}: {reason}")},
};

}  // namespace

std::span<const MessageEntry> messageTable() {
    return kTable;
}

}  // namespace tensorcal::ui
