// SPDX-License-Identifier: GPL-3.0-or-later
// The message catalogue: TENSORCAL_MESSAGE(Code, "id", Severity, "English with {placeholders}").
// Ids are stored in files: add codes, never reuse an id for another meaning. Keep each
// concern's codes in its own section (fewer merge conflicts, easier to find).

// --- calibration ---------------------------------------------------------------------------
TENSORCAL_MESSAGE(CalTooFewSamples, "cal_too_few_samples", Severity::Error,
                  "{n} complete {n|sample|samples} for {p} parameters: at least {min} needed")
TENSORCAL_MESSAGE(CalTooFewScalarSamples, "cal_too_few_scalar_samples", Severity::Error,
                  "{n} {n|sample|samples} for {p} parameters: at least {min} needed")
TENSORCAL_MESSAGE(CalI1SpuriousMinima, "cal_i1_spurious_minima", Severity::Warning,
                  "objective i1: I1 of the measured, non-symmetric tensor is 0 on a large set "
                  "where the tensor is not 0; LM often stalls in these spurious minima (ct "
                  "converges)")
TENSORCAL_MESSAGE(CalDaAtBound, "cal_da_at_bound", Severity::Warning,
                  "dragonfly result at the bound of {parameter} (box [{lower}, {upper}] in scaled "
                  "units): consider wider DA bounds")
TENSORCAL_MESSAGE(CalSdFromComponents, "cal_sd_from_components", Severity::Warning,
                  "standard deviations from the components residual (the invariant residual is "
                  "not differentiable where the tensor is 0)")
TENSORCAL_MESSAGE(CalNoTotalField, "cal_no_total_field", Severity::Warning,
                  "no total field given (--field) and no f_ref column: F = median |B| = {F} nT, "
                  "so the absolute scale of the sensor is not determined")
TENSORCAL_MESSAGE(CalEllipsoidFitFailed, "cal_ellipsoid_fit_failed", Severity::Warning,
                  "ellipsoid fit failed (readings do not span an ellipsoid): LM starts from a "
                  "sphere")
TENSORCAL_MESSAGE(CalPipelineNotScalar, "cal_pipeline_not_scalar", Severity::Warning,
                  "pipeline '{pipeline}' does not apply to the scalar model: LM from the ellipsoid "
                  "fit")
// The LM's status when it did not converge ({reason}: the solver library's own words).
TENSORCAL_MESSAGE(CalLmIterationLimit, "cal_lm_iteration_limit", Severity::Warning,
                  "LM stopped at the iteration limit ({max})")
TENSORCAL_MESSAGE(CalLmJacobianNotFinite, "cal_lm_jacobian_not_finite", Severity::Warning,
                  "Jacobian not finite during LM")
TENSORCAL_MESSAGE(CalLmResidualNotFinite, "cal_lm_residual_not_finite", Severity::Warning,
                  "residual not finite at the start")
TENSORCAL_MESSAGE(CalLmFailed, "cal_lm_failed", Severity::Warning, "LM failed: {reason}")
TENSORCAL_MESSAGE(CalCancelled, "cal_cancelled", Severity::Info, "calibration cancelled")
TENSORCAL_MESSAGE(CalDaCancelled, "cal_da_cancelled", Severity::Info, "dragonfly cancelled")
// Why an iterative stage stopped (StageSummary::stop), in the operator's words; the solver
// library's own text stays in the stage's message (log, calibration file, tooltip).
TENSORCAL_MESSAGE(CalStopCostSettled, "cal_stop_cost_settled", Severity::Info,
                  "stopped: the cost no longer decreased (relative change below {tolerance})")
TENSORCAL_MESSAGE(CalStopStepsSmall, "cal_stop_steps_small", Severity::Info,
                  "stopped: steps became negligibly small (relative step below {tolerance})")
TENSORCAL_MESSAGE(CalStopGradientSmall, "cal_stop_gradient_small", Severity::Info,
                  "stopped: the slope of the cost became negligibly small (below {tolerance})")
TENSORCAL_MESSAGE(CalStopNoBetterStep, "cal_stop_no_better_step", Severity::Info,
                  "stopped: no step could decrease the cost further")
