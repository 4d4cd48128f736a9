<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>Ids</name>
    <message>
        <source>components</source>
        <translation>components</translation>
    </message>
    <message>
        <source>ct</source>
        <translation>ct</translation>
    </message>
    <message>
        <source>i1</source>
        <translation>i1</translation>
    </message>
    <message>
        <source>lm</source>
        <translation>lm</translation>
    </message>
    <message>
        <source>da-lm</source>
        <translation>da-lm</translation>
    </message>
    <message>
        <source>columns</source>
        <translation>columns</translation>
    </message>
    <message>
        <source>plan</source>
        <translation>plan</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>offset</translation>
    </message>
    <message>
        <source>offset+scale</source>
        <translation>offset+scale</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>dragonfly</source>
        <translation>dragonfly</translation>
    </message>
    <message>
        <source>levenberg-marquardt</source>
        <translation>levenberg-marquardt</translation>
    </message>
    <message>
        <source>covariance</source>
        <translation>covariance</translation>
    </message>
    <message>
        <source>robust-refit</source>
        <translation>robust-refit</translation>
    </message>
</context>
<context>
    <name>Messages</name>
    <message>
        <source>{n} complete {n|sample|samples} for {p} parameters: at least {min} needed</source>
        <translation>{n} complete {n|sample|samples} for {p} parameters: at least {min} needed</translation>
    </message>
    <message>
        <source>{n} {n|sample|samples} for {p} parameters: at least {min} needed</source>
        <translation>{n} {n|sample|samples} for {p} parameters: at least {min} needed</translation>
    </message>
    <message>
        <source>objective i1: I1 of the measured, non-symmetric tensor is 0 on a large set where the tensor is not 0; LM often stalls in these spurious minima (ct converges)</source>
        <translation>objective i1: I1 of the measured, non-symmetric tensor is 0 on a large set where the tensor is not 0; LM often stalls in these spurious minima (ct converges)</translation>
    </message>
    <message>
        <source>dragonfly result at the bound of {parameter} (box [{lower}, {upper}] in scaled units): consider wider DA bounds</source>
        <translation>dragonfly result at the bound of {parameter} (box [{lower}, {upper}] in scaled units): consider wider DA bounds</translation>
    </message>
    <message>
        <source>standard deviations from the components residual (the invariant residual is not differentiable where the tensor is 0)</source>
        <translation>standard deviations from the components residual (the invariant residual is not differentiable where the tensor is 0)</translation>
    </message>
    <message>
        <source>no total field given (--field) and no f_ref column: F = median |B| = {F} nT, so the absolute scale of the sensor is not determined</source>
        <translation>no total field given (--field) and no f_ref column: F = median |B| = {F} nT, so the absolute scale of the sensor is not determined</translation>
    </message>
    <message>
        <source>ellipsoid fit failed (readings do not span an ellipsoid): LM starts from a sphere</source>
        <translation>ellipsoid fit failed (readings do not span an ellipsoid): LM starts from a sphere</translation>
    </message>
    <message>
        <source>pipeline &apos;{pipeline}&apos; does not apply to the scalar model: LM from the ellipsoid fit</source>
        <translation>pipeline &apos;{pipeline}&apos; does not apply to the scalar model: LM from the ellipsoid fit</translation>
    </message>
    <message>
        <source>LM stopped at the iteration limit ({max})</source>
        <translation>LM stopped at the iteration limit ({max})</translation>
    </message>
    <message>
        <source>Jacobian not finite during LM</source>
        <translation>Jacobian not finite during LM</translation>
    </message>
    <message>
        <source>residual not finite at the start</source>
        <translation>residual not finite at the start</translation>
    </message>
    <message>
        <source>LM failed: {reason}</source>
        <translation>LM failed: {reason}</translation>
    </message>
    <message>
        <source>calibration cancelled</source>
        <translation>calibration cancelled</translation>
    </message>
    <message>
        <source>dragonfly cancelled</source>
        <translation>dragonfly cancelled</translation>
    </message>
    <message>
        <source>all {p} parameters determined (rank {rank} of {p}, condition number {condition})</source>
        <translation>all {p} parameters determined (rank {rank} of {p}, condition number {condition})</translation>
    </message>
    <message>
        <source> (rank {rank} of {p})</source>
        <translation> (rank {rank} of {p})</translation>
    </message>
    <message>
        <source>the {axis} column of P{sensor} cannot be separated from Q{sensor} (the field&apos;s {axis} component hardly varies: rotations about {axis} only?)</source>
        <translation>the {axis} column of P{sensor} cannot be separated from Q{sensor} (the field&apos;s {axis} component hardly varies: rotations about {axis} only?)</translation>
    </message>
    <message>
        <source>{names} not determined</source>
        <translation>{names} not determined</translation>
    </message>
    <message>
        <source>sensor {sensor}: {names} not determined</source>
        <translation>sensor {sensor}: {names} not determined</translation>
    </message>
    <message>
        <source>sensor {sensor}: offset, scale and non-orthogonality determined (condition number {condition})</source>
        <translation>sensor {sensor}: offset, scale and non-orthogonality determined (condition number {condition})</translation>
    </message>
    <message>
        <source>its rotation is not observable from |B| (P reported upper triangular, in the sensor&apos;s own x axis and x-y plane)</source>
        <translation>its rotation is not observable from |B| (P reported upper triangular, in the sensor&apos;s own x axis and x-y plane)</translation>
    </message>
    <message>
        <source>sensors 2-4 aligned to sensor 1 (the array frame is sensor 1&apos;s frame)</source>
        <translation>sensors 2-4 aligned to sensor 1 (the array frame is sensor 1&apos;s frame)</translation>
    </message>
    <message>
        <source>not identifiable: {verdict}</source>
        <translation>not identifiable: {verdict}</translation>
    </message>
    <message>
        <source>uniform field: closed-form linear least squares on the tensor components (the global optimum of sum C_T^2), then an LM polish on the {objective} residual</source>
        <translation>uniform field: closed-form linear least squares on the tensor components (the global optimum of sum C_T^2), then an LM polish on the {objective} residual</translation>
    </message>
    <message>
        <source>non-uniform field: the tensor is not 0, only its invariants are constant, so DA global search then LM on the {objective} residual with the constant c estimated (C_T is the invariant that converges; I1 of the measured tensor has spurious minima)</source>
        <translation>non-uniform field: the tensor is not 0, only its invariants are constant, so DA global search then LM on the {objective} residual with the constant c estimated (C_T is the invariant that converges; I1 of the measured tensor has spurious minima)</translation>
    </message>
    <message>
        <source>requested: closed-form linear least squares</source>
        <translation>requested: closed-form linear least squares</translation>
    </message>
    <message>
        <source>requested: {pipeline}</source>
        <translation>requested: {pipeline}</translation>
    </message>
    <message>
        <source>scalar model: LM on |P B + Q| - F from an algebraic ellipsoid fit</source>
        <translation>scalar model: LM on |P B + Q| - F from an algebraic ellipsoid fit</translation>
    </message>
    <message>
        <source>full model: sensor 1 by LM on |P B + Q| - F (ellipsoid-fit start), then sensors 2-4 aligned to corrected sensor 1 by closed-form linear least squares (uniform field)</source>
        <translation>full model: sensor 1 by LM on |P B + Q| - F (ellipsoid-fit start), then sensors 2-4 aligned to corrected sensor 1 by closed-form linear least squares (uniform field)</translation>
    </message>
    <message>
        <source>simulation truth: the corrections that undo the simulated sensor errors</source>
        <translation>simulation truth: the corrections that undo the simulated sensor errors</translation>
    </message>
    <message>
        <source>The calibration was computed from another log (SHA-256 {sha256}...): the statistics are those of this log.</source>
        <translation>The calibration was computed from another log (SHA-256 {sha256}...): the statistics are those of this log.</translation>
    </message>
    <message>
        <source>gradient signal over one baseline ({signal} nT) is under 20 times the noise ({noise} nT): the target is too far for the baseline</source>
        <translation>gradient signal over one baseline ({signal} nT) is under 20 times the noise ({noise} nT): the target is too far for the baseline</translation>
    </message>
    <message>
        <source>no calibration and no background log: uncorrected sensor errors enter the gradient directly</source>
        <translation>no calibration and no background log: uncorrected sensor errors enter the gradient directly</translation>
    </message>
    <message>
        <source>tensor ill-conditioned (condition {condition}): the moment is nearly perpendicular to the line of sight (dead zone)</source>
        <translation>tensor ill-conditioned (condition {condition}): the moment is nearly perpendicular to the line of sight (dead zone)</translation>
    </message>
    <message>
        <source>target within {baselines} baselines: closed-form finite-difference error ~{error} m</source>
        <translation>target within {baselines} baselines: closed-form finite-difference error ~{error} m</translation>
    </message>
    <message>
        <source>STAR (4 C_T / |grad C_T|) needs the tensor at several points and this log has one array position: range bracketed from NSS and |B| (within a factor of 2), no position</source>
        <translation>STAR (4 C_T / |grad C_T|) needs the tensor at several points and this log has one array position: range bracketed from NSS and |B| (within a factor of 2), no position</translation>
    </message>
    <message>
        <source>closed-form truncation error expected ~{error} m (2.3 (L/r)^2 r)</source>
        <translation>closed-form truncation error expected ~{error} m (2.3 (L/r)^2 r)</translation>
    </message>
    <message>
        <source>one sample: noise estimated from the fit residual</source>
        <translation>one sample: noise estimated from the fit residual</translation>
    </message>
    <message>
        <source>the data do not determine the position (singular fit Jacobian)</source>
        <translation>the data do not determine the position (singular fit Jacobian)</translation>
    </message>
    <message>
        <source>position poorly determined: sd {sd} m at {distance} m</source>
        <translation>position poorly determined: sd {sd} m at {distance} m</translation>
    </message>
    <message>
        <source>z sign ambiguous: the mirror position (z = {z} m) fits within 3 sigma of the noise (the array is planar; a background log resolves it)</source>
        <translation>z sign ambiguous: the mirror position (z = {z} m) fits within 3 sigma of the noise (the array is planar; a background log resolves it)</translation>
    </message>
    <message>
        <source>fit residual {residual} nT is {ratio} times the noise: the data do not fit one dipole (sensor errors, a second source, or motion)</source>
        <translation>fit residual {residual} nT is {ratio} times the noise: the data do not fit one dipole (sensor errors, a second source, or motion)</translation>
    </message>
    <message>
        <source>a two-pass log cannot be split by segment for positioning: log target and background as separate files</source>
        <translation>a two-pass log cannot be split by segment for positioning: log target and background as separate files</translation>
    </message>
    <message>
        <source>the log has a segment column with &quot;background&quot; but no segment named &quot;target&quot;</source>
        <translation>the log has a segment column with &quot;background&quot; but no segment named &quot;target&quot;</translation>
    </message>
    <message>
        <source>the background log&apos;s layout differs from the target log&apos;s</source>
        <translation>the background log&apos;s layout differs from the target log&apos;s</translation>
    </message>
    <message>
        <source>the background log has no sample with every sensor measured</source>
        <translation>the background log has no sample with every sensor measured</translation>
    </message>
    <message>
        <source>no target sample with every sensor measured (segment &quot;target&quot;)</source>
        <translation>no target sample with every sensor measured (segment &quot;target&quot;)</translation>
    </message>
    <message>
        <source>positioning needs a four-sensor tensor array (layout=cross)</source>
        <translation>positioning needs a four-sensor tensor array (layout=cross)</translation>
    </message>
    <message>
        <source>no target samples</source>
        <translation>no target samples</translation>
    </message>
    <message>
        <source>the correction has fewer than 4 sensors</source>
        <translation>the correction has fewer than 4 sensors</translation>
    </message>
    <message>
        <source>target readings are not finite</source>
        <translation>target readings are not finite</translation>
    </message>
    <message>
        <source>range from invariants needs the anomaly: give a background log (or a &quot;background&quot; segment)</source>
        <translation>range from invariants needs the anomaly: give a background log (or a &quot;background&quot; segment)</translation>
    </message>
    <message>
        <source>the closed form needs the anomaly B: give a background log (or a &quot;background&quot; segment), or use the fit</source>
        <translation>the closed form needs the anomaly B: give a background log (or a &quot;background&quot; segment), or use the fit</translation>
    </message>
    <message>
        <source>the tensor is singular: no closed-form position</source>
        <translation>the tensor is singular: no closed-form position</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelled</translation>
    </message>
    <message>
        <source>the dipole fit found no solution</source>
        <translation>the dipole fit found no solution</translation>
    </message>
    <message>
        <source>The plan has no steps.</source>
        <translation>The plan has no steps.</translation>
    </message>
    <message>
        <source>Step {number} of {of}: {action}</source>
        <translation>Step {number} of {of}: {action}</translation>
    </message>
    <message>
        <source>Pass A (sensors at 1 &amp; 3), step {number} of {of}: {action}</source>
        <translation>Pass A (sensors at 1 &amp; 3), step {number} of {of}: {action}</translation>
    </message>
    <message>
        <source>Pass B (sensors at 2 &amp; 4), step {number} of {of}: {action}</source>
        <translation>Pass B (sensors at 2 &amp; 4), step {number} of {of}: {action}</translation>
    </message>
    <message>
        <source>turn the table to {heading}°, hold {hold} s.</source>
        <translation>turn the table to {heading}°, hold {hold} s.</translation>
    </message>
    <message>
        <source>tilt the vertical axis to {tilt}° about {axis}, turn the table to {heading}°, hold {hold} s.</source>
        <translation>tilt the vertical axis to {tilt}° about {axis}, turn the table to {heading}°, hold {hold} s.</translation>
    </message>
    <message>
        <source>Next: {step}</source>
        <translation>Next: {step}</translation>
    </message>
    <message>
        <source>Pass A done. Move the sensors to positions 2 &amp; 4, then repeat the steps. {next}</source>
        <translation>Pass A done. Move the sensors to positions 2 &amp; 4, then repeat the steps. {next}</translation>
    </message>
    <message>
        <source>Hold still: {held} of {hold} s. {next}</source>
        <translation>Hold still: {held} of {hold} s. {next}</translation>
    </message>
    <message>
        <source>{n|The one step|All {n} steps} recorded: open the Calibrate tab.</source>
        <translation>{n|The one step|All {n} steps} recorded: open the Calibrate tab.</translation>
    </message>
    <message>
        <source>Enough data: {n} orientations, coverage {coverage} %, quick calibration identifiable (max C_T {ct_before} -&gt; {ct_after} nT/m).</source>
        <translation>Enough data: {n} orientations, coverage {coverage} %, quick calibration identifiable (max C_T {ct_before} -&gt; {ct_after} nT/m).</translation>
    </message>
    <message>
        <source>Not enough data yet: {missing}.</source>
        <translation>Not enough data yet: {missing}.</translation>
    </message>
    <message>
        <source>the quick calibration is not identifiable yet (turn about another axis)</source>
        <translation>the quick calibration is not identifiable yet (turn about another axis)</translation>
    </message>
    <message>
        <source>{n} of {min} orientations recorded</source>
        <translation>{n} of {min} orientations recorded</translation>
    </message>
    <message>
        <source>coverage {coverage} % of the {min} % needed</source>
        <translation>coverage {coverage} % of the {min} % needed</translation>
    </message>
    <message>
        <source>{file}, line {line}: {reason}</source>
        <translation>{file}, line {line}: {reason}</translation>
    </message>
    <message>
        <source>unknown keyword &apos;{word}&apos; (a line is hold_s, move_s, two_pass, tolerance_deg or step)</source>
        <translation>unknown keyword &apos;{word}&apos; (a line is hold_s, move_s, two_pass, tolerance_deg or step)</translation>
    </message>
    <message>
        <source>{key} needs one number of seconds (hold_s above 0, move_s 0 or more), got &apos;{text}&apos;</source>
        <translation>{key} needs one number of seconds (hold_s above 0, move_s 0 or more), got &apos;{text}&apos;</translation>
    </message>
    <message>
        <source>two_pass needs yes or no, got &apos;{text}&apos;</source>
        <translation>two_pass needs yes or no, got &apos;{text}&apos;</translation>
    </message>
    <message>
        <source>a step is &apos;step x|y TILT HEADING&apos; (tilt axis, then degrees: tilt within 180, heading within 360), got &apos;{text}&apos;</source>
        <translation>a step is &apos;step x|y TILT HEADING&apos; (tilt axis, then degrees: tilt within 180, heading within 360), got &apos;{text}&apos;</translation>
    </message>
    <message>
        <source>more than {max} steps</source>
        <translation>more than {max} steps</translation>
    </message>
    <message>
        <source>{file} lists no step (a line &apos;step x 0 0&apos; is one)</source>
        <translation>{file} lists no step (a line &apos;step x 0 0&apos; is one)</translation>
    </message>
    <message>
        <source>{file} cannot be read: {reason}</source>
        <translation>{file} cannot be read: {reason}</translation>
    </message>
    <message>
        <source>{file} is larger than {max_kB} kB: not a plan</source>
        <translation>{file} is larger than {max_kB} kB: not a plan</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>{n} {n|parameter is|parameters are} determined but imprecise (noise-limited, not a missing rotation): {list}</source>
        <translation>{n} {n|parameter is|parameters are} determined but imprecise (noise-limited, not a missing rotation): {list}</translation>
    </message>
    <message>
        <source>the {stage} stage stopped without meeting its tolerances: {reason}</source>
        <translation>the {stage} stage stopped without meeting its tolerances: {reason}</translation>
    </message>
    <message>
        <source>the correction makes the data worse: {quantity} RMS {after} {unit} after, {before} {unit} before</source>
        <translation>the correction makes the data worse: {quantity} RMS {after} {unit} after, {before} {unit} before</translation>
    </message>
    <message>
        <source>{n} {n|sample|samples} with a residual beyond the outlier threshold (chi-square 0.9999 of the MAD noise {sigma} {unit}) down-weighted by the {loss} loss; {where}: {list}</source>
        <translation>{n} {n|sample|samples} with a residual beyond the outlier threshold (chi-square 0.9999 of the MAD noise {sigma} {unit}) down-weighted by the {loss} loss; {where}: {list}</translation>
    </message>
    <message>
        <source>robust loss not applied to the {objective} objective: the fit is least squares, so outliers weigh fully</source>
        <translation>robust loss not applied to the {objective} objective: the fit is least squares, so outliers weigh fully</translation>
    </message>
    <message>
        <source>overfitting: the held-out residual ({held_out} {unit} RMS) is {ratio} times the in-sample one ({in_sample} {unit}); more attitudes would fix it</source>
        <translation>overfitting: the held-out residual ({held_out} {unit} RMS) is {ratio} times the in-sample one ({in_sample} {unit}); more attitudes would fix it</translation>
    </message>
    <message>
        <source>held-out {quantity} RMS {held_out} {unit}: at the noise floor ({floor} {unit} from the estimated sensor noise)</source>
        <translation>held-out {quantity} RMS {held_out} {unit}: at the noise floor ({floor} {unit} from the estimated sensor noise)</translation>
    </message>
    <message>
        <source>held-out {quantity} RMS {held_out} {unit}: {ratio} times the noise floor ({floor} {unit} from the estimated sensor noise): model error remains</source>
        <translation>held-out {quantity} RMS {held_out} {unit}: {ratio} times the noise floor ({floor} {unit} from the estimated sensor noise): model error remains</translation>
    </message>
    <message>
        <source>held-out {quantity} RMS {held_out} {unit}: the noise floor is unknown (consecutive samples do not resolve the sensor noise: the attitude changes too much between samples); hold each attitude for a few samples, or turn slower, to measure it</source>
        <translation>held-out {quantity} RMS {held_out} {unit}: the noise floor is unknown (consecutive samples do not resolve the sensor noise: the attitude changes too much between samples); hold each attitude for a few samples, or turn slower, to measure it</translation>
    </message>
    <message>
        <source>no total field given (--field) and no f_ref column: F = {field} nT, the geometric-mean radius of the fitted ellipsoid (det P = 1: the sensor keeps its own mean gain), so the absolute scale of the sensor is not determined</source>
        <translation>no total field given (--field) and no f_ref column: F = {field} nT, the geometric-mean radius of the fitted ellipsoid (det P = 1: the sensor keeps its own mean gain), so the absolute scale of the sensor is not determined</translation>
    </message>
    <message>
        <source>the site gradient needs the array's attitude: the log has no qw,qx,qy,qz columns (log them from the turntable encoder or an IMU, or use --attitude plan for a guided turntable log with a step column)</source>
        <translation>the site gradient needs the array's attitude: the log has no qw,qx,qy,qz columns (log them from the turntable encoder or an IMU, or use --attitude plan for a guided turntable log with a step column)</translation>
    </message>
    <message>
        <source>temperature coefficients not identifiable: the samples span {span_C} degC, less than {min_C} degC (log a warm-up, or a second rotation at another temperature)</source>
        <translation>temperature coefficients not identifiable: the samples span {span_C} degC, less than {min_C} degC (log a warm-up, or a second rotation at another temperature)</translation>
    </message>
    <message>
        <source>logging the array's attitude (qw,qx,qy,qz, or a guided log's step with --attitude plan) makes the site gradient identifiable: calibrate with --site-gradient</source>
        <translation>logging the array's attitude (qw,qx,qy,qz, or a guided log's step with --attitude plan) makes the site gradient identifiable: calibrate with --site-gradient</translation>
    </message>
    <message>
        <source>site terms: closed-form linear least squares on the tensor components jointly with the site gradient G_lab (attitudes: {attitude}), then a Gauss-Newton polish</source>
        <translation>site terms: closed-form linear least squares on the tensor components jointly with the site gradient G_lab (attitudes: {attitude}), then a Gauss-Newton polish</translation>
    </message>
    <message>
        <source>site terms: closed-form linear least squares on the tensor components jointly with the temperature terms ({model}), then a Gauss-Newton polish</source>
        <translation>site terms: closed-form linear least squares on the tensor components jointly with the temperature terms ({model}), then a Gauss-Newton polish</translation>
    </message>
    <message>
        <source>site terms: closed-form linear least squares on the tensor components jointly with the site gradient G_lab (attitudes: {attitude}) and the temperature terms ({model}), then a Gauss-Newton polish</source>
        <translation>site terms: closed-form linear least squares on the tensor components jointly with the site gradient G_lab (attitudes: {attitude}) and the temperature terms ({model}), then a Gauss-Newton polish</translation>
    </message>
    <message>
        <source>the site gradient and temperature terms need the paper model on the cross layout (the full and scalar models: not yet)</source>
        <translation>the site gradient and temperature terms need the paper model on the cross layout (the full and scalar models: not yet)</translation>
    </message>
    <message>
        <source>the site gradient and temperature terms are fitted on the tensor components; objective {objective} would not see them (leave the objective automatic)</source>
        <translation>the site gradient and temperature terms are fitted on the tensor components; objective {objective} would not see them (leave the objective automatic)</translation>
    </message>
    <message>
        <source>the calibration has a site gradient but this log has no attitudes: C_T after includes the site&apos;s own gradient</source>
        <translation>the calibration has a site gradient but this log has no attitudes: C_T after includes the site&apos;s own gradient</translation>
    </message>
    <message>
        <source>{file} is marked not identifiable: the data did not determine this calibration; the export says so</source>
        <translation>{file} is marked not identifiable: the data did not determine this calibration; the export says so</translation>
    </message>
    <message>
        <source>{file}: this calibration made C_T worse (RMS {before} -&gt; {after} nT/m)</source>
        <translation>{file}: this calibration made C_T worse (RMS {before} -&gt; {after} nT/m)</translation>
    </message>
    <message>
        <source>{file}: the calibration's outcome is {outcome}, not calibrated: do not use it; the export says so</source>
        <translation>{file}: the calibration's outcome is {outcome}, not calibrated: do not use it; the export says so</translation>
    </message>
    <message>
        <source>the array moves in the {data} data: sensor 1's field direction turns by up to {angle} deg between samples {first} and {last}, where the noise explains {limit} deg; locating needs the array and the target still: use a static stretch (mark the target and background while the array is still)</source>
        <translation>the array moves in the {data} data: sensor 1's field direction turns by up to {angle} deg between samples {first} and {last}, where the noise explains {limit} deg; locating needs the array and the target still: use a static stretch (mark the target and background while the array is still)</translation>
    </message>
    <message>
        <source>no row of {file} has every sensor measured: the tensor and C_T columns are all dummies (*)</source>
        <translation>no row of {file} has every sensor measured: the tensor and C_T columns are all dummies (*)</translation>
    </message>
    <message>
        <source>calibrated on {kept} of {n} {n|sample|samples}</source>
        <translation>calibrated on {kept} of {n} {n|sample|samples}</translation>
    </message>
    <message>
        <source>time window {t0} s to {t1} s ({n} {n|sample|samples} outside it)</source>
        <translation>time window {t0} s to {t1} s ({n} {n|sample|samples} outside it)</translation>
    </message>
    <message>
        <source>excluded by the operator: {t0} s to {t1} s ({n} {n|sample|samples})</source>
        <translation>excluded by the operator: {t0} s to {t1} s ({n} {n|sample|samples})</translation>
    </message>
    <message>
        <source>excluded as moving: {t0} s to {t1} s ({n} {n|sample|samples})</source>
        <translation>excluded as moving: {t0} s to {t1} s ({n} {n|sample|samples})</translation>
    </message>
    <message>
        <source>excluded as outliers of an earlier fit: {n} {n|sample|samples}</source>
        <translation>excluded as outliers of an earlier fit: {n} {n|sample|samples}</translation>
    </message>
    <message>
        <source>moving segments detected with a stillness threshold of {still} nT (from the noise)</source>
        <translation>moving segments detected with a stillness threshold of {still} nT (from the noise)</translation>
    </message>
    <message>
        <source>no static segment found (stillness threshold {still} nT): no sample was excluded as moving</source>
        <translation>no static segment found (stillness threshold {still} nT): no sample was excluded as moving</translation>
    </message>
    <message>
        <source>{n} {n|unreadable row was|unreadable rows were} skipped (lines {lines})</source>
        <translation>{n} {n|unreadable row was|unreadable rows were} skipped (lines {lines})</translation>
    </message>
    <message>
        <source>the time window and exclusions leave no sample of {n} {n|sample|samples}</source>
        <translation>the time window and exclusions leave no sample of {n} {n|sample|samples}</translation>
    </message>
    <message>
        <source>Recovered {n} {n|sample|samples} from {file}.</source>
        <translation>Recovered {n} {n|sample|samples} from {file}.</translation>
    </message>
    <message>
        <source>The final row (line {line}) was cut off by the interruption and was dropped.</source>
        <translation>The final row (line {line}) was cut off by the interruption and was dropped.</translation>
    </message>
    <message>
        <source>{n} unreadable {n|row was|rows were} skipped (first: {first}).</source>
        <translation>{n} unreadable {n|row was|rows were} skipped (first: {first}).</translation>
    </message>
    <message>
        <source>Rotation {rotation}, at another temperature: {next}</source>
        <translation>Rotation {rotation}, at another temperature: {next}</translation>
    </message>
    <message>
        <source>Temperature span so far {span_C} degC ({low_C} to {high_C} degC): enough for the temperature term (at least {min_C} degC).</source>
        <translation>Temperature span so far {span_C} degC ({low_C} to {high_C} degC): enough for the temperature term (at least {min_C} degC).</translation>
    </message>
    <message>
        <source>Temperature span so far {span_C} degC ({low_C} to {high_C} degC): the temperature term needs at least {min_C} degC, else its coefficients are not identifiable. Repeat the rotation at another temperature.</source>
        <translation>Temperature span so far {span_C} degC ({low_C} to {high_C} degC): the temperature term needs at least {min_C} degC, else its coefficients are not identifiable. Repeat the rotation at another temperature.</translation>
    </message>
    <message>
        <source>Enough data: {n} orientations, coverage {coverage} %. One sensor: no gradient tensor, so no quick C_T check.</source>
        <translation>Enough data: {n} orientations, coverage {coverage} %. One sensor: no gradient tensor, so no quick C_T check.</translation>
    </message>
    <message>
        <source>stopped: the cost no longer decreased (relative change below {tolerance})</source>
        <translation>stopped: the cost no longer decreased (relative change below {tolerance})</translation>
    </message>
    <message>
        <source>stopped: steps became negligibly small (relative step below {tolerance})</source>
        <translation>stopped: steps became negligibly small (relative step below {tolerance})</translation>
    </message>
    <message>
        <source>stopped: the slope of the cost became negligibly small (below {tolerance})</source>
        <translation>stopped: the slope of the cost became negligibly small (below {tolerance})</translation>
    </message>
    <message>
        <source>stopped: no step could decrease the cost further</source>
        <translation>stopped: no step could decrease the cost further</translation>
    </message>
    <message>
        <source>stopped: the robust weights settled (largest change below {tolerance})</source>
        <translation>stopped: the robust weights settled (largest change below {tolerance})</translation>
    </message>
    <message>
        <source>stopped at the iteration limit ({max}) before converging</source>
        <translation>stopped at the iteration limit ({max}) before converging</translation>
    </message>
    <message>
        <source>stopped: the solver failed (its own reason is in the stage details)</source>
        <translation>stopped: the solver failed (its own reason is in the stage details)</translation>
    </message>
    <message>
        <source>stopped: converged</source>
        <translation>stopped: converged</translation>
    </message>
    <message>
        <source>the date {date} is outside IGRF-14 ({first} to {last}): the model is not extrapolated</source>
        <translation>the date {date} is outside IGRF-14 ({first} to {last}): the model is not extrapolated</translation>
    </message>
    <message>
        <source>latitude {lat} is outside -90 to 90 degrees</source>
        <translation>latitude {lat} is outside -90 to 90 degrees</translation>
    </message>
    <message>
        <source>height {alt} is outside -100 km to 1000 km above the WGS84 ellipsoid</source>
        <translation>height {alt} is outside -100 km to 1000 km above the WGS84 ellipsoid</translation>
    </message>
    <message>
        <source>attitude balance (cells) is not available with the site gradient and temperature terms: their fit is not weighted (use balance none)</source>
        <translation>attitude balance (cells) is not available with the site gradient and temperature terms: their fit is not weighted (use balance none)</translation>
    </message>
    <message>
        <source>tolerance_deg needs one angle in degrees above 0 and at most 45, got &apos;{text}&apos;</source>
        <translation>tolerance_deg needs one angle in degrees above 0 and at most 45, got &apos;{text}&apos;</translation>
    </message>
    <message>
        <source>{n|The one step|All {n} steps} recorded, but the data are not enough yet: see the box below.</source>
        <translation>{n|The one step|All {n} steps} recorded, but the data are not enough yet: see the box below.</translation>
    </message>
    <message>
        <source>This attitude matches no step of the plan within {tolerance}: it counts as an extra orientation. {next}</source>
        <translation>This attitude matches no step of the plan within {tolerance}: it counts as an extra orientation. {next}</translation>
    </message>
    <message>
        <source>above the noise floor: {advice}</source>
        <translation>above the noise floor: {advice}</translation>
    </message>
    <message>
        <source>the log has attitudes: estimate the site gradient</source>
        <translation>the log has attitudes: estimate the site gradient</translation>
    </message>
    <message>
        <source>the log has temperatures: add the temperature term</source>
        <translation>the log has temperatures: add the temperature term</translation>
    </message>
    <message>
        <source>the site terms the log allows are in the fit: look for iron that moved near the array, or hold each attitude longer</source>
        <translation>the site terms the log allows are in the fit: look for iron that moved near the array, or hold each attitude longer</translation>
    </message>
    <message>
        <source>the log has neither attitudes nor temperatures: log them to estimate the site gradient or the temperature term</source>
        <translation>the log has neither attitudes nor temperatures: log them to estimate the site gradient or the temperature term</translation>
    </message>
</context>
<context>
    <name>ParamRows</name>
    <message>
        <source>Sensor %1</source>
        <translation>Sensor %1</translation>
    </message>
    <message>
        <source>n/d</source>
        <translation>n/d</translation>
    </message>
    <message>
        <source>P row %1</source>
        <translation>P row %1</translation>
    </message>
    <message>
        <source>Q (nT)</source>
        <translation>Q (nT)</translation>
    </message>
    <message>
        <source>scale factor (x, y, z)</source>
        <translation>scale factor (x, y, z)</translation>
    </message>
    <message>
        <source>non-orthogonality (xy, xz, yz), deg</source>
        <translation>non-orthogonality (xy, xz, yz), deg</translation>
    </message>
    <message>
        <source>misalignment (x, y, z), deg</source>
        <translation>misalignment (x, y, z), deg</translation>
    </message>
    <message>
        <source>offset B0 (x, y, z), nT</source>
        <translation>offset B0 (x, y, z), nT</translation>
    </message>
    <message>
        <source>0 (fixed: upper-triangular P)</source>
        <translation>0 (fixed: upper-triangular P)</translation>
    </message>
    <message>
        <source>not observable from |B|</source>
        <translation>not observable from |B|</translation>
    </message>
</context>
<context>
    <name>PositioningRows</name>
    <message>
        <source>Method</source>
        <translation>Method</translation>
    </message>
    <message>
        <source>True position (m)</source>
        <translation>True position (m)</translation>
    </message>
    <message>
        <source>True moment (A m^2)</source>
        <translation>True moment (A m^2)</translation>
    </message>
    <message>
        <source>Before correction</source>
        <translation>Before correction</translation>
    </message>
    <message>
        <source>After correction</source>
        <translation>After correction</translation>
    </message>
    <message>
        <source>Uncorrected</source>
        <translation>Uncorrected</translation>
    </message>
    <message>
        <source>status</source>
        <translation>status</translation>
    </message>
    <message>
        <source>position (m)</source>
        <translation>position (m)</translation>
    </message>
    <message>
        <source>position sd (m)</source>
        <translation>position sd (m)</translation>
    </message>
    <message>
        <source>distance (m)</source>
        <translation>distance (m)</translation>
    </message>
    <message>
        <source>distance error (m)</source>
        <translation>distance error (m)</translation>
    </message>
    <message>
        <source>moment (A m^2)</source>
        <translation>moment (A m^2)</translation>
    </message>
    <message>
        <source>|moment| (A m^2)</source>
        <translation>|moment| (A m^2)</translation>
    </message>
    <message>
        <source>fit residual rms (nT)</source>
        <translation>fit residual rms (nT)</translation>
    </message>
    <message>
        <source>warnings</source>
        <translation>warnings</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>euler</source>
        <translation>euler</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>fit</translation>
    </message>
    <message>
        <source>star</source>
        <translation>star</translation>
    </message>
    <message>
        <source>, uniform background fitted</source>
        <translation>, uniform background fitted</translation>
    </message>
    <message>
        <source>, background log subtracted</source>
        <translation>, background log subtracted</translation>
    </message>