TENSORCAL_MESSAGE(CalStopWeightsSettled, "cal_stop_weights_settled", Severity::Info,
                  "stopped: the robust weights settled (largest change below {tolerance})")
TENSORCAL_MESSAGE(CalStopIterationLimit, "cal_stop_iteration_limit", Severity::Warning,
                  "stopped at the iteration limit ({max}) before converging")
TENSORCAL_MESSAGE(CalStopSolverFailed, "cal_stop_solver_failed", Severity::Warning,
                  "stopped: the solver failed (its own reason is in the stage details)")
TENSORCAL_MESSAGE(CalStopConverged, "cal_stop_converged", Severity::Info, "stopped: converged")
// Verdict clauses, joined by joinEnglish(). {names}: parameter names ("P3[0][1], Q3[2]").
TENSORCAL_MESSAGE(CalAllDetermined, "cal_all_determined", Severity::Info,
                  "all {p} parameters determined (rank {rank} of {p}, condition number "
                  "{condition})")
TENSORCAL_MESSAGE(CalRank, "cal_rank", Severity::Info, " (rank {rank} of {p})")
TENSORCAL_MESSAGE(CalColumnInseparable, "cal_column_inseparable", Severity::Error,
                  "the {axis} column of P{sensor} cannot be separated from Q{sensor} (the "
                  "field's {axis} component hardly varies: rotations about {axis} only?)")
TENSORCAL_MESSAGE(CalNotDetermined, "cal_not_determined", Severity::Error,
                  "{names} not determined")
TENSORCAL_MESSAGE(CalSensorNotDetermined, "cal_sensor_not_determined", Severity::Error,
                  "sensor {sensor}: {names} not determined")
TENSORCAL_MESSAGE(CalScalarDetermined, "cal_scalar_determined", Severity::Info,
                  "sensor {sensor}: offset, scale and non-orthogonality determined (condition "
                  "number {condition})")
TENSORCAL_MESSAGE(CalScalarRotation, "cal_scalar_rotation", Severity::Info,
                  "its rotation is not observable from |B| (P reported upper triangular, in the "
                  "sensor's own x axis and x-y plane)")
TENSORCAL_MESSAGE(CalFullAligned, "cal_full_aligned", Severity::Info,
                  "sensors 2-4 aligned to sensor 1 (the array frame is sensor 1's frame)")
// The status of a result that is not identifiable: {verdict} holds the verdict's clauses.
TENSORCAL_MESSAGE(CalNotIdentifiable, "cal_not_identifiable", Severity::Error,
                  "not identifiable: {verdict}")
// Why the pipeline ran. {objective} and {pipeline} are ids ("ct", "da-lm").
TENSORCAL_MESSAGE(CalReasonUniform, "cal_reason_uniform", Severity::Info,
                  "uniform field: closed-form linear least squares on the tensor components (the "
                  "global optimum of sum C_T^2), then an LM polish on the {objective} residual")
TENSORCAL_MESSAGE(CalReasonNonUniform, "cal_reason_non_uniform", Severity::Info,
                  "non-uniform field: the tensor is not 0, only its invariants are constant, so "
                  "DA global search then LM on the {objective} residual with the constant c "
                  "estimated (C_T is the invariant that converges; I1 of the measured tensor has "
                  "spurious minima)")
TENSORCAL_MESSAGE(CalReasonLinear, "cal_reason_linear", Severity::Info,
                  "requested: closed-form linear least squares")
TENSORCAL_MESSAGE(CalReasonRequested, "cal_reason_requested", Severity::Info,
                  "requested: {pipeline}")
TENSORCAL_MESSAGE(CalReasonScalar, "cal_reason_scalar", Severity::Info,
                  "scalar model: LM on |P B + Q| - F from an algebraic ellipsoid fit")
TENSORCAL_MESSAGE(CalReasonFull, "cal_reason_full", Severity::Info,
                  "full model: sensor 1 by LM on |P B + Q| - F (ellipsoid-fit start), then "
                  "sensors 2-4 aligned to corrected sensor 1 by closed-form linear least squares "
                  "(uniform field)")