</context>
<context>
    <name>QMenu</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Language</translation>
    </message>
    <message>
        <source>The language changes when TensorCal is restarted.</source>
        <translation>The language changes when TensorCal is restarted.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>&lt;h2&gt;Nothing to calibrate yet&lt;/h2&gt;&lt;p&gt;Connect a device, open a log, or start the demo (File menu or the Acquire tab).&lt;/p&gt;&lt;p&gt;Then rotate the array through many attitudes and press &lt;b&gt;Calibrate&lt;/b&gt; (Ctrl+K).&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Nothing to calibrate yet&lt;/h2&gt;&lt;p&gt;Connect a device, open a log, or start the demo (File menu or the Acquire tab).&lt;/p&gt;&lt;p&gt;Then rotate the array through many attitudes and press &lt;b&gt;Calibrate&lt;/b&gt; (Ctrl+K).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Cannot create the journal folder %1.</source>
        <translation>Cannot create the journal folder %1.</translation>
    </message>
    <message>
        <source>%1: no such device (unplugged, or the path is wrong).</source>
        <translation>%1: no such device (unplugged, or the path is wrong).</translation>
    </message>
    <message>
        <source>%1: permission denied, or the port is open in another program (on Linux, add yourself to the &apos;dialout&apos; group).</source>
        <translation>%1: permission denied, or the port is open in another program (on Linux, add yourself to the &apos;dialout&apos; group).</translation>
    </message>
    <message>
        <source>%1: already open.</source>
        <translation>%1: already open.</translation>
    </message>
    <message>
        <source>%1: the device disappeared (unplugged or hung up).</source>
        <translation>%1: the device disappeared (unplugged or hung up).</translation>
    </message>
    <message>
        <source>%1: the device refused the settings (%2).</source>
        <translation>%1: the device refused the settings (%2).</translation>
    </message>
    <message>
        <source>%1: timed out.</source>
        <translation>%1: timed out.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>| Ctrl+1, Ctrl+2, Ctrl+3 | Acquire, Calibrate, Positioning tab |</source>
        <translation>| Ctrl+1, Ctrl+2, Ctrl+3 | Acquire, Calibrate, Positioning tab |</translation>
    </message>
    <message>
        <source>| Keys | Does |</source>
        <translation>| Keys | Does |</translation>
    </message>
    <message>
        <source>The manual is not part of this build.</source>
        <translation>The manual is not part of this build.</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Keyboard shortcuts</translation>
    </message>
    <message>
        <source>TensorCal manual</source>
        <translation>TensorCal manual</translation>
    </message>
    <message>
        <source>%1: the device stopped answering (unplugged or hung up).</source>
        <translation>%1: the device stopped answering (unplugged or hung up).</translation>
    </message>
    <message>
        <source>gradient (attitudes: %1)</source>
        <translation>gradient (attitudes: %1)</translation>
    </message>
    <message>
        <source>temperature: %1</source>
        <translation>temperature: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>not recorded in the log</source>
        <translation>not recorded in the log</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>samples</translation>
    </message>
    <message>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>median</source>
        <translation>median</translation>
    </message>
    <message>
        <source>95th percentile</source>
        <translation>95th percentile</translation>
    </message>
    <message>
        <source>before correction</source>
        <translation>before correction</translation>
    </message>
    <message>
        <source>after correction</source>
        <translation>after correction</translation>
    </message>
    <message>
        <source>TensorCal calibration report</source>
        <translation>TensorCal calibration report</translation>
    </message>
    <message>
        <source>TensorCal %1 calibration report, %2, log SHA-256 %3</source>
        <translation>TensorCal %1 calibration report, %2, log SHA-256 %3</translation>
    </message>
    <message>
        <source>Calibration report</source>
        <translation>Calibration report</translation>
    </message>
    <message>
        <source>Cross-shaped magnetic gradient tensor array, %1 sensors, baseline %2 m</source>
        <translation>Cross-shaped magnetic gradient tensor array, %1 sensors, baseline %2 m</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>Date (UTC)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>not recorded</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>Site</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>Instrument</translation>
    </message>
    <message>
        <source>Array serials</source>
        <translation>Array serials</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Log</translation>
    </message>
    <message>
        <source>Log SHA-256</source>
        <translation>Log SHA-256</translation>
    </message>
    <message>
        <source>Calibration file</source>
        <translation>Calibration file</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>Procedure</translation>
    </message>
    <message>
        <source>Tensor norm C_T before and after correction</source>
        <translation>Tensor norm C_T before and after correction</translation>
    </message>
    <message>
        <source>Distribution of C_T</source>
        <translation>Distribution of C_T</translation>
    </message>
    <message>
        <source>Invariant I1</source>
        <translation>Invariant I1</translation>
    </message>
    <message>
        <source>Estimated parameters (value ± standard deviation)</source>
        <translation>Estimated parameters (value ± standard deviation)</translation>
    </message>
    <message>
        <source>%1: the values below are what the solver reached, not a usable calibration.</source>
        <translation>%1: the values below are what the solver reached, not a usable calibration.</translation>
    </message>
    <message>
        <source>Correction B = P B_m + Q per sensor; sensors not listed are references (identity).</source>
        <translation>Correction B = P B_m + Q per sensor; sensors not listed are references (identity).</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Term</translation>
    </message>
    <message>
        <source>column 1 / x</source>
        <translation>column 1 / x</translation>
    </message>
    <message>
        <source>column 2 / y</source>
        <translation>column 2 / y</translation>
    </message>
    <message>
        <source>column 3 / z</source>
        <translation>column 3 / z</translation>
    </message>
    <message>
        <source>Physical errors</source>
        <translation>Physical errors</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Quantity</translation>
    </message>
    <message>
        <source>Identifiability</source>
        <translation>Identifiability</translation>
    </message>
    <message>
        <source>The data determine every estimated parameter.</source>
        <translation>The data determine every estimated parameter.</translation>
    </message>
    <message>
        <source>The data do NOT determine every estimated parameter.</source>
        <translation>The data do NOT determine every estimated parameter.</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Warnings</translation>
    </message>
    <message>
        <source>None.</source>
        <translation>None.</translation>
    </message>
    <message>
        <source>Solver summary</source>
        <translation>Solver summary</translation>
    </message>
    <message>
        <source>Positioning check</source>
        <translation>Positioning check</translation>
    </message>
    <message>
        <source>The log holds %1 samples, %2 of them complete (every sensor measured); %3 were used after the exclusions. The %4 model was fitted with the %5 objective by the %6 pipeline%7. In a uniform field every rotation invariant of the gradient tensor is zero at every attitude, so the invariants after correction measure what is left of the differential sensor errors.</source>
        <translation>The log holds %1 samples, %2 of them complete (every sensor measured); %3 were used after the exclusions. The %4 model was fitted with the %5 objective by the %6 pipeline%7. In a uniform field every rotation invariant of the gradient tensor is zero at every attitude, so the invariants after correction measure what is left of the differential sensor errors.</translation>
    </message>
    <message>
        <source>(date not recorded)</source>
        <translation>(date not recorded)</translation>
    </message>
    <message>
        <source>(version not recorded)</source>
        <translation>(version not recorded)</translation>
    </message>
    <message>
        <source>Calibrated by</source>
        <translation>Calibrated by</translation>
    </message>
    <message>
        <source>Calibrated from log</source>
        <translation>Calibrated from log</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Fit</translation>
    </message>
    <message>
        <source>TensorCal %1 on %2</source>
        <translation>TensorCal %1 on %2</translation>
    </message>
    <message>
        <source>Total field error | |B| - F |</source>
        <translation>Total field error | |B| - F |</translation>
    </message>
    <message>
        <source>| |B| - F | (nT)</source>
        <translation>| |B| - F | (nT)</translation>
    </message>
    <message>
        <source>Report written by</source>
        <translation>Report written by</translation>
    </message>
    <message>
        <source>Their standard deviations are propagated to first order from those of P and Q, taking the entries as independent (correlations are not kept), so they are indicative.</source>
        <translation>Their standard deviations are propagated to first order from those of P and Q, taking the entries as independent (correlations are not kept), so they are indicative.</translation>
    </message>
    <message>
        <source>From P = (T L A)^-1, Q = -P B0: scale factors from L, non-orthogonality from A, misalignment from the rotation T (degrees), offsets B0 = -(T L A) Q (nT).</source>
        <translation>From P = (T L A)^-1, Q = -P B0: scale factors from L, non-orthogonality from A, misalignment from the rotation T (degrees), offsets B0 = -(T L A) Q (nT).</translation>
    </message>
    <message>
        <source>Data preparation</source>
        <translation>Data preparation</translation>
    </message>
    <message>
        <source>Three-axis magnetometer, one sensor</source>
        <translation>Three-axis magnetometer, one sensor</translation>
    </message>
    <message>
        <source>The log holds %1 samples, %2 of them used. The %3 model was fitted by the %4 pipeline%5: the length of the corrected reading, |P B + Q|, is fitted to the total field F, so | |B| - F | after correction measures what is left of the sensor&apos;s scale, non-orthogonality and offset errors. Its rotation is not observable from |B|.</source>
        <translation>The log holds %1 samples, %2 of them used. The %3 model was fitted by the %4 pipeline%5: the length of the corrected reading, |P B + Q|, is fitted to the total field F, so | |B| - F | after correction measures what is left of the sensor&apos;s scale, non-orthogonality and offset errors. Its rotation is not observable from |B|.</translation>
    </message>
    <message>
        <source>Distribution of | |B| - F |</source>
        <translation>Distribution of | |B| - F |</translation>
    </message>
    <message>
        <source>Report date (UTC)</source>
        <translation>Report date (UTC)</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <source>Acquired (UTC)</source>
        <translation>Acquired (UTC)</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 to %2</translation>
    </message>
    <message>
        <source>Logged by</source>
        <translation>Logged by</translation>
    </message>
</context>
<context>
    <name>Results</name>
    <message>
        <source>.</source>
        <comment>full stop</comment>
        <translation>.</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>Calibrated</translation>
    </message>
    <message>
        <source>Not identifiable: do not use this calibration</source>
        <translation>Not identifiable: do not use this calibration</translation>
    </message>
    <message>
        <source>Not converged: do not use this calibration</source>
        <translation>Not converged: do not use this calibration</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Cancelled</translation>
    </message>
    <message>
        <source>Calibration failed</source>
        <translation>Calibration failed</translation>
    </message>
    <message>
        <source>max %1, RMS %2, median %3, p95 %4 %5</source>
        <translation>max %1, RMS %2, median %3, p95 %4 %5</translation>
    </message>
    <message>
        <source>paper (sensors 3, 4 relative to 1, 2)</source>
        <translation>paper (sensors 3, 4 relative to 1, 2)</translation>
    </message>
    <message>
        <source>full (one orthogonal frame)</source>
        <translation>full (one orthogonal frame)</translation>
    </message>
    <message>
        <source>scalar (one sensor)</source>
        <translation>scalar (one sensor)</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt</source>
        <translation>Levenberg-Marquardt</translation>
    </message>
    <message>
        <source>DA-LM</source>
        <translation>DA-LM</translation>
    </message>
    <message>
        <source>tensor components</source>
        <translation>tensor components</translation>
    </message>
    <message>
        <source>C_T - c</source>
        <translation>C_T - c</translation>
    </message>
    <message>
        <source>I1 - c</source>
        <translation>I1 - c</translation>
    </message>
    <message>
        <source>total field |B| - F</source>
        <translation>total field |B| - F</translation>
    </message>
    <message>
        <source> (requested: %1)</source>
        <translation> (requested: %1)</translation>
    </message>
    <message>
        <source>Pipeline: %1</source>
        <translation>Pipeline: %1</translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>Why: %1</translation>
    </message>
    <message>
        <source>Model: %1; objective: %2</source>
        <translation>Model: %1; objective: %2</translation>
    </message>
    <message>
        <source>Final cost %1; Jacobian condition number %2; noise sigma %3 %4</source>
        <translation>Final cost %1; Jacobian condition number %2; noise sigma %3 %4</translation>
    </message>
    <message>
        <source>Estimated invariant constant c = %1</source>
        <translation>Estimated invariant constant c = %1</translation>
    </message>
    <message>
        <source>Samples: %1; seed: %2</source>
        <translation>Samples: %1; seed: %2</translation>
    </message>
    <message>
        <source>%1 (residual: %2)</source>
        <translation>%1 (residual: %2)</translation>
    </message>
    <message>
        <source>Model: %1; objective: %2; pipeline: %3</source>
        <translation>Model: %1; objective: %2; pipeline: %3</translation>
    </message>
    <message>
        <source>tensor entries</source>
        <translation>tensor entries</translation>
    </message>
    <message>
        <source>C_T</source>
        <translation>C_T</translation>
    </message>
    <message>
        <source>I1</source>
        <translation>I1</translation>
    </message>
    <message>
        <source>Dragonfly</source>
        <translation>Dragonfly</translation>
    </message>
    <message>
        <source>covariance</source>
        <translation>covariance</translation>
    </message>
    <message>
        <source>Validation (%1 folds): %2.</source>
        <translation>Validation (%1 folds): %2.</translation>
    </message>
    <message>
        <source>Made worse: do not use this calibration</source>
        <translation>Made worse: do not use this calibration</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Samples: %1; seed: %2; wall time: %3</source>
        <translation>Samples: %1; seed: %2; wall time: %3</translation>
    </message>
    <message>
        <source>Stage %1: %2, %3, cost %4 -&gt; %5, %6</source>
        <translation>Stage %1: %2, %3, cost %4 -&gt; %5, %6</translation>
    </message>
    <message>
        <source>under 0.1 ms</source>
        <translation>under 0.1 ms</translation>
    </message>
    <message>
        <source>Stage %1: %2, %3, cost %4 -&gt; %5</source>
        <translation>Stage %1: %2, %3, cost %4 -&gt; %5</translation>
    </message>
    <message>
        <source>; finished</source>
        <translation>; finished</translation>
    </message>
    <message>
        <source>; stopped before converging</source>
        <translation>; stopped before converging</translation>
    </message>
    <message>
        <source>Robust loss: %1, scaled by the MAD noise %2 %3</source>
        <translation>Robust loss: %1, scaled by the MAD noise %2 %3</translation>
    </message>
    <message>
        <source>Robust loss: none (least squares)</source>
        <translation>Robust loss: none (least squares)</translation>
    </message>
    <message>
        <source>Validation: %1 folds by attitude; in-sample RMS %2 %3, held out %4 %3</source>
        <translation>Validation: %1 folds by attitude; in-sample RMS %2 %3, held out %4 %3</translation>
    </message>
    <message>
        <source>Validation: not run</source>
        <translation>Validation: not run</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>Huber</source>
        <translation>Huber</translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation>Cauchy</translation>
    </message>
    <message>
        <source>recommended</source>
        <translation>recommended</translation>
    </message>
    <message>
        <source>per-sample C_T, as in the paper</source>
        <translation>per-sample C_T, as in the paper</translation>
    </message>
    <message numerus="yes">
        <source>%n iteration(s)</source>
        <translation>
            <numerusform>%n iteration</numerusform>
            <numerusform>%n iterations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n evaluation(s)</source>
        <translation>
            <numerusform>%n evaluation</numerusform>
            <numerusform>%n evaluations</numerusform>
        </translation>
    </message>
    <message>
        <source>robust refit</source>
        <translation>robust refit</translation>
    </message>
    <message>
        <source>Balance attitudes: equal attitude cells</source>
        <translation>Balance attitudes: equal attitude cells</translation>
    </message>
    <message>
        <source>Balance attitudes: none</source>
        <translation>Balance attitudes: none</translation>
    </message>
    <message>
        <source>Calibrated, above the noise floor</source>
        <translation>Calibrated, above the noise floor</translation>
    </message>
    <message>
        <source>Not identifiable</source>
        <translation>Not identifiable</translation>
    </message>
    <message>
        <source>Not converged</source>
        <translation>Not converged</translation>
    </message>
    <message>
        <source>Made worse</source>
        <translation>Made worse</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Calibration of magnetic gradient tensor arrays.</source>
        <translation>Calibration of magnetic gradient tensor arrays.</translation>
    </message>
    <message>
        <source>Stream a simulated array.</source>
        <translation>Stream a simulated array.</translation>
    </message>
    <message>
        <source>Interface language (en, zh_CN).</source>
        <translation>Interface language (en, zh_CN).</translation>
    </message>
    <message>
        <source>A log file to open.</source>
        <translation>A log file to open.</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::AcqBanner</name>
    <message>
        <source>Dismiss</source>
        <translation>Dismiss</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::AcquisitionPanel</name>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Log %1</source>
        <translation>Log %1</translation>
    </message>
    <message>
        <source>Could not open the log: %1</source>
        <translation>Could not open the log: %1</translation>
    </message>
    <message>
        <source>Open another log...</source>
        <translation>Open another log...</translation>
    </message>
    <message>
        <source>Demo (simulated array)</source>
        <translation>Demo (simulated array)</translation>
    </message>
    <message>
        <source>Serial device</source>
        <translation>Serial device</translation>
    </message>
    <message>
        <source>Log file</source>
        <translation>Log file</translation>
    </message>
    <message>
        <source>%1× real time</source>
        <translation>%1× real time</translation>
    </message>
    <message>
        <source>two-pass rig</source>
        <translation>two-pass rig</translation>
    </message>
    <message>
        <source>Paper Table 1 errors, 100 Hz, turntable plan.</source>
        <translation>Paper Table 1 errors, 100 Hz, turntable plan.</translation>
    </message>
    <message>
        <source>Open a tensorcal log (or drop one on this window).</source>
        <translation>Open a tensorcal log (or drop one on this window).</translation>
    </message>
    <message>
        <source>Start demo</source>
        <translation>Start demo</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Source:</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <source>Open log...</source>
        <translation>Open log...</translation>
    </message>
    <message>
        <source>&amp;Open log...</source>
        <translation>&amp;Open log...</translation>
    </message>
    <message>
        <source>Start &amp;demo</source>
        <translation>Start &amp;demo</translation>
    </message>
    <message>
        <source>S&amp;top acquisition</source>
        <translation>S&amp;top acquisition</translation>
    </message>
    <message>
        <source>&amp;Pause plots</source>
        <translation>&amp;Pause plots</translation>
    </message>
    <message>
        <source>No session journal (%1): samples are kept in memory only.</source>
        <translation>No session journal (%1): samples are kept in memory only.</translation>
    </message>
    <message>
        <source>Could not connect: %1</source>
        <translation>Could not connect: %1</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>Retry</translation>
    </message>
    <message>
        <source>Reconnect</source>
        <translation>Reconnect</translation>
    </message>
    <message>
        <source>End session</source>
        <translation>End session</translation>
    </message>
    <message>
        <source>Loading %1: %p %</source>
        <translation>Loading %1: %p %</translation>
    </message>
    <message>
        <source>Open log</source>
        <translation>Open log</translation>
    </message>
    <message>
        <source>tensorcal logs (*.csv *.log *.txt);;All files (*)</source>
        <translation>tensorcal logs (*.csv *.log *.txt);;All files (*)</translation>
    </message>
    <message>
        <source>The session of %1 was not closed (the program ended unexpectedly). Its journal %2 (%3 kB) can be recovered.</source>
        <translation>The session of %1 was not closed (the program ended unexpectedly). Its journal %2 (%3 kB) can be recovered.</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Recover</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Discard</translation>
    </message>
    <message>
        <source>Recovered %1</source>
        <translation>Recovered %1</translation>
    </message>
    <message>
        <source>No source</source>
        <translation>No source</translation>
    </message>
    <message>
        <source>%1 samples/s</source>
        <translation>%1 samples/s</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <source>%1 checksum errors</source>
        <translation>%1 checksum errors</translation>
    </message>
    <message>
        <source>%1 sequence gaps (%2 missing)</source>
        <translation>%1 sequence gaps (%2 missing)</translation>
    </message>
    <message>
        <source>journal: %L1 rows on disk</source>
        <translation>journal: %L1 rows on disk</translation>
    </message>
    <message>
        <source>1 checksum error</source>
        <translation>1 checksum error</translation>
    </message>
    <message>
        <source>1 sequence gap (%1 missing)</source>
        <translation>1 sequence gap (%1 missing)</translation>
    </message>
    <message>
        <source>ending the session</source>
        <translation>ending the session</translation>
    </message>
    <message>
        <source>starting the demo</source>
        <translation>starting the demo</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>connecting</translation>
    </message>
    <message>
        <source>opening %1</source>
        <translation>opening %1</translation>
    </message>
    <message>
        <source>recovering the journal</source>
        <translation>recovering the journal</translation>
    </message>
    <message>
        <source>Session journal: %1</source>
        <translation>Session journal: %1</translation>
    </message>
    <message numerus="yes">
        <source>%Ln sample(s)</source>
        <translation>
            <numerusform>%Ln sample</numerusform>
            <numerusform>%Ln samples</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n unreadable line(s)</source>
        <translation>
            <numerusform>%n unreadable line</numerusform>
            <numerusform>%n unreadable lines</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>journal %1: %Ln row(s) on disk</source>
        <translation>
            <numerusform>journal %1: %Ln row on disk</numerusform>
            <numerusform>journal %1: %Ln rows on disk</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln sample(s) not saved</source>
        <translation>
            <numerusform>%Ln sample not saved</numerusform>
            <numerusform>%Ln samples not saved</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CalibApplyView</name>
    <message>
        <source>No calibration applied. Load a calibration file (File &gt; Load calibration...) or calibrate first.</source>
        <translation>No calibration applied. Load a calibration file (File &gt; Load calibration...) or calibrate first.</translation>
    </message>
    <message>
        <source>Show the last</source>
        <translation>Show the last</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> samples</translation>
    </message>
    <message>
        <source>How many of the most recent samples the live plot shows.</source>
        <translation>How many of the most recent samples the live plot shows.</translation>
    </message>
    <message>
        <source>C_T of the stream: raw and corrected</source>
        <translation>C_T of the stream: raw and corrected</translation>
    </message>
    <message>
        <source>Could not load the calibration:</source>
        <translation>Could not load the calibration:</translation>
    </message>
    <message>
        <source>This file says its calibration is not identifiable.</source>
        <translation>This file says its calibration is not identifiable.</translation>
    </message>
    <message>
        <source>Applying &lt;b&gt;%1&lt;/b&gt; to the session&apos;s samples (live while acquiring).</source>
        <translation>Applying &lt;b&gt;%1&lt;/b&gt; to the session&apos;s samples (live while acquiring).</translation>
    </message>
    <message>
        <source>No complete samples yet.</source>
        <translation>No complete samples yet.</translation>
    </message>
    <message>
        <source>Latest C_T: raw %1, corrected %2 nT/m.  RMS over the window: raw %3, corrected %4 nT/m.</source>
        <translation>Latest C_T: raw %1, corrected %2 nT/m.  RMS over the window: raw %3, corrected %4 nT/m.</translation>
    </message>
    <message>
        <source>Latest C_T (raw): %1 nT/m. No calibration applied.</source>
        <translation>Latest C_T (raw): %1 nT/m. No calibration applied.</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>raw</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>corrected</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CalibSettingsWidget</name>
    <message>
        <source>Model</source>
        <translation>Model</translation>
    </message>
    <message>
        <source>Paper (sensors 3, 4 relative to 1, 2)</source>
        <translation>Paper (sensors 3, 4 relative to 1, 2)</translation>
    </message>
    <message>
        <source>Full (every sensor to one orthogonal frame)</source>
        <translation>Full (every sensor to one orthogonal frame)</translation>
    </message>
    <message>
        <source>Scalar (one sensor against |B| = F)</source>
        <translation>Scalar (one sensor against |B| = F)</translation>
    </message>
    <message>
        <source>Paper: estimates P and Q of sensors 3 and 4 only (24 parameters), treating sensors 1 and 2 as references, as Li &amp; Zhang do.