TENSORCAL_MESSAGE(CalTruthVerdict, "cal_truth_verdict", Severity::Info,
                  "simulation truth: the corrections that undo the simulated sensor errors")
TENSORCAL_MESSAGE(CalOtherLog, "cal_other_log", Severity::Warning,
                  "The calibration was computed from another log (SHA-256 {sha256}...): the "
                  "statistics are those of this log.")
TENSORCAL_MESSAGE(CalImprecise, "cal_imprecise", Severity::Warning,
                  "{n} {n|parameter is|parameters are} determined but imprecise (noise-limited, "
                  "not a missing rotation): {list}")
TENSORCAL_MESSAGE(CalNotConverged, "cal_not_converged", Severity::Error,
                  "the {stage} stage stopped without meeting its tolerances: {reason}")
TENSORCAL_MESSAGE(CalMadeWorse, "cal_made_worse", Severity::Error,
                  "the correction makes the data worse: {quantity} RMS {after} {unit} after, "
                  "{before} {unit} before")
TENSORCAL_MESSAGE(CalOutliers, "cal_outliers", Severity::Warning,
                  "{n} {n|sample|samples} with a residual beyond the outlier threshold "
                  "(chi-square 0.9999 of the MAD noise {sigma} {unit}) down-weighted by the "
                  "{loss} loss; {where}: {list}")
TENSORCAL_MESSAGE(CalRobustNotApplied, "cal_robust_not_applied", Severity::Warning,
                  "robust loss not applied to the {objective} objective: the fit is least "
                  "squares, so outliers weigh fully")
TENSORCAL_MESSAGE(CalOverfitting, "cal_overfitting", Severity::Warning,
                  "overfitting: the held-out residual ({held_out} {unit} RMS) is {ratio} times the "
                  "in-sample one ({in_sample} {unit}); more attitudes would fix it")
TENSORCAL_MESSAGE(CalNoiseFloor, "cal_noise_floor", Severity::Info,
                  "held-out {quantity} RMS {held_out} {unit}: at the noise floor ({floor} {unit} "
                  "from the estimated sensor noise)")
TENSORCAL_MESSAGE(CalAboveNoiseFloor, "cal_above_noise_floor", Severity::Warning,
                  "held-out {quantity} RMS {held_out} {unit}: {ratio} times the noise floor "
                  "({floor} {unit} from the estimated sensor noise): model error remains")
// A calibrated fit above its noise floor: the likely cause and the fix the log allows
// (advice.h); {advice} holds one or two of the clauses after it.
TENSORCAL_MESSAGE(CalAdviceAboveFloor, "cal_advice_above_floor", Severity::Warning,
                  "above the noise floor: {advice}")
TENSORCAL_MESSAGE(CalAdviceSiteGradient, "cal_advice_site_gradient", Severity::Info,
                  "the log has attitudes: estimate the site gradient")
TENSORCAL_MESSAGE(CalAdviceTemperature, "cal_advice_temperature", Severity::Info,
                  "the log has temperatures: add the temperature term")
TENSORCAL_MESSAGE(CalAdviceTermsInFit, "cal_advice_terms_in_fit", Severity::Info,
                  "the site terms the log allows are in the fit: look for iron that moved near "
                  "the array, or hold each attitude longer")
TENSORCAL_MESSAGE(CalAdviceNoSiteTerms, "cal_advice_no_site_terms", Severity::Info,
                  "the log has neither attitudes nor temperatures: log them to estimate the site "
                  "gradient or the temperature term")
TENSORCAL_MESSAGE(CalNoiseFloorUnknown, "cal_noise_floor_unknown", Severity::Info,
                  "held-out {quantity} RMS {held_out} {unit}: the noise floor is unknown "
                  "(consecutive samples do not resolve the sensor noise: the attitude changes "
                  "too much between samples); hold each attitude for a few samples, or turn "
                  "slower, to measure it")
TENSORCAL_MESSAGE(CalFieldFromEllipsoid, "cal_field_from_ellipsoid", Severity::Warning,
                  "no total field given (--field) and no f_ref column: F = {field} nT, the "
                  "geometric-mean radius of the fitted ellipsoid (det P = 1: the sensor keeps "
                  "its own mean gain), so the absolute scale of the sensor is not determined")

// --- positioning ---------------------------------------------------------------------------
TENSORCAL_MESSAGE(PosWeakSignal, "pos_weak_signal", Severity::Warning,
                  "gradient signal over one baseline ({signal} nT) is under 20 times the noise "
                  "({noise} nT): the target is too far for the baseline")
TENSORCAL_MESSAGE(PosUncorrected, "pos_uncorrected", Severity::Warning,
                  "no calibration and no background log: uncorrected sensor errors enter the "
                  "gradient directly")
TENSORCAL_MESSAGE(PosDeadZone, "pos_dead_zone", Severity::Warning,
                  "tensor ill-conditioned (condition {condition}): the moment is nearly "
                  "perpendicular to the line of sight (dead zone)")
TENSORCAL_MESSAGE(PosNearTarget, "pos_near_target", Severity::Warning,
                  "target within {baselines} baselines: closed-form finite-difference error "
                  "~{error} m")
TENSORCAL_MESSAGE(PosStarOnePosition, "pos_star_one_position", Severity::Warning,
                  "STAR (4 C_T / |grad C_T|) needs the tensor at several points and this log has "
                  "one array position: range bracketed from NSS and |B| (within a factor of 2), "
                  "no position")
TENSORCAL_MESSAGE(PosTruncation, "pos_truncation", Severity::Warning,
                  "closed-form truncation error expected ~{error} m (2.3 (L/r)^2 r)")
TENSORCAL_MESSAGE(PosOneSample, "pos_one_sample", Severity::Warning,
                  "one sample: noise estimated from the fit residual")
TENSORCAL_MESSAGE(PosSingularFit, "pos_singular_fit", Severity::Warning,
                  "the data do not determine the position (singular fit Jacobian)")
TENSORCAL_MESSAGE(PosPoorlyDetermined, "pos_poorly_determined", Severity::Warning,
                  "position poorly determined: sd {sd} m at {distance} m")
TENSORCAL_MESSAGE(PosZAmbiguous, "pos_z_ambiguous", Severity::Warning,
                  "z sign ambiguous: the mirror position (z = {z} m) fits within 3 sigma of the "
                  "noise (the array is planar; a background log resolves it)")
TENSORCAL_MESSAGE(PosResidualLarge, "pos_residual_large", Severity::Warning,
                  "fit residual {residual} nT is {ratio} times the noise: the data do not fit one "
                  "dipole (sensor errors, a second source, or motion)")
// Statuses: why the logs give no input, why locate gave no result.
TENSORCAL_MESSAGE(PosTwoPassLog, "pos_two_pass_log", Severity::Error,
                  "a two-pass log cannot be split by segment for positioning: log target and "
                  "background as separate files")
TENSORCAL_MESSAGE(PosNoTargetSegment, "pos_no_target_segment", Severity::Error,
                  "the log has a segment column with \"background\" but no segment named "
                  "\"target\"")
TENSORCAL_MESSAGE(PosBackgroundLayout, "pos_background_layout", Severity::Error,
                  "the background log's layout differs from the target log's")
TENSORCAL_MESSAGE(PosBackgroundIncomplete, "pos_background_incomplete", Severity::Error,
                  "the background log has no sample with every sensor measured")
TENSORCAL_MESSAGE(PosNoCompleteTarget, "pos_no_complete_target", Severity::Error,
                  "no target sample with every sensor measured (segment \"target\")")
TENSORCAL_MESSAGE(PosNeedsCross, "pos_needs_cross", Severity::Error,
                  "positioning needs a four-sensor tensor array (layout=cross)")
TENSORCAL_MESSAGE(PosNoTargetSamples, "pos_no_target_samples", Severity::Error,
                  "no target samples")
TENSORCAL_MESSAGE(PosCorrectionTooSmall, "pos_correction_too_small", Severity::Error,
                  "the correction has fewer than 4 sensors")
TENSORCAL_MESSAGE(PosTargetNotFinite, "pos_target_not_finite", Severity::Error,
                  "target readings are not finite")
TENSORCAL_MESSAGE(PosRangeNeedsAnomaly, "pos_range_needs_anomaly", Severity::Error,
                  "range from invariants needs the anomaly: give a background log (or a "
                  "\"background\" segment)")