Full: calibrates sensor 1 against the total field (|B| = F) and aligns sensors 2-4 to it, so every sensor ends in one orthogonal frame.</source>
        <translation>Paper: estimates P and Q of sensors 3 and 4 only (24 parameters), treating sensors 1 and 2 as references, as Li &amp; Zhang do.
Full: calibrates sensor 1 against the total field (|B| = F) and aligns sensors 2-4 to it, so every sensor ends in one orthogonal frame.</translation>
    </message>
    <message>
        <source>Error model</source>
        <translation>Error model</translation>
    </message>
    <message>
        <source>Automatic (best for model and data)</source>
        <translation>Automatic (best for model and data)</translation>
    </message>
    <message>
        <source>Tensor components (uniform field)</source>
        <translation>Tensor components (uniform field)</translation>
    </message>
    <message>
        <source>C_T - c</source>
        <translation>C_T - c</translation>
    </message>
    <message>
        <source>Total field |B| - F</source>
        <translation>Total field |B| - F</translation>
    </message>
    <message>
        <source>Objective</source>
        <translation>Objective</translation>
    </message>
    <message>
        <source>Uniform field (no gradient at the rotation site)</source>
        <translation>Uniform field (no gradient at the rotation site)</translation>
    </message>
    <message>
        <source>Checked: the invariants are 0 at every attitude (rotation far from magnetic objects).
Unchecked: the invariant constant c is estimated too, which is much harder to identify; the verdict will say so.</source>
        <translation>Checked: the invariants are 0 at every attitude (rotation far from magnetic objects).
Unchecked: the invariant constant c is estimated too, which is much harder to identify; the verdict will say so.</translation>
    </message>
    <message>
        <source>Solver</source>
        <translation>Solver</translation>
    </message>
    <message>
        <source>Linear (closed form)</source>
        <translation>Linear (closed form)</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt from identity</source>
        <translation>Levenberg-Marquardt from identity</translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>Pipeline</translation>
    </message>
    <message>
        <source>Dragonflies per iteration (DA-LM only). More explores better and costs proportionally more time.</source>
        <translation>Dragonflies per iteration (DA-LM only). More explores better and costs proportionally more time.</translation>
    </message>
    <message>
        <source>DA population</source>
        <translation>DA population</translation>
    </message>
    <message>
        <source>Dragonfly iterations (DA-LM only) before LM refines the best.</source>
        <translation>Dragonfly iterations (DA-LM only) before LM refines the best.</translation>
    </message>
    <message>
        <source>DA iterations</source>
        <translation>DA iterations</translation>
    </message>
    <message>
        <source>Dragonfly search box for P: identity +- this value per entry. It must contain the truth (2 % scale error needs at least 0.02).</source>
        <translation>Dragonfly search box for P: identity +- this value per entry. It must contain the truth (2 % scale error needs at least 0.02).</translation>
    </message>
    <message>
        <source>DA bound on P (+-)</source>
        <translation>DA bound on P (+-)</translation>
    </message>
    <message>
        <source> nT</source>
        <translation> nT</translation>
    </message>
    <message>
        <source>Dragonfly search box for the offsets Q, in nT. The paper&apos;s offsets of 114 nT need more than 100 nT.</source>
        <translation>Dragonfly search box for the offsets Q, in nT. The paper&apos;s offsets of 114 nT need more than 100 nT.</translation>
    </message>
    <message>
        <source>DA bound on Q (+-)</source>
        <translation>DA bound on Q (+-)</translation>
    </message>
    <message>
        <source>Random seed of the Dragonfly search: the same seed and data give the same result.</source>
        <translation>Random seed of the Dragonfly search: the same seed and data give the same result.</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <source>Maximum Levenberg-Marquardt iterations.</source>
        <translation>Maximum Levenberg-Marquardt iterations.</translation>
    </message>
    <message>
        <source>LM iterations</source>
        <translation>LM iterations</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>Restore defaults</translation>
    </message>
    <message>
        <source>Set every solver setting back to its default.</source>
        <translation>Set every solver setting back to its default.</translation>
    </message>
    <message>
        <source>C_T residual</source>
        <translation>C_T residual</translation>
    </message>
    <message>
        <source>How the C_T objective is posed to Levenberg-Marquardt (C_T or automatic objective only).
Tensor entries: 7 squared tensor entries per sample; the same cost 1/2 sum C_T^2 and the same minimum, with a full-rank Gauss-Newton model, about 10 times faster.
Per sample C_T: the paper&apos;s literal residual, one C_T per sample, solved by an exact trust-region LM.
With the invariant constant c estimated (field not uniform) the residual is always per sample.</source>
        <translation>How the C_T objective is posed to Levenberg-Marquardt (C_T or automatic objective only).
Tensor entries: 7 squared tensor entries per sample; the same cost 1/2 sum C_T^2 and the same minimum, with a full-rank Gauss-Newton model, about 10 times faster.
Per sample C_T: the paper&apos;s literal residual, one C_T per sample, solved by an exact trust-region LM.
With the invariant constant c estimated (field not uniform) the residual is always per sample.</translation>
    </message>
    <message>
        <source>Tensor entries (same cost, faster)</source>
        <translation>Tensor entries (same cost, faster)</translation>
    </message>
    <message>
        <source>C_T</source>
        <translation>C_T</translation>
    </message>
    <message>
        <source>Huber (default)</source>
        <translation>Huber (default)</translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation>Cauchy</translation>
    </message>
    <message>
        <source>None (least squares)</source>
        <translation>None (least squares)</translation>
    </message>
    <message>
        <source>Robust loss of the final fit, scaled by a MAD estimate of the noise: samples far beyond the noise (spikes, a knock) are down-weighted and counted as outliers.
Huber: down-weights gently. Cauchy: more strongly.
None: plain least squares, every sample weighs fully. The I1 objective is always least squares.</source>
        <translation>Robust loss of the final fit, scaled by a MAD estimate of the noise: samples far beyond the noise (spikes, a knock) are down-weighted and counted as outliers.
Huber: down-weights gently. Cauchy: more strongly.
None: plain least squares, every sample weighs fully. The I1 objective is always least squares.</translation>
    </message>
    <message>
        <source>Robust loss</source>
        <translation>Robust loss</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>Off</translation>
    </message>
    <message>
        <source>Held-out validation: the attitudes are split into this many folds, each refit without one fold and checked on it, so the report can say whether the fit generalises (overfitting) and how far it is above the noise floor.
Off: no validation (faster on very long logs).</source>
        <translation>Held-out validation: the attitudes are split into this many folds, each refit without one fold and checked on it, so the report can say whether the fit generalises (overfitting) and how far it is above the noise floor.
Off: no validation (faster on very long logs).</translation>
    </message>
    <message>
        <source>Validation folds</source>
        <translation>Validation folds</translation>
    </message>
    <message>
        <source>I1 - c (second invariant)</source>
        <translation>I1 - c (second invariant)</translation>
    </message>
    <message>
        <source>I1 (second invariant)</source>
        <translation>I1 (second invariant)</translation>
    </message>
    <message>
        <source>Per-sample C_T (as in the paper; slower)</source>
        <translation>Per-sample C_T (as in the paper; slower)</translation>
    </message>
    <message>
        <source>Recommended (most robust for the data)</source>
        <translation>Recommended (most robust for the data)</translation>
    </message>
    <message>
        <source>DA-LM (Dragonfly search, then LM)</source>
        <translation>DA-LM (Dragonfly search, then LM)</translation>
    </message>
    <message>
        <source>What the solver drives to zero for every sample.
Components: every tensor entry (uniform field only; smooth, reaches machine precision).
C_T - c: the tensor norm.
I1 - c: the second invariant, the paper&apos;s alternative; it has spurious minima and often stalls.
Total field: the scalar reference sensor against F.</source>
        <translation>What the solver drives to zero for every sample.
Components: every tensor entry (uniform field only; smooth, reaches machine precision).
C_T - c: the tensor norm.
I1 - c: the second invariant, the paper&apos;s alternative; it has spurious minima and often stalls.
Total field: the scalar reference sensor against F.</translation>
    </message>
    <message>
        <source>Recommended picks the most robust pipeline for the data and reports what it picked.
Linear: closed-form least squares (uniform field, components objective).
LM: local search from the identity.
DA-LM: a Dragonfly global search seeds LM, as in the paper (its Table 1 settings: with the per-sample C_T residual); slower.</source>
        <translation>Recommended picks the most robust pipeline for the data and reports what it picked.
Linear: closed-form least squares (uniform field, components objective).
LM: local search from the identity.
DA-LM: a Dragonfly global search seeds LM, as in the paper (its Table 1 settings: with the per-sample C_T residual); slower.</translation>
    </message>
    <message>
        <source>None (default)</source>
        <translation>None (default)</translation>
    </message>
    <message>
        <source>Equal attitude cells</source>
        <translation>Equal attitude cells</translation>
    </message>
    <message>
        <source>Balance attitudes</source>
        <translation>Balance attitudes</translation>
    </message>
    <message>
        <source>Weigh each sample by 1 / (samples in its ~15 deg attitude cell), so a long dwell at one attitude (a warm-up) counts as much as one cell of the rotation.
None: every sample weighs the same. Cells applies to the components objective (default and linear pipelines), the scalar and the full model.</source>
        <translation>Weigh each sample by 1 / (samples in its ~15 deg attitude cell), so a long dwell at one attitude (a warm-up) counts as much as one cell of the rotation.
None: every sample weighs the same. Cells applies to the components objective (default and linear pipelines), the scalar and the full model.</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CalibrationPanel</name>
    <message>
        <source>Calibrate</source>
        <translation>Calibrate</translation>
    </message>
    <message>
        <source>Calibrate the session&apos;s samples with these settings (Ctrl+K).</source>
        <translation>Calibrate the session&apos;s samples with these settings (Ctrl+K).</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Stop the running calibration (Esc); the previous result is kept.</source>
        <translation>Stop the running calibration (Esc); the previous result is kept.</translation>
    </message>
    <message>
        <source>Idle.</source>
        <translation>Idle.</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Results</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <source>Compare pipelines</source>
        <translation>Compare pipelines</translation>
    </message>
    <message>
        <source>Apply to stream</source>
        <translation>Apply to stream</translation>
    </message>
    <message>
        <source>&amp;Calibrate</source>
        <translation>&amp;Calibrate</translation>
    </message>
    <message>
        <source>Cancel calibration</source>
        <translation>Cancel calibration</translation>
    </message>
    <message>
        <source>Compare &amp;pipelines</source>
        <translation>Compare &amp;pipelines</translation>
    </message>
    <message>
        <source>Load &amp;calibration file...</source>
        <translation>Load &amp;calibration file...</translation>
    </message>
    <message>
        <source>&amp;Export calibration (JSON)...</source>
        <translation>&amp;Export calibration (JSON)...</translation>
    </message>
    <message>
        <source>Export corrected &amp;log (CSV, XYZ)...</source>
        <translation>Export corrected &amp;log (CSV, XYZ)...</translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)...</source>
        <translation>Export &amp;report (PDF)...</translation>
    </message>
    <message>
        <source>Export &amp;plot (PNG, SVG, PDF)...</source>
        <translation>Export &amp;plot (PNG, SVG, PDF)...</translation>
    </message>
    <message>
        <source>No samples: connect a device, open a log, or start the demo.</source>
        <translation>No samples: connect a device, open a log, or start the demo.</translation>
    </message>
    <message>
        <source>Invalid settings: %1</source>
        <translation>Invalid settings: %1</translation>
    </message>
    <message>
        <source>Cancelling ...</source>
        <translation>Cancelling ...</translation>
    </message>
    <message>
        <source>%1: iteration %2</source>
        <translation>%1: iteration %2</translation>
    </message>
    <message>
        <source> of %1</source>
        <translation> of %1</translation>
    </message>
    <message>
        <source>, best cost %1</source>
        <translation>, best cost %1</translation>
    </message>
    <message>
        <source>Failed.</source>
        <translation>Failed.</translation>
    </message>
    <message>
        <source>Calibration failed: %1</source>
        <translation>Calibration failed: %1</translation>
    </message>
    <message>
        <source>Finished in %1 ms: %2</source>
        <translation>Finished in %1 ms: %2</translation>
    </message>
    <message>
        <source>Finished in %1 s: %2</source>
        <translation>Finished in %1 s: %2</translation>
    </message>
    <message>
        <source>the latest calibration</source>
        <translation>the latest calibration</translation>
    </message>
    <message>
        <source>&lt;b&gt;No data.&lt;/b&gt;</source>
        <translation>&lt;b&gt;No data.&lt;/b&gt;</translation>
    </message>
    <message>
        <source>the live session</source>
        <translation>the live session</translation>
    </message>
    <message>
        <source>There is no calibration yet: press Calibrate first.</source>
        <translation>There is no calibration yet: press Calibrate first.</translation>
    </message>
    <message>
        <source>live session</source>
        <translation>live session</translation>
    </message>
    <message>
        <source>Calibration (*.json)</source>
        <translation>Calibration (*.json)</translation>
    </message>
    <message>
        <source>Log (*.csv)</source>
        <translation>Log (*.csv)</translation>
    </message>
    <message>
        <source>Geosoft XYZ (*.xyz)</source>
        <translation>Geosoft XYZ (*.xyz)</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF report (*.pdf)</translation>
    </message>
    <message>
        <source>Image (*.png);;Vector image (*.svg);;PDF (*.pdf)</source>
        <translation>Image (*.png);;Vector image (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>Wrote %1</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Export failed: %1</translation>
    </message>
    <message>
        <source>Load calibration</source>
        <translation>Load calibration</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Prepare data</source>
        <translation>Prepare data</translation>
    </message>
    <message>
        <source>Cancelled after %1 s (stopped %2 ms after Cancel); the previous calibration is kept.</source>
        <translation>Cancelled after %1 s (stopped %2 ms after Cancel); the previous calibration is kept.</translation>
    </message>
    <message>
        <source>Cancelled after %1 s (stopped %2 ms after Cancel); there is no calibration yet.</source>
        <translation>Cancelled after %1 s (stopped %2 ms after Cancel); there is no calibration yet.</translation>
    </message>
    <message>
        <source>One sensor in this log: the error model is set to scalar (|B| = F), the one that applies to a single sensor.</source>
        <translation>One sensor in this log: the error model is set to scalar (|B| = F), the one that applies to a single sensor.</translation>
    </message>
    <message>
        <source>Finished in %1: %2</source>
        <translation>Finished in %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%Ln sample(s)&lt;/b&gt; from %1</source>
        <translation>
            <numerusform>&lt;b&gt;%Ln sample&lt;/b&gt; from %1</numerusform>
            <numerusform>&lt;b&gt;%Ln samples&lt;/b&gt; from %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Starting on %Ln sample(s) ...</source>
        <translation>
            <numerusform>Starting on %Ln sample ...</numerusform>
            <numerusform>Starting on %Ln samples ...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>New data since the last calibration (%Ln more sample(s)): press Calibrate to include them.</source>
        <translation>
            <numerusform>New data since the last calibration (%Ln more sample): press Calibrate to include it.</numerusform>
            <numerusform>New data since the last calibration (%Ln more samples): press Calibrate to include them.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>None of the %Ln sample(s) has every sensor measured: nothing to calibrate.</source>
        <translation>
            <numerusform>The %Ln sample does not have every sensor measured: nothing to calibrate.</numerusform>
            <numerusform>None of the %Ln samples has every sensor measured: nothing to calibrate.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CompareView</name>
    <message>
        <source>Run comparison</source>
        <translation>Run comparison</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Compare what each pipeline buys on the current data.</source>
        <translation>Compare what each pipeline buys on the current data.</translation>
    </message>
    <message>
        <source>Case</source>
        <translation>Case</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Outcome</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#b3261e&apos;&gt;No complete samples: acquire or open a log first.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#b3261e&apos;&gt;No complete samples: acquire or open a log first.&lt;/span&gt;</translation>
    </message>
    <message>
        <source>before</source>
        <translation>before</translation>
    </message>
    <message>
        <source>Comparison cancelled.</source>
        <translation>Comparison cancelled.</translation>
    </message>
    <message>
        <source>Running %1 of %2: %3 ...</source>
        <translation>Running %1 of %2: %3 ...</translation>
    </message>
    <message>
        <source>Final cost %1 (%2)</source>
        <translation>Final cost %1 (%2)</translation>
    </message>
    <message>
        <source>n/d</source>
        <translation>n/d</translation>
    </message>
    <message>
        <source>Cases with the same C_T statistics reached the same minimum; their curves coincide (dashed and dotted on top).</source>
        <translation>Cases with the same C_T statistics reached the same minimum; their curves coincide (dashed and dotted on top).</translation>
    </message>
    <message>
        <source>per sample</source>
        <translation>per sample</translation>
    </message>
    <message>
        <source>entries</source>
        <translation>entries</translation>
    </message>
    <message>
        <source>The site gradient and temperature terms the case ran with. The cases take Calibrate&apos;s site settings where their objective can carry them.</source>
        <translation>The site gradient and temperature terms the case ran with. The cases take Calibrate&apos;s site settings where their objective can carry them.</translation>
    </message>
    <message>
        <source>Paper, Table 1 settings: DA-LM on per-sample C_T</source>
        <translation>Paper, Table 1 settings: DA-LM on per-sample C_T</translation>
    </message>
    <message>
        <source>DA-LM on I1 (second invariant)</source>
        <translation>DA-LM on I1 (second invariant)</translation>
    </message>
    <message>
        <source>DA-LM on C_T tensor entries (same cost, faster)</source>
        <translation>DA-LM on C_T tensor entries (same cost, faster)</translation>
    </message>
    <message>
        <source>Recommended (most robust for the data)</source>
        <translation>Recommended (most robust for the data)</translation>
    </message>
    <message>
        <source>The invariant objectives cannot carry the site terms (a constant gradient has a constant C_T): this case runs without them.</source>
        <translation>The invariant objectives cannot carry the site terms (a constant gradient has a constant C_T): this case runs without them.</translation>
    </message>
    <message>
        <source>Recommended, without the site terms</source>
        <translation>Recommended, without the site terms</translation>
    </message>
    <message>
        <source>The recommended pipeline without Calibrate&apos;s site terms, for what they buy.</source>
        <translation>The recommended pipeline without Calibrate&apos;s site terms, for what they buy.</translation>
    </message>
    <message>
        <source>Recommended, with the site terms (as Calibrate)</source>
        <translation>Recommended, with the site terms (as Calibrate)</translation>
    </message>
    <message>
        <source>Calibrate the same data four ways, one after another: the paper&apos;s Table 1 settings (DA-LM on per-sample C_T), DA-LM on I1, DA-LM on the C_T tensor entries, and the recommended pipeline. The Dragonfly and LM settings are the Calibrate tab&apos;s.</source>
        <translation>Calibrate the same data four ways, one after another: the paper&apos;s Table 1 settings (DA-LM on per-sample C_T), DA-LM on I1, DA-LM on the C_T tensor entries, and the recommended pipeline. The Dragonfly and LM settings are the Calibrate tab&apos;s.</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n pipeline(s)</source>
        <translation>
            <numerusform>Done: %n pipeline</numerusform>
            <numerusform>Done: %n pipelines</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>on %n sample(s).</source>
        <translation>
            <numerusform>on %n sample.</numerusform>
            <numerusform>on %n samples.</numerusform>
        </translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>Pipeline</translation>
    </message>
    <message>
        <source>C_T max,
RMS (nT/m)</source>
        <translation>C_T max,
RMS (nT/m)</translation>
    </message>
    <message>
        <source>Largest sd
P, Q (nT)</source>
        <translation>Largest sd
P, Q (nT)</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>Site</translation>
    </message>
    <message>
        <source>What the case runs; the cost it reached is in each row's tooltip.</source>
        <translation>What the case runs; the cost it reached is in each row's tooltip.</translation>
    </message>
    <message>
        <source>The pipeline used, over the objective and the C_T residual (per sample, or the tensor's entries).</source>
        <translation>The pipeline used, over the objective and the C_T residual (per sample, or the tensor's entries).</translation>
    </message>
    <message>
        <source>Whether the fit is a calibration: a red row is not, whatever its numbers.</source>
        <translation>Whether the fit is a calibration: a red row is not, whatever its numbers.</translation>
    </message>
    <message>
        <source>C_T after the case's calibration, nT/m: the largest over the samples, and the RMS.</source>
        <translation>C_T after the case's calibration, nT/m: the largest over the samples, and the RMS.</translation>
    </message>
    <message>
        <source>Largest standard deviation of an estimated P entry (dimensionless), and of an offset Q (nT).</source>
        <translation>Largest standard deviation of an estimated P entry (dimensionless), and of an offset Q (nT).</translation>
    </message>
    <message>
        <source>Wall time of the case, in ms.</source>
        <translation>Wall time of the case, in ms.</translation>
    </message>
    <message>
        <source>Site terms as in Calibrate: %1; the invariant-objective cases ran without them (see the Site column).</source>
        <translation>Site terms as in Calibrate: %1; the invariant-objective cases ran without them (see the Site column).</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::ConvergencePlot</name>
    <message>
        <source>Convergence</source>
        <translation>Convergence</translation>
    </message>
    <message>
        <source>solver step</source>
        <translation>solver step</translation>
    </message>
    <message>
        <source>cost</source>
        <translation>cost</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CoverageMapView</name>
    <message>
        <source>0°</source>
        <translation>0°</translation>
    </message>
    <message>
        <source>0° (+x)</source>
        <translation>0° (+x)</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::DemoSource</name>
    <message>
        <source>Demo: simulated array, paper Table 1 errors, %1 Hz</source>
        <translation>Demo: simulated array, paper Table 1 errors, %1 Hz</translation>
    </message>
    <message>
        <source>Demo rate must be in (0, 10000] Hz.</source>
        <translation>Demo rate must be in (0, 10000] Hz.</translation>
    </message>
    <message>
        <source>Demo finished: %1 samples, all %2 turntable steps.</source>
        <translation>Demo finished: %1 samples, all %2 turntable steps.</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::GuidePanel</name>
    <message>
        <source>One pass: four sensors</source>
        <translation>One pass: four sensors</translation>
    </message>
    <message>
        <source>Two-pass rig: 1 &amp; 3, then 2 &amp; 4</source>
        <translation>Two-pass rig: 1 &amp; 3, then 2 &amp; 4</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>%v of %m steps</translation>
    </message>
    <message>
        <source>Waiting for data.</source>
        <translation>Waiting for data.</translation>
    </message>
    <message>
        <source>Array still for %1 s.</source>
        <translation>Array still for %1 s.</translation>
    </message>
    <message>
        <source>Still means within the noise (%1 nT) for %2 samples (%3 s at %4 Hz).</source>
        <translation>Still means within the noise (%1 nT) for %2 samples (%3 s at %4 Hz).</translation>
    </message>
    <message>
        <source>Array moving.</source>
        <translation>Array moving.</translation>
    </message>
    <message>
        <source>Pass A: %1, pass B: %2 orientations (%3 paired).</source>
        <translation>Pass A: %1, pass B: %2 orientations (%3 paired).</translation>
    </message>
    <message>
        <source>Reached by turning about x: %1, y: %2, z: %3.</source>
        <translation>Reached by turning about x: %1, y: %2, z: %3.</translation>
    </message>
    <message>
        <source>%1 of %2 equal-area cells hold a direction (%3 %).</source>
        <translation>%1 of %2 equal-area cells hold a direction (%3 %).</translation>
    </message>
    <message>
        <source>Attitude coverage: field direction in the array frame (azimuth, elevation)</source>
        <translation>Attitude coverage: field direction in the array frame (azimuth, elevation)</translation>
    </message>
    <message>
        <source>Load plan...</source>
        <translation>Load plan...</translation>
    </message>
    <message>
        <source>A custom turntable plan from a plan file (see the manual).</source>
        <translation>A custom turntable plan from a plan file (see the manual).</translation>
    </message>
    <message>
        <source>Default plan</source>
        <translation>Default plan</translation>
    </message>
    <message>
        <source>Load plan</source>
        <translation>Load plan</translation>
    </message>
    <message>
        <source>Plan files (*.plan *.txt);;All files (*)</source>
        <translation>Plan files (*.plan *.txt);;All files (*)</translation>
    </message>
    <message>
        <source>No hold yet: orientations are counted as the array turns.</source>
        <translation>No hold yet: orientations are counted as the array turns.</translation>
    </message>
    <message>
        <source>Attitude coverage</source>
        <translation>Attitude coverage</translation>
    </message>
    <message>
        <source>The field direction in the array frame (azimuth, elevation).</source>
        <translation>The field direction in the array frame (azimuth, elevation).</translation>
    </message>
    <message>
        <source>Repeat the rotation at another temperature</source>
        <translation>Repeat the rotation at another temperature</translation>
    </message>
    <message>
        <source>Follow the plan once more after the array has warmed or cooled: with both rotations the temperature term (Calibrate &gt; Site) can tell the offsets&apos; drift from the offsets.</source>
        <translation>Follow the plan once more after the array has warmed or cooled: with both rotations the temperature term (Calibrate &gt; Site) can tell the offsets&apos; drift from the offsets.</translation>
    </message>
    <message numerus="yes">
        <source>Plan: the default turntable plan, %n step(s).</source>
        <translation>
            <numerusform>Plan: the default turntable plan, %n step.</numerusform>
            <numerusform>Plan: the default turntable plan, %n steps.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Plan: %1, %n step(s).</source>
        <translation>
            <numerusform>Plan: %1, %n step.</numerusform>
            <numerusform>Plan: %1, %n steps.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n orientation(s): %1 held still, %2 swept while turning.</source>
        <translation>
            <numerusform>%n orientation: %1 held still, %2 swept while turning.</numerusform>
            <numerusform>%n orientations: %1 held still, %2 swept while turning.</numerusform>
        </translation>
    </message>
    <message>
        <source>One sensor: attitudes over the whole sphere</source>
        <translation>One sensor: attitudes over the whole sphere</translation>
    </message>
    <message>
        <source>A one-sensor log has no gradient tensor: only the scalar calibration (|B| = F) applies, one pass.</source>
        <translation>A one-sensor log has no gradient tensor: only the scalar calibration (|B| = F) applies, one pass.</translation>
    </message>
    <message numerus="yes">
        <source>Plan: the one-sensor plan, the field over the whole sphere for the scalar calibration, %n step(s).</source>
        <translation>
            <numerusform>Plan: the one-sensor plan, the field over the whole sphere for the scalar calibration, %n step.</numerusform>
            <numerusform>Plan: the one-sensor plan, the field over the whole sphere for the scalar calibration, %n steps.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::HistogramPlot</name>
    <message>
        <source>Distribution</source>
        <translation>Distribution</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>samples</translation>
    </message>
    <message>
        <source>before</source>
        <translation>before</translation>
    </message>
    <message>
        <source>after</source>
        <translation>after</translation>
    </message>
    <message>
        <source>Distribution of %1</source>
        <translation>Distribution of %1</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::InvariantPlot</name>
    <message>
        <source>Invariant per sample</source>
        <translation>Invariant per sample</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>sample</translation>
    </message>
    <message>
        <source>before</source>
        <translation>before</translation>
    </message>
    <message>
        <source>after</source>
        <translation>after</translation>
    </message>
    <message>
        <source>%1 per sample, before and after correction</source>
        <translation>%1 per sample, before and after correction</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::LivePlot</name>
    <message>
        <source>10 s</source>
        <translation>10 s</translation>
    </message>
    <message>
        <source>30 s</source>
        <translation>30 s</translation>
    </message>
    <message>
        <source>1 min</source>
        <translation>1 min</translation>
    </message>
    <message>
        <source>5 min</source>
        <translation>5 min</translation>
    </message>
    <message>
        <source>All</source>
        <translation>All</translation>
    </message>
    <message>
        <source>Sensor %1</source>
        <translation>Sensor %1</translation>
    </message>
    <message>
        <source>C_T only</source>
        <translation>C_T only</translation>
    </message>
    <message>
        <source>C_T and I1</source>
        <translation>C_T and I1</translation>
    </message>
    <message>
        <source>C_T and I2</source>
        <translation>C_T and I2</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Freeze the view (acquisition continues). Zooming or panning pauses too; press again to follow the live data.</source>
        <translation>Freeze the view (acquisition continues). Zooming or panning pauses too; press again to follow the live data.</translation>
    </message>
    <message>
        <source>Autoscale</source>
        <translation>Autoscale</translation>
    </message>
    <message>
        <source>Fit the vertical axes to the visible data again.</source>
        <translation>Fit the vertical axes to the visible data again.</translation>
    </message>
    <message>
        <source>Window:</source>
        <translation>Window:</translation>
    </message>
    <message>
        <source>Components of:</source>
        <translation>Components of:</translation>
    </message>
    <message>
        <source>B (nT)</source>
        <translation>B (nT)</translation>
    </message>
    <message>
        <source>|B| (nT)</source>
        <translation>|B| (nT)</translation>
    </message>
    <message>
        <source>C_T (nT/m)</source>
        <translation>C_T (nT/m)</translation>
    </message>
    <message>
        <source>I1 ((nT/m)²)</source>
        <translation>I1 ((nT/m)²)</translation>
    </message>
    <message>
        <source>|B%1|</source>
        <translation>|B%1|</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>time (s)</translation>
    </message>
    <message>
        <source>I2 ((nT/m)³)</source>
        <translation>I2 ((nT/m)³)</translation>
    </message>
    <message>
        <source>%1 ms/frame</source>
        <translation>%1 ms/frame</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>Raw</translation>
    </message>
    <message>
        <source>Corrected</source>
        <translation>Corrected</translation>
    </message>
    <message>
        <source>Raw readings, or readings corrected with the latest calibration: all three plots show the same.</source>
        <translation>Raw readings, or readings corrected with the latest calibration: all three plots show the same.</translation>
    </message>
    <message>
        <source>Whose components the top plot shows.</source>
        <translation>Whose components the top plot shows.</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>corrected</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>raw</translation>
    </message>
    <message>
        <source>B (nT), %1</source>
        <translation>B (nT), %1</translation>
    </message>
    <message>
        <source>|B| (nT), %1</source>
        <translation>|B| (nT), %1</translation>
    </message>
    <message>
        <source>C_T (nT/m), %1</source>
        <translation>C_T (nT/m), %1</translation>
    </message>
    <message>
        <source>C_T %1</source>
        <translation>C_T %1</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::LogLoader</name>
    <message>
        <source>Loading %1 was cancelled.</source>
        <translation>Loading %1 was cancelled.</translation>
    </message>
    <message>
        <source>1 unreadable row skipped: %1 (%2).</source>
        <translation>1 unreadable row skipped: %1 (%2).</translation>
    </message>
    <message>
        <source>%1 unreadable rows skipped: %2 (first: %3).</source>
        <translation>%1 unreadable rows skipped: %2 (first: %3).</translation>
    </message>
    <message>
        <source>%1 is not a TensorCal log, and reading it as another program's CSV failed: %2. Name its columns, unit or rate with: tensorcal-cli import FILE --field X,Y,Z --unit uT --rate-Hz 100 -o log.csv</source>
        <translation>%1 is not a TensorCal log, and reading it as another program's CSV failed: %2. Name its columns, unit or rate with: tensorcal-cli import FILE --field X,Y,Z --unit uT --rate-Hz 100 -o log.csv</translation>
    </message>
    <message>
        <source>Imported from another program's CSV: %1.</source>
        <translation>Imported from another program's CSV: %1.</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::MainWindow</name>
    <message>
        <source>TensorCal</source>
        <translation>TensorCal</translation>
    </message>
    <message>
        <source>1  Acquire</source>
        <translation>1  Acquire</translation>
    </message>
    <message>
        <source>2  Calibrate</source>
        <translation>2  Calibrate</translation>
    </message>
    <message>
        <source>3  Positioning</source>
        <translation>3  Positioning</translation>
    </message>
    <message>
        <source>Connect a device, open a log, or start the demo.</source>
        <translation>Connect a device, open a log, or start the demo.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Tools</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;About TensorCal</source>
        <translation>&amp;About TensorCal</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>About TensorCal</source>
        <translation>About TensorCal</translation>
    </message>
    <message>
        <source>&lt;b&gt;TensorCal %1&lt;/b&gt;&lt;p&gt;Calibration of cross-shaped magnetic gradient tensor arrays: DA-LM (Li &amp;amp; Zhang) and better.&lt;/p&gt;</source>
        <translation>&lt;b&gt;TensorCal %1&lt;/b&gt;&lt;p&gt;Calibration of cross-shaped magnetic gradient tensor arrays: DA-LM (Li &amp;amp; Zhang) and better.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>&amp;Manual</translation>
    </message>
    <message>
        <source>quitting</source>
        <translation>quitting</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::OverlayPlot</name>
    <message>
        <source>C_T after each pipeline</source>
        <translation>C_T after each pipeline</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>sample</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::ParamTable</name>
    <message>
        <source>No calibration yet.</source>
        <translation>No calibration yet.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Correction B = P B_m + Q&lt;/b&gt; (value ± standard deviation)</source>
        <translation>&lt;b&gt;Correction B = P B_m + Q&lt;/b&gt; (value ± standard deviation)</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Term</translation>
    </message>
    <message>
        <source>x / column 1</source>
        <translation>x / column 1</translation>
    </message>
    <message>
        <source>y / column 2</source>
        <translation>y / column 2</translation>
    </message>
    <message>
        <source>z / column 3</source>
        <translation>z / column 3</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Quantity</translation>
    </message>
    <message>
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <source>2</source>
        <translation>2</translation>
    </message>
    <message>
        <source>3</source>
        <translation>3</translation>
    </message>
    <message>
        <source>No parameters: %1</source>
        <translation>No parameters: %1</translation>
    </message>
    <message>
        <source>Estimated parameters.</source>
        <translation>Estimated parameters.</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#b3261e&apos;&gt;&lt;b&gt;%1.&lt;/b&gt; The values below are what the solver reached, not a calibration.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#b3261e&apos;&gt;&lt;b&gt;%1.&lt;/b&gt; The values below are what the solver reached, not a calibration.&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Reference sensors (identity): %1.</source>
        <translation>Reference sensors (identity): %1.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Physical errors&lt;/b&gt; (from P = (T L A)&lt;sup&gt;-1&lt;/sup&gt;, Q = -P B&lt;sub&gt;0&lt;/sub&gt;; ± first-order sd, entries taken as independent)</source>
        <translation>&lt;b&gt;Physical errors&lt;/b&gt; (from P = (T L A)&lt;sup&gt;-1&lt;/sup&gt;, Q = -P B&lt;sub&gt;0&lt;/sub&gt;; ± first-order sd, entries taken as independent)</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::PositioningPanel</name>
    <message>
        <source>Simulate Table 2 target</source>
        <translation>Simulate Table 2 target</translation>
    </message>
    <message>
        <source>The paper&apos;s Table 2 case: 2 A m^2 at (1.25, 1.285, -0.75) m, moment +z, Table 1 errors on sensors 3 and 4, 0.05 nT noise</source>
        <translation>The paper&apos;s Table 2 case: 2 A m^2 at (1.25, 1.285, -0.75) m, moment +z, Table 1 errors on sensors 3 and 4, 0.05 nT noise</translation>
    </message>
    <message>
        <source>Locate in session data</source>
        <translation>Locate in session data</translation>
    </message>
    <message>
        <source>Target rows (segment &quot;target&quot;, or every row) of the session&apos;s log, with the session&apos;s calibration applied</source>
        <translation>Target rows (segment &quot;target&quot;, or every row) of the session&apos;s log, with the session&apos;s calibration applied</translation>
    </message>
    <message>
        <source>Dipole fit (12 components)</source>
        <translation>Dipole fit (12 components)</translation>
    </message>
    <message>
        <source>Closed form (Euler)</source>
        <translation>Closed form (Euler)</translation>
    </message>
    <message>
        <source>Background: subtract the log&apos;s when present</source>
        <translation>Background: subtract the log&apos;s when present</translation>
    </message>
    <message>
        <source>Background: ignore the log, fit a uniform field</source>
        <translation>Background: ignore the log, fit a uniform field</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Method:</translation>
    </message>
    <message>
        <source>Simulate the Table 2 target, or locate a target in the session&apos;s log (array static).</source>
        <translation>Simulate the Table 2 target, or locate a target in the session&apos;s log (array static).</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Quantity</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <source>simulation</source>
        <translation>simulation</translation>
    </message>
    <message>
        <source>The calibration changed: locate again to see its effect.</source>
        <translation>The calibration changed: locate again to see its effect.</translation>
    </message>
    <message>
        <source>Simulate Table 2 &amp;target</source>
        <translation>Simulate Table 2 &amp;target</translation>
    </message>
    <message>
        <source>&amp;Locate target</source>
        <translation>&amp;Locate target</translation>
    </message>
    <message>
        <source>The session holds no samples: open a target log or simulate.</source>
        <translation>The session holds no samples: open a target log or simulate.</translation>
    </message>
    <message>
        <source>A positioning job is running.</source>
        <translation>A positioning job is running.</translation>
    </message>
    <message>
        <source>Locating (%1)...</source>
        <translation>Locating (%1)...</translation>
    </message>
    <message>
        <source>Located (%1): %2 target and %3 background samples.</source>
        <translation>Located (%1): %2 target and %3 background samples.</translation>
    </message>
    <message>
        <source>before: %1</source>
        <translation>before: %1</translation>
    </message>
    <message>
        <source>after: %1</source>
        <translation>after: %1</translation>
    </message>
    <message>
        <source>No target found in %1: the data hold no magnetic anomaly above the noise (the fit puts it %2 m away, give or take %3 m). Record with the target near the array, or mark target and background segments.</source>
        <translation>No target found in %1: the data hold no magnetic anomaly above the noise (the fit puts it %2 m away, give or take %3 m). Record with the target near the array, or mark target and background segments.</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::PositioningView</name>
    <message>
        <source>No positioning result yet: locate the target in the session&apos;s data, or simulate the paper&apos;s Table 2 target.</source>
        <translation>No positioning result yet: locate the target in the session&apos;s data, or simulate the paper&apos;s Table 2 target.</translation>
    </message>
    <message>
        <source>distance error %1: %2 m</source>
        <translation>distance error %1: %2 m</translation>
    </message>
    <message>
        <source>before</source>
        <translation>before</translation>
    </message>
    <message>
        <source>uncorrected</source>
        <translation>uncorrected</translation>
    </message>
    <message>
        <source>after: %1 m</source>
        <translation>after: %1 m</translation>
    </message>
    <message>
        <source>|m| = %1 A m^2 at %2 m</source>
        <translation>|m| = %1 A m^2 at %2 m</translation>
    </message>
    <message>
        <source>Plan (x-y), seen from above</source>
        <translation>Plan (x-y), seen from above</translation>
    </message>
    <message>
        <source>Elevation (x-z), seen from -y</source>
        <translation>Elevation (x-z), seen from -y</translation>
    </message>
    <message>
        <source>%1 (m)</source>
        <translation>%1 (m)</translation>
    </message>
    <message>
        <source>uncorrected: (%1, %2) off scale</source>
        <translation>uncorrected: (%1, %2) off scale</translation>
    </message>
    <message>
        <source>x  before correction</source>
        <translation>x  before correction</translation>
    </message>
    <message>
        <source>x  uncorrected</source>
        <translation>x  uncorrected</translation>
    </message>
    <message>
        <source>o  after correction</source>
        <translation>o  after correction</translation>
    </message>
    <message>
        <source>&lt;&gt; true position</source>
        <translation>&lt;&gt; true position</translation>
    </message>
    <message>
        <source>shaded: 95 % ellipse</source>
        <translation>shaded: 95 % ellipse</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::ResultsView</name>
    <message>
        <source>Invariant:</source>
        <translation>Invariant:</translation>
    </message>
    <message>
        <source>C_T (tensor norm)</source>
        <translation>C_T (tensor norm)</translation>
    </message>
    <message>
        <source>|I1| (second invariant)</source>
        <translation>|I1| (second invariant)</translation>
    </message>
    <message>
        <source>|I2| (determinant)</source>
        <translation>|I2| (determinant)</translation>
    </message>
    <message>
        <source>Which rotation invariant to plot. In a uniform field all are 0 for a perfectly calibrated array.</source>
        <translation>Which rotation invariant to plot. In a uniform field all are 0 for a perfectly calibrated array.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Solver summary&lt;/b&gt;</source>
        <translation>&lt;b&gt;Solver summary&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;No calibration yet.&lt;/b&gt; Acquire or open a log, then press Calibrate (Ctrl+K).</source>
        <translation>&lt;b&gt;No calibration yet.&lt;/b&gt; Acquire or open a log, then press Calibrate (Ctrl+K).</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n sample</numerusform>
            <numerusform>%n samples</numerusform>
        </translation>
    </message>
    <message>
        <source>before</source>
        <translation>before</translation>
    </message>
    <message>
        <source>after</source>
        <translation>after</translation>
    </message>
    <message>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>median</source>
        <translation>median</translation>
    </message>
    <message>
        <source>95th percentile</source>
        <translation>95th percentile</translation>
    </message>
    <message>
        <source>RMS reduced by a factor of %1.</source>
        <translation>RMS reduced by a factor of %1.</translation>
    </message>
    <message>
        <source>Total field error | |B| - F |: before %1, after %2</source>
        <translation>Total field error | |B| - F |: before %1, after %2</translation>
    </message>
    <message>
        <source>No warnings.</source>
        <translation>No warnings.</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Warnings</translation>
    </message>
    <message>
        <source>| |B| - F | (total field error, nT)</source>
        <translation>| |B| - F | (total field error, nT)</translation>
    </message>
    <message>
        <source>Stage details (solver&apos;s own text):</source>
        <translation>Stage details (solver&apos;s own text):</translation>
    </message>
    <message numerus="yes">
        <source>%Ln sample(s)</source>
        <translation>
            <numerusform>%Ln sample</numerusform>
            <numerusform>%Ln samples</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SerialControls</name>
    <message>
        <source>port or path, e.g. /dev/pts/3</source>
        <translation>port or path, e.g. /dev/pts/3</translation>
    </message>
    <message>
        <source>Pick a port (the list follows plug and unplug) or type a device path.</source>
        <translation>Pick a port (the list follows plug and unplug) or type a device path.</translation>
    </message>
    <message>
        <source>no parity</source>
        <translation>no parity</translation>
    </message>
    <message>
        <source>even</source>
        <translation>even</translation>
    </message>
    <message>
        <source>odd</source>
        <translation>odd</translation>
    </message>
    <message>
        <source>no flow control</source>
        <translation>no flow control</translation>
    </message>
    <message>
        <source>RTS/CTS</source>
        <translation>RTS/CTS</translation>
    </message>
    <message>
        <source>XON/XOFF</source>
        <translation>XON/XOFF</translation>
    </message>
    <message>
        <source>$TCS: NMEA-style lines with checksum; CSV: the log&apos;s columns.</source>
        <translation>$TCS: NMEA-style lines with checksum; CSV: the log&apos;s columns.</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Port:</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SerialSource</name>
    <message>
        <source>Serial %1, %2 baud, %3</source>
        <translation>Serial %1, %2 baud, %3</translation>
    </message>
    <message>
        <source>No serial port chosen: pick one from the list or type a path.</source>
        <translation>No serial port chosen: pick one from the list or type a path.</translation>
    </message>
    <message numerus="yes">
        <source>%1 The port was closed; %n sample(s) acquired kept.</source>
        <translation>
            <numerusform>%1 The port was closed; the %n sample acquired is kept.</numerusform>
            <numerusform>%1 The port was closed; all %n samples acquired are kept.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::PreparePanel</name>
    <message>
        <source>operator</source>
        <translation>operator</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>moving</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>outlier</translation>
    </message>
    <message>
        <source>Drag on the plot to</source>
        <translation>Drag on the plot to</translation>
    </message>
    <message>
        <source>exclude a time range</source>
        <translation>exclude a time range</translation>
    </message>
    <message>
        <source>set the time window</source>
        <translation>set the time window</translation>
    </message>
    <message>
        <source>Use all times</source>
        <translation>Use all times</translation>
    </message>
    <message>
        <source>Remove the time window: every time is used again.</source>
        <translation>Remove the time window: every time is used again.</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>time (s)</translation>
    </message>
    <message>
        <source>|B| raw (nT)</source>
        <translation>|B| raw (nT)</translation>
    </message>
    <message>
        <source>|B|</source>
        <translation>|B|</translation>
    </message>
    <message>
        <source>outliers</source>
        <translation>outliers</translation>
    </message>
    <message>
        <source>Exclude moving segments</source>
        <translation>Exclude moving segments</translation>
    </message>
    <message>
        <source>Leave out the samples taken while the array was turning (found with a stillness threshold from the noise), refreshed before each calibration.</source>
        <translation>Leave out the samples taken while the array was turning (found with a stillness threshold from the noise), refreshed before each calibration.</translation>
    </message>
    <message>
        <source>Skip unreadable rows when opening a log</source>
        <translation>Skip unreadable rows when opening a log</translation>
    </message>
    <message>
        <source>A malformed row is skipped and counted (its file and line are named) instead of refusing the log.</source>
        <translation>A malformed row is skipped and counted (its file and line are named) instead of refusing the log.</translation>
    </message>
    <message>
        <source>Exclude outliers</source>
        <translation>Exclude outliers</translation>
    </message>
    <message>
        <source>Exclude the samples the last robust fit flagged, then calibrate again.</source>
        <translation>Exclude the samples the last robust fit flagged, then calibrate again.</translation>
    </message>
    <message>
        <source>Re-include outliers</source>
        <translation>Re-include outliers</translation>
    </message>
    <message>
        <source>From (s)</source>
        <translation>From (s)</translation>
    </message>
    <message>
        <source>To (s)</source>
        <translation>To (s)</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Why</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>Remove selected</translation>
    </message>
    <message>
        <source>Remove all</source>
        <translation>Remove all</translation>
    </message>
    <message>
        <source>Time window %1 s to %2 s</source>
        <translation>Time window %1 s to %2 s</translation>
    </message>
    <message>
        <source>All times</source>
        <translation>All times</translation>
    </message>
    <message>
        <source>No outliers flagged (a robust fit marks them here).</source>
        <translation>No outliers flagged (a robust fit marks them here).</translation>
    </message>
    <message>
        <source>C_T raw (nT/m)</source>
        <translation>C_T raw (nT/m)</translation>
    </message>
    <message>
        <source>C_T</source>
        <translation>C_T</translation>
    </message>
    <message numerus="yes">
        <source>%n outlier(s) flagged by the last fit (red crosses); outliers excluded: %1.</source>
        <translation>
            <numerusform>%n outlier flagged by the last fit (red crosses); outliers excluded: %1.</numerusform>
            <numerusform>%n outliers flagged by the last fit (red crosses); outliers excluded: %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The calibration uses %1 of %n sample(s).</source>
        <translation>
            <numerusform>The calibration uses %1 of %n sample.</numerusform>
            <numerusform>The calibration uses %1 of %n samples.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SegmentMarks</name>
    <message>
        <source>Mark the samples from now on as background (no target near the array); press again to stop. Positioning subtracts the background.</source>
        <translation>Mark the samples from now on as background (no target near the array); press again to stop. Positioning subtracts the background.</translation>
    </message>
    <message>
        <source>Mark the samples from now on as target (the magnet near the array); press again to stop. Positioning locates it.</source>
        <translation>Mark the samples from now on as target (the magnet near the array); press again to stop. Positioning locates it.</translation>
    </message>
    <message>
        <source>Stop background</source>
        <translation>Stop background</translation>
    </message>
    <message>
        <source>Mark background</source>
        <translation>Mark background</translation>
    </message>
    <message>
        <source>Stop target</source>
        <translation>Stop target</translation>
    </message>
    <message>
        <source>Mark target</source>
        <translation>Mark target</translation>
    </message>
    <message>
        <source>Marking: background</source>
        <translation>Marking: background</translation>
    </message>
    <message>
        <source>Marking: target</source>
        <translation>Marking: target</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::GuardedApplication</name>
    <message>
        <source>An internal error stopped the last action: %1.</source>
        <translation>An internal error stopped the last action: %1.</translation>
    </message>
    <message>
        <source>No acquisition was running. Please report this error.</source>
        <translation>No acquisition was running. Please report this error.</translation>
    </message>
    <message>
        <source>The samples acquired so far are safe in the session journal %1. Save the session (File &gt; Save session log), then restart TensorCal; please report this error.</source>
        <translation>The samples acquired so far are safe in the session journal %1. Save the session (File &gt; Save session log), then restart TensorCal; please report this error.</translation>
    </message>
    <message>
        <source>an unknown exception</source>
        <translation>an unknown exception</translation>
    </message>
    <message>
        <source>TensorCal: internal error</source>
        <translation>TensorCal: internal error</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SessionActions</name>
    <message>
        <source>Who, where and with what: written into the session log</source>
        <translation>Who, where and with what: written into the session log</translation>
    </message>
    <message>
        <source>Session &amp;details...</source>
        <translation>Session &amp;details...</translation>
    </message>
    <message>
        <source>&amp;Save session log</source>
        <translation>&amp;Save session log</translation>
    </message>
    <message>
        <source>Save session log &amp;as...</source>
        <translation>Save session log &amp;as...</translation>
    </message>
    <message>
        <source>Session details: not entered</source>
        <translation>Session details: not entered</translation>
    </message>
    <message>
        <source>Session: %1</source>
        <translation>Session: %1</translation>
    </message>
    <message>
        <source>Save session log</source>
        <translation>Save session log</translation>
    </message>
    <message>
        <source>The session has no samples yet.</source>
        <translation>The session has no samples yet.</translation>
    </message>
    <message>
        <source>tensorcal logs (*.csv)</source>
        <translation>tensorcal logs (*.csv)</translation>
    </message>
    <message>
        <source>Could not save the session log %1: %2</source>
        <translation>Could not save the session log %1: %2</translation>
    </message>
    <message>
        <source>Unsaved samples</source>
        <translation>Unsaved samples</translation>
    </message>
    <message>
        <source>Save them before %1?</source>
        <translation>Save them before %1?</translation>
    </message>
    <message numerus="yes">
        <source>Saved %Ln sample(s) to %1.</source>
        <translation>
            <numerusform>Saved %Ln sample to %1.</numerusform>
            <numerusform>Saved %Ln samples to %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The session has %Ln sample(s) not saved in a log.</source>
        <translation>
            <numerusform>The session has %Ln sample not saved in a log.</numerusform>
            <numerusform>The session has %Ln samples not saved in a log.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SessionDialog</name>
    <message>
        <source>Session details</source>
        <translation>Session details</translation>
    </message>
    <message>
        <source>e.g. magnetically quiet hut, field station</source>
        <translation>e.g. magnetically quiet hut, field station</translation>
    </message>
    <message>
        <source>e.g. S1 1042, S2 1043, S3 1044, S4 1045</source>
        <translation>e.g. S1 1042, S2 1043, S3 1044, S4 1045</translation>
    </message>
    <message>
        <source>&amp;Operator:</source>
        <translation>&amp;Operator:</translation>
    </message>
    <message>
        <source>&amp;Site:</source>
        <translation>&amp;Site:</translation>
    </message>
    <message>
        <source>&amp;Instrument:</source>
        <translation>&amp;Instrument:</translation>
    </message>
    <message>
        <source>&amp;Array serials:</source>
        <translation>&amp;Array serials:</translation>
    </message>
    <message>
        <source>&amp;Notes:</source>
        <translation>&amp;Notes:</translation>
    </message>
    <message>
        <source>Written into the session log, the calibration file and the report. Remembered for each instrument.</source>
        <translation>Written into the session log, the calibration file and the report. Remembered for each instrument.</translation>
    </message>
</context>
<context>
    <name>FieldText</name>
    <message>
        <source>given (--field or the settings)</source>
        <translation>given (--field or the settings)</translation>
    </message>
    <message>
        <source>the log&apos;s f_ref column (mean over the samples)</source>
        <translation>the log&apos;s f_ref column (mean over the samples)</translation>
    </message>
    <message>
        <source>the fitted ellipsoid&apos;s geometric-mean radius (no field given: the absolute scale is not determined)</source>
        <translation>the fitted ellipsoid&apos;s geometric-mean radius (no field given: the absolute scale is not determined)</translation>
    </message>
    <message>
        <source>Total field F = %1 nT, source: %2</source>
        <translation>Total field F = %1 nT, source: %2</translation>
    </message>
    <message>
        <source>IGRF-14 at the place and date given (--igrf)</source>
        <translation>IGRF-14 at the place and date given (--igrf)</translation>
    </message>
    <message>
        <source>Total field F = %1 nT, source: IGRF-14 at %2 deg, %3 deg, %4 m above the WGS84 ellipsoid on %5 (the main field only)</source>
        <translation>Total field F = %1 nT, source: IGRF-14 at %2 deg, %3 deg, %4 m above the WGS84 ellipsoid on %5 (the main field only)</translation>
    </message>
</context>
</TS>