TENSORCAL_MESSAGE(PosEulerNeedsAnomaly, "pos_euler_needs_anomaly", Severity::Error,
                  "the closed form needs the anomaly B: give a background log (or a "
                  "\"background\" segment), or use the fit")
TENSORCAL_MESSAGE(PosTensorSingular, "pos_tensor_singular", Severity::Error,
                  "the tensor is singular: no closed-form position")
TENSORCAL_MESSAGE(PosArrayMoves, "pos_array_moves", Severity::Error,
                  "the array moves in the {data} data: sensor 1's field direction turns by up "
                  "to {angle} deg between samples {first} and {last}, where the noise explains "
                  "{limit} deg; locating needs the array and the target still: use a static "
                  "stretch (mark the target and background while the array is still)")
TENSORCAL_MESSAGE(PosCancelled, "pos_cancelled", Severity::Info, "cancelled")
TENSORCAL_MESSAGE(PosFitNoSolution, "pos_fit_no_solution", Severity::Error,
                  "the dipole fit found no solution")

// --- acquisition and the guided procedure --------------------------------------------------
// A step: the header holds its {action}. Angles in degrees (%g), hold in seconds.
TENSORCAL_MESSAGE(GuideNoSteps, "guide_no_steps", Severity::Info, "The plan has no steps.")
TENSORCAL_MESSAGE(GuideStep, "guide_step", Severity::Info, "Step {number} of {of}: {action}")
TENSORCAL_MESSAGE(GuidePassAStep, "guide_pass_a_step", Severity::Info,
                  "Pass A (sensors at 1 & 3), step {number} of {of}: {action}")
TENSORCAL_MESSAGE(GuidePassBStep, "guide_pass_b_step", Severity::Info,
                  "Pass B (sensors at 2 & 4), step {number} of {of}: {action}")
TENSORCAL_MESSAGE(GuideTurn, "guide_turn", Severity::Info,
                  "turn the table to {heading}\u00b0, hold {hold} s.")
TENSORCAL_MESSAGE(GuideTiltTurn, "guide_tilt_turn", Severity::Info,
                  "tilt the vertical axis to {tilt}\u00b0 about {axis}, turn the table to "
                  "{heading}\u00b0, hold {hold} s.")
// The instruction: {next} and {step} hold the rest of it.
TENSORCAL_MESSAGE(GuideNext, "guide_next", Severity::Info, "Next: {step}")
TENSORCAL_MESSAGE(GuideChangeSensors, "guide_change_sensors", Severity::Info,
                  "Pass A done. Move the sensors to positions 2 & 4, then repeat the steps. {next}")
TENSORCAL_MESSAGE(GuideHoldStill, "guide_hold_still", Severity::Info,
                  "Hold still: {held} of {hold} s. {next}")
TENSORCAL_MESSAGE(GuideAllRecorded, "guide_all_recorded", Severity::Info,
                  "{n|The one step|All {n} steps} recorded: open the Calibrate tab.")
// Every step matched, yet the verdict still misses something: the verdict box says what.
TENSORCAL_MESSAGE(GuideAllRecordedNotEnough, "guide_all_recorded_not_enough", Severity::Warning,
                  "{n|The one step|All {n} steps} recorded, but the data are not enough yet: "
                  "see the box below.")
// A hold whose attitude is none of the plan's steps (within {tolerance}).
TENSORCAL_MESSAGE(GuideOffPlan, "guide_off_plan", Severity::Warning,
                  "This attitude matches no step of the plan within {tolerance}: it counts as an "
                  "extra orientation. {next}")
// A second rotation at another temperature; {next} holds the instruction.
TENSORCAL_MESSAGE(GuideRotationRepeat, "guide_rotation_repeat", Severity::Info,
                  "Rotation {rotation}, at another temperature: {next}")
TENSORCAL_MESSAGE(GuideTempSpan, "guide_temp_span", Severity::Info,
                  "Temperature span so far {span_C} degC ({low_C} to {high_C} degC): enough for "
                  "the temperature term (at least {min_C} degC).")
TENSORCAL_MESSAGE(GuideTempSpanTooSmall, "guide_temp_span_too_small", Severity::Warning,
                  "Temperature span so far {span_C} degC ({low_C} to {high_C} degC): the "
                  "temperature term needs at least {min_C} degC, else its coefficients are not "
                  "identifiable. Repeat the rotation at another temperature.")
// The "enough data" verdict; {missing} holds the clauses below. Coverage in percent.
TENSORCAL_MESSAGE(GuideEnough, "guide_enough", Severity::Info,
                  "Enough data: {n} orientations, coverage {coverage} %, quick calibration "
                  "identifiable (max C_T {ct_before} -> {ct_after} nT/m).")
// One sensor: no gradient tensor, so no quick C_T calibration to quote.
TENSORCAL_MESSAGE(GuideEnoughOneSensor, "guide_enough_one_sensor", Severity::Info,
                  "Enough data: {n} orientations, coverage {coverage} %. One sensor: no gradient "
                  "tensor, so no quick C_T check.")
TENSORCAL_MESSAGE(GuideNotEnough, "guide_not_enough", Severity::Warning,
                  "Not enough data yet: {missing}.")
TENSORCAL_MESSAGE(GuideQuickNotIdentifiable, "guide_quick_not_identifiable", Severity::Warning,
                  "the quick calibration is not identifiable yet (turn about another axis)")
TENSORCAL_MESSAGE(GuideOrientationsNeeded, "guide_orientations_needed", Severity::Warning,
                  "{n} of {min} orientations recorded")
TENSORCAL_MESSAGE(GuideCoverageNeeded, "guide_coverage_needed", Severity::Warning,
                  "coverage {coverage} % of the {min} % needed")

// A custom plan file (docs/formats.md "Plan file"): {reason} holds one of the clauses after it.
TENSORCAL_MESSAGE(PlanBadLine, "plan_bad_line", Severity::Error,
                  "{file}, line {line}: {reason}")
TENSORCAL_MESSAGE(PlanUnknownKeyword, "plan_unknown_keyword", Severity::Error,
                  "unknown keyword '{word}' (a line is hold_s, move_s, two_pass, tolerance_deg or step)")
TENSORCAL_MESSAGE(PlanBadTolerance, "plan_bad_tolerance", Severity::Error,
                  "tolerance_deg needs one angle in degrees above 0 and at most 45, got '{text}'")
TENSORCAL_MESSAGE(PlanBadSeconds, "plan_bad_seconds", Severity::Error,
                  "{key} needs one number of seconds (hold_s above 0, move_s 0 or more), got '{text}'")
TENSORCAL_MESSAGE(PlanBadYesNo, "plan_bad_yes_no", Severity::Error,
                  "two_pass needs yes or no, got '{text}'")
TENSORCAL_MESSAGE(PlanBadStep, "plan_bad_step", Severity::Error,
                  "a step is 'step x|y TILT HEADING' (tilt axis, then degrees: tilt within 180, heading within 360), got '{text}'")
TENSORCAL_MESSAGE(PlanTooManySteps, "plan_too_many_steps", Severity::Error,
                  "more than {max} steps")
TENSORCAL_MESSAGE(PlanNoSteps, "plan_no_steps", Severity::Error,
                  "{file} lists no step (a line 'step x 0 0' is one)")
TENSORCAL_MESSAGE(PlanCannotRead, "plan_cannot_read", Severity::Error,
                  "{file} cannot be read: {reason}")
TENSORCAL_MESSAGE(PlanTooLarge, "plan_too_large", Severity::Error,
                  "{file} is larger than {max_kB} kB: not a plan")

// --- files and input -----------------------------------------------------------------------
// A session journal recovered after a crash: {file} is its path, {line} 1-based.
TENSORCAL_MESSAGE(JournalRecovered, "journal_recovered", Severity::Info,
                  "Recovered {n} {n|sample|samples} from {file}.")
TENSORCAL_MESSAGE(JournalRowCutOff, "journal_row_cut_off", Severity::Warning,
                  "The final row (line {line}) was cut off by the interruption and was dropped.")
TENSORCAL_MESSAGE(JournalRowsSkipped, "journal_rows_skipped", Severity::Warning,
                  "{n} unreadable {n|row was|rows were} skipped (first: {first}).")

// --- data preparation (time window, exclusions, skipped rows) ------------------------------
// Times in seconds of the log's t; {n} counts samples (rows for PrepRowsSkipped).
TENSORCAL_MESSAGE(PrepSamplesUsed, "prep_samples_used", Severity::Info,
                  "calibrated on {kept} of {n} {n|sample|samples}")
TENSORCAL_MESSAGE(PrepWindow, "prep_window", Severity::Info,
                  "time window {t0} s to {t1} s ({n} {n|sample|samples} outside it)")
TENSORCAL_MESSAGE(PrepExcludedOperator, "prep_excluded_operator", Severity::Info,
                  "excluded by the operator: {t0} s to {t1} s ({n} {n|sample|samples})")
TENSORCAL_MESSAGE(PrepExcludedMoving, "prep_excluded_moving", Severity::Info,
                  "excluded as moving: {t0} s to {t1} s ({n} {n|sample|samples})")
TENSORCAL_MESSAGE(PrepExcludedOutliers, "prep_excluded_outliers", Severity::Info,
                  "excluded as outliers of an earlier fit: {n} {n|sample|samples}")
TENSORCAL_MESSAGE(PrepMovingThreshold, "prep_moving_threshold", Severity::Info,
                  "moving segments detected with a stillness threshold of {still} nT (from the "
                  "noise)")
TENSORCAL_MESSAGE(PrepNoStaticSegment, "prep_no_static_segment", Severity::Warning,
                  "no static segment found (stillness threshold {still} nT): no sample was "
                  "excluded as moving")
TENSORCAL_MESSAGE(PrepRowsSkipped, "prep_rows_skipped", Severity::Warning,
                  "{n} {n|unreadable row was|unreadable rows were} skipped (lines {lines})")
TENSORCAL_MESSAGE(PrepNothingKept, "prep_nothing_kept", Severity::Error,
                  "the time window and exclusions leave no sample of {n} {n|sample|samples}")

// --- site gradient and temperature ---------------------------------------------------------
TENSORCAL_MESSAGE(SiteNeedsAttitude, "site_needs_attitude", Severity::Error,
                  "the site gradient needs the array's attitude: the log has no qw,qx,qy,qz "
                  "columns (log them from the turntable encoder or an IMU, or use --attitude "
                  "plan for a guided turntable log with a step column)")
TENSORCAL_MESSAGE(SiteTempSpanTooSmall, "site_temp_span_too_small", Severity::Error,
                  "temperature coefficients not identifiable: the samples span {span_C} degC, "
                  "less than {min_C} degC (log a warm-up, or a second rotation at another "
                  "temperature)")
TENSORCAL_MESSAGE(SiteAttitudesWouldHelp, "site_attitudes_would_help", Severity::Info,
                  "logging the array's attitude (qw,qx,qy,qz, or a guided log's step with "
                  "--attitude plan) makes the site gradient identifiable: calibrate with "
                  "--site-gradient")
// Why the site pipeline ran: {attitude} is an attitude source id ("columns", "plan"), {model}
// a temperature model id ("offset", "offset+scale").
TENSORCAL_MESSAGE(SiteReasonGradient, "site_reason_gradient", Severity::Info,
                  "site terms: closed-form linear least squares on the tensor components jointly "
                  "with the site gradient G_lab (attitudes: {attitude}), then a Gauss-Newton "
                  "polish")
TENSORCAL_MESSAGE(SiteReasonTemperature, "site_reason_temperature", Severity::Info,
                  "site terms: closed-form linear least squares on the tensor components jointly "
                  "with the temperature terms ({model}), then a Gauss-Newton polish")
TENSORCAL_MESSAGE(SiteReasonBoth, "site_reason_both", Severity::Info,
                  "site terms: closed-form linear least squares on the tensor components jointly "
                  "with the site gradient G_lab (attitudes: {attitude}) and the temperature terms "
                  "({model}), then a Gauss-Newton polish")
TENSORCAL_MESSAGE(SiteNeedsPaper, "site_needs_paper", Severity::Error,
                  "the site gradient and temperature terms need the paper model on the cross "
                  "layout (the full and scalar models: not yet)")
TENSORCAL_MESSAGE(SiteNeedsComponents, "site_needs_components", Severity::Error,
                  "the site gradient and temperature terms are fitted on the tensor components; "
                  "objective {objective} would not see them (leave the objective automatic)")
TENSORCAL_MESSAGE(SiteNoBalance, "site_no_balance", Severity::Error,
                  "attitude balance (cells) is not available with the site gradient and "
                  "temperature terms: their fit is not weighted (use balance none)")
TENSORCAL_MESSAGE(SiteGradientNotRemoved, "site_gradient_not_removed", Severity::Warning,
                  "the calibration has a site gradient but this log has no attitudes: C_T after "
                  "includes the site's own gradient")

// --- geomagnetic reference field (IGRF-14, core/include/tensorcal/geomag.h) ----------------
TENSORCAL_MESSAGE(GeomagDateOutOfRange, "geomag_date_out_of_range", Severity::Error,
                  "the date {date} is outside IGRF-14 ({first} to {last}): the model is not "
                  "extrapolated")
TENSORCAL_MESSAGE(GeomagLatitudeOutOfRange, "geomag_latitude_out_of_range", Severity::Error,
                  "latitude {lat} is outside -90 to 90 degrees")
TENSORCAL_MESSAGE(GeomagAltitudeOutOfRange, "geomag_altitude_out_of_range", Severity::Error,
                  "height {alt} is outside -100 km to 1000 km above the WGS84 ellipsoid")

// --- exports (calibration export, Geosoft XYZ) ---------------------------------------------
TENSORCAL_MESSAGE(ExportNotIdentifiable, "export_not_identifiable", Severity::Warning,
                  "{file} is marked not identifiable: the data did not determine this "
                  "calibration; the export says so")
TENSORCAL_MESSAGE(ExportMadeWorse, "export_made_worse", Severity::Warning,
                  "{file}: this calibration made C_T worse (RMS {before} -> {after} nT/m)")
TENSORCAL_MESSAGE(ExportNotCalibrated, "export_not_calibrated", Severity::Warning,
                  "{file}: the calibration's outcome is {outcome}, not calibrated: do not use it; "
                  "the export says so")
TENSORCAL_MESSAGE(XyzNoTensorRows, "xyz_no_tensor_rows", Severity::Warning,
                  "no row of {file} has every sensor measured: the tensor and C_T columns are "
                  "all dummies (*)")

// --- instrument register -------------------------------------------------------------------
TENSORCAL_MESSAGE(RegDatabaseError, "reg_database_error", Severity::Error,
                  "register {path}: {reason}")
TENSORCAL_MESSAGE(RegNotARegister, "reg_not_a_register", Severity::Error,
                  "{path} is not a TensorCal register: {reason}")
TENSORCAL_MESSAGE(RegNewerSchema, "reg_newer_schema", Severity::Error,
                  "the register {path} has schema version {found}, newer than this program's "
                  "{known}: use a newer TensorCal")
TENSORCAL_MESSAGE(RegNoInstrument, "reg_no_instrument", Severity::Error,
                  "{file} names no instrument (no session.instrument): give --instrument")
TENSORCAL_MESSAGE(RegDuplicate, "reg_duplicate", Severity::Error,
                  "{file} is already in the register as calibration {id} of {instrument}")
TENSORCAL_MESSAGE(RegNoCalibration, "reg_no_calibration", Severity::Error,
                  "no calibration {id} in the register")
TENSORCAL_MESSAGE(RegTooFewCalibrations, "reg_too_few_calibrations", Severity::Error,
                  "{instrument} has {n} {n|calibration|calibrations} in the register: a diff "
                  "needs two")
TENSORCAL_MESSAGE(RegNoPrevious, "reg_no_previous", Severity::Info,
                  "no earlier calibration of {instrument} in the register")
TENSORCAL_MESSAGE(RegUnknownParameter, "reg_unknown_parameter", Severity::Error,
                  "no parameter {name} in the calibrations of {instrument}")
TENSORCAL_MESSAGE(RegBadLimits, "reg_bad_limits", Severity::Error, "{file}: {reason}")
