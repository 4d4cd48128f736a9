// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The guided rotation procedure, pure code: the turntable plan an operator follows, a real-time
// simulation of an operator following it, static and moving segments detected in the data,
// orientations counted per rotation axis, attitude coverage on an equal-area map, and the
// "enough data" verdict from the identifiability of a quick calibration.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tensorcal/calibration.h"
#include "tensorcal/dataset.h"
#include "tensorcal/simulation.h"
#include "tensorcal/site_gradient.h"
#include "tensorcal/status.h"

namespace tensorcal {

// One turntable position: the table's vertical axis tilted by tilt_deg about the array's
// x (tilt_axis 0) or y (1) axis, then the table turned to heading_deg about the array's z.
struct TurntableStep {
    int tilt_axis = 0;
    double tilt_deg = 0.0;
    double heading_deg = 0.0;
};

struct ProcedurePlan {
    std::vector<TurntableStep> steps;  // one pass
    double hold_s = 2.0;               // hold each position at least this long
    double move_s = 1.0;               // time to reach the next position (simulation)
    bool two_pass = false;  // pass A: sensors at positions 1 & 3; pass B: 2 & 4, same steps
    // A hold records a step when its field direction (or logged attitude) is within this of
    // the step's: the field direction the step's attitude gives the site field (matchPlan).
    double tolerance_deg = 3.0;

    int passes() const { return two_pass ? 2 : 1; }
    int totalSteps() const { return static_cast<int>(steps.size()) * passes(); }
};

struct PlanOptions {
    std::vector<double> tilts_x_deg{0.0, 30.0, 60.0, 90.0};
    std::vector<double> tilts_y_deg{30.0, 60.0};
    double heading_step_deg = 30.0;  // the table is turned in these steps through 360 deg
    double hold_s = 2.0;
    double move_s = 1.0;
    bool two_pass = false;
    double tolerance_deg = 3.0;

    bool isValid(std::string* why) const;
};

// Tilts about x, then about y; at each tilt the full turn of the table in heading steps.
ProcedurePlan turntablePlan(const PlanOptions& options = {});

// A custom plan from a plan file's text (docs/formats.md "Plan file": hold_s, move_s, two_pass and
// one "step x|y TILT HEADING" line per step, # comments). `name` names the file in messages,
// which give the line. *out is untouched on error.
Status parsePlan(std::string_view text, const std::string& name, ProcedurePlan* out);
Status loadPlanFile(const std::string& path, ProcedurePlan* out);

// The array -> world rotation of a step (the simulator's convention: tilt, then heading).
Eigen::Quaterniond stepAttitude(const TurntableStep& step);

// A step of the plan as data: what stepInstruction() says, for other words (the GUI's).
struct StepDescription {
    int number = 0;         // 1-based within its pass; 0 when the plan has no steps
    int of = 0;             // steps per pass
    char pass = 0;          // 'A' (sensors at 1 & 3) or 'B' (2 & 4) in two-pass plans, else 0
    bool new_tilt = false;  // the tilt changes here: the operator tilts before turning
    TurntableStep step;
    double hold_s = 0.0;
};

// Step `index` (clamped to 0 .. totalSteps-1).
StepDescription describeStep(const ProcedurePlan& plan, int index);

// What the operator does for step `index` (0 .. totalSteps-1), as a message and in English.
Message stepMessage(const ProcedurePlan& plan, int index);
std::string stepInstruction(const ProcedurePlan& plan, int index);  // renderEnglish(stepMessage)

// An operator following the plan in real time: holds each step for hold_s, then moves to the
// next in move_s (smooth interpolation). Readings come from the simulator's field and error
// model (SimulationOptions: field, gradient, target, errors or truth, noise, seed).
class ProcedureSimulator {
  public:
    ProcedureSimulator(const SimulationOptions& simulation, ProcedurePlan plan);

    double duration_s() const;
    const ProcedurePlan& plan() const { return plan_; }
    const ArrayCorrection& truth() const { return truth_; }
    const ArrayGeometry& geometry() const { return sim_.geometry; }
    // Attitude at t_s; *step = global step index while holding, -1 while moving.
    Eigen::Quaterniond attitudeAt(double t_s, int* step = nullptr) const;
    // The sample an instrument would report at t_s (noise drawn from the simulator's seed).
    // step is the step within its pass while holding, -1 while moving; pass 'A'/'B' when
    // two-pass, and only the pass's sensors are measured.
    Sample sampleAt(double t_s);
    // The array's temperature from now on (logged as temp_C): each sensor's offsets drift by
    // SimulationOptions::temp_drift_nT_per_C per degC about ref_C. NaN: none (the default).
    void setTemperature(double temp_C, double ref_C);

  private:
    SimulationOptions sim_;
    ProcedurePlan plan_;
    ArrayCorrection truth_;
    std::vector<Eigen::Matrix3d> inverse_P_;
    Eigen::Vector3d earth_nT_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> noise_{0.0, 1.0};
    double temp_C_ = std::numeric_limits<double>::quiet_NaN(), temp_ref_C_ = 0.0;
};

// A hold is found from the data, not from a fixed duration: a window of the last
// max(min_hold_samples, min_hold_s x rate) samples whose variance is below what the sensor
// noise explains (estimated from the data unless given) and below still_nT. Consecutive still
// windows make one hold; samples in no hold are moving and still count as orientations
// ("swept") when their field direction is new: a continuous rotation counts too.
struct SegmentOptions {
    double noise_nT = 0.0;         // sensor noise per component; 0 = estimated from the data
    double noise_floor_nT = 0.02;  // the estimate's floor (noise-free or quantised data)
    double still_nT = 100.0;       // a window whose RMS spread exceeds this moves, whatever noise
    double min_hold_s = 0.3;       // a hold spans at least this long ...
    int min_hold_samples = 4;      // ... and at least this many samples
    double same_orientation_deg = 2.0;  // field directions closer than this: same orientation

    bool isValid(std::string* why) const;
};

// A static segment: the array held still. Readings averaged over the segment.
struct StaticSegment {
    std::size_t begin = 0, end = 0;  // sample indices [begin, end) in arrival order
    double t_begin_s = 0.0, t_end_s = 0.0;
    Readings mean_nT;  // NaN for sensors not measured in the segment
    char pass = 0;     // 'A' (sensors 1 & 3 only), 'B' (2 & 4 only) or 0 (all)
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit field direction, array frame
    int axis = -1;  // rotation axis (0 x, 1 y, 2 z) from the pass's previous orientation
    bool new_orientation = true;  // false: repeats an orientation already recorded
    // The mean logged attitude (array -> lab) when every sample of the hold had one.
    bool has_attitude = false;
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();

    double duration_s() const { return t_end_s - t_begin_s; }
};

// A moving sample whose field direction no earlier moving sample had (within
// same_orientation_deg): one reading of an orientation swept through while turning.
struct SweptSample {
    std::size_t index = 0;  // in arrival order
    double t_s = 0.0;
    Readings b_nT;
    char pass = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    int axis = -1;  // as StaticSegment::axis, from the plane of the turn that reached it
    // False: an earlier swept direction lies within the orientation chord (where the turns
    // about two axes cross), so it is no new orientation, but it is one for its axis: the
    // per-axis counts take it, the orientation count and the data do not.
    bool new_orientation = true;
};

// Incremental segment detector: feed samples in arrival order (any chunking gives the same
// segments).
class ProcedureTracker {
  public:
    explicit ProcedureTracker(SegmentOptions options = {});
    void add(std::span<const Sample> samples);
    void reset();

    std::size_t sampleCount() const { return count_; }
    bool moving() const { return !in_run_; }
    double runSeconds() const;  // how long the current hold has lasted (0 while moving)
    // Completed static segments plus the current run.
    std::vector<StaticSegment> segments() const;
    // Swept orientations not within same_orientation_deg of a held one, in arrival order.
    std::vector<SweptSample> swept() const;
    std::size_t sweptCandidates() const { return swept_.size(); }
    const SegmentOptions& options() const { return options_; }
    // What the detector derived from the data so far (0 before the first full window).
    double noise_nT() const;  // per component, as used for the threshold
    double rate_Hz() const;
    int windowSamples() const;  // samples in a hold's shortest window at this rate
    // The lowest and highest temperature of any sensor (temp_C, temp1_C..) seen so far, degC;
    // NaN before the first logged temperature.
    double tempLow_C() const { return temp_lo_C_; }
    double tempHigh_C() const { return temp_hi_C_; }

  private:
    struct Pending {
        std::size_t index = 0;
        Sample sample;
        bool in_run = false;
    };
    void push(const Sample& s, int ref);
    double windowVariance(Eigen::Vector3d* mean) const;
    void accumulate(Pending& p);
    void closeRun();
    void flushWindow();
    void sweep(const Pending& p);
    StaticSegment makeSegment() const;
    void classify(StaticSegment& s, const std::vector<StaticSegment>& before) const;
    void noteVariance(double variance, int samples);

    SegmentOptions options_;
    std::vector<StaticSegment> done_;
    std::size_t count_ = 0;
    // The window: the latest samples of the reference sensor, oldest first.
    std::deque<Pending> window_;
    int anchor_sensor_ = -1;
    // The rate: median of the first sample intervals.
    std::vector<double> intervals_s_;
    double rate_Hz_ = 0.0;
    // Noise: log-spaced histogram of window variance estimates of sigma^2.
    std::vector<std::uint32_t> noise_hist_;
    std::uint64_t noise_windows_ = 0;
    double noise_var_ = 0.0;  // cached: the histogram's quantile, refreshed as windows arrive
    // The current run.
    bool in_run_ = false;
    std::size_t run_begin_ = 0, run_samples_ = 0;
    double run_t0_ = 0.0, run_t1_ = 0.0;
    Eigen::Vector3d run_direction_ = Eigen::Vector3d::UnitX();
    std::array<Eigen::Vector3d, kMaxSensors> sum_{};
    std::array<std::size_t, kMaxSensors> n_{};
    Eigen::Vector4d q_sum_ = Eigen::Vector4d::Zero();  // the run's attitudes, sign-aligned
    std::size_t q_n_ = 0;
    // Swept candidates and a hash of their directions (cube cells of the orientation chord);
    // one hash per rotation axis of the candidates attributed to it.
    std::vector<SweptSample> swept_;
    std::unordered_multimap<std::int64_t, std::uint32_t> swept_hash_;
    std::array<std::unordered_multimap<std::int64_t, std::uint32_t>, 3> axis_hash_;
    // The latest swept directions (any newness), oldest first: the turn's plane is read
    // from three of them.
    std::deque<std::pair<char, Eigen::Vector3d>> turn_;
    double temp_lo_C_ = std::numeric_limits<double>::quiet_NaN();
    double temp_hi_C_ = std::numeric_limits<double>::quiet_NaN();
};

// Equal-area map of unit directions (Lambert cylindrical): columns split the azimuth, rows
// split z = sin(elevation) in equal steps, so every cell covers the same solid angle.
struct CoverageMap {
    int columns = 12, rows = 6;
    std::vector<int> counts;  // row-major, row 0 at z = -1

    static int cellOf(const Eigen::Vector3d& direction, int columns, int rows);
    int covered() const;
    double fraction() const;
};

CoverageMap coverageMap(std::span<const Eigen::Vector3d> directions, int columns = 12,
                        int rows = 6);

// The quick calibration's 24 parameters, 6 equations per orientation: fewer cannot run.
inline constexpr int kQuickCalibrationOrientations = 5;

struct ProcedureOptions {
    ArrayGeometry geometry = crossGeometry();
    bool two_pass = false;
    int min_orientations = 12;   // distinct orientations (paired steps in two-pass mode)
    double min_coverage = 0.20;  // fraction of the equal-area cells holding a direction
};

struct ProcedureAssessment {
    int orientations = 0;           // usable orientations (paired steps when two-pass)
    int held = 0, swept = 0;        // of which held still, and swept through while turning
    int pass_a = 0, pass_b = 0;     // distinct orientations per pass (two-pass mode)
    std::array<int, 3> per_axis{};  // new orientations reached by turning about x, y, z
    CoverageMap coverage;
    bool calibrated = false;  // the quick calibration ran
    bool identifiable = false;
    double condition_number = 0.0;
    double ct_before_max = 0.0, ct_after_max = 0.0;  // quick calibration, nT/m
    int min_orientations = 0;  // the minimums the verdict compares with (at least the quick one)
    double min_coverage = 0.0;
    bool enough = false;
    Message verdict;       // what is missing, or that the data are enough
    CalibrationData data;  // one complete reading per orientation, for the quick calibration
};

// Counts, coverage, and a quick linear calibration (uniform field, components) on one reading
// per orientation (a hold's mean, or a swept sample): "enough" when the calibration is
// identifiable and the counts and coverage reach the options' minimums. Two-pass: holds only.
ProcedureAssessment assessProcedure(const std::vector<StaticSegment>& segments,
                                    const ProcedureOptions& options,
                                    std::span<const SweptSample> swept = {});
ProcedureAssessment assessProcedure(const ProcedureTracker& tracker,
                                    const ProcedureOptions& options);

// Which plan step each hold recorded. A hold records a step when its attitude matches the
// step's within plan.tolerance_deg: the logged attitude when the hold has one, else the held
// mean field direction at the first measured sensor against the direction the step's
// attitude turns the site field into (array frame). The site field's direction is fixed by
// the first hold with a logged attitude, else by the first hold, taken as the plan's first
// step. Among the steps within the tolerance the next one of the plan wins, else the nearest
// not yet recorded; a hold near recorded steps only repeats them; one near no step is an
// extra orientation. Repeats of an earlier hold's orientation (new_orientation false) count
// nothing. Pass A holds match pass A steps, B holds B steps (two-pass plans).
struct PlanMatch {
    std::vector<int> step_of_segment;  // per segment: the global step it recorded, else -1
    std::vector<char> done;            // per global step (totalSteps): recorded
    int recorded = 0;                  // steps recorded
    int extra = 0;                     // new orientations that match no step
    int last = -1;                     // the step the latest matching hold recorded
    bool current_extra = false;        // the last segment is a new orientation off the plan
};
PlanMatch matchPlan(const ProcedurePlan& plan, const std::vector<StaticSegment>& segments);

// Where the operator is in the plan.
struct GuideState {
    int step = 0;            // next step to record, 0 .. totalSteps (== totalSteps: finished)
    std::vector<char> done;  // per global step: a hold matched it (matchPlan)
    int recorded = 0;        // steps done
    int extra = 0;           // held orientations matching no step
    bool off_plan = false;   // holding an orientation that matches no step
    bool holding = false;    // the array is still on a new orientation right now
    double held_s = 0.0;
    bool hold_countdown = false;  // holding, held_s < hold_s: "hold still" leads the instruction
    bool change_sensors = false;  // two-pass: pass A done, B not begun: move the sensors
    bool finished = false;
    Message instruction;  // what to do next
    // The rotation repeated at another temperature: which rotation this is, and,
    // when the first is finished and the log has temperatures, the offer of a second.
    int rotation = 1;
    bool offer_repeat = false;
    // The temperature span reached so far (tracker), against the span the site fit needs
    // for the temperature term (SiteFitOptions::min_temp_span_C; below it the coefficients
    // are not identifiable). has_temperature false: no temperature logged, no note.
    bool has_temperature = false;
    double temp_low_C = 0.0, temp_high_C = 0.0, temp_span_C = 0.0;
    bool temp_span_enough = false;
    Message temperature;  // GuideTempSpan or GuideTempSpanTooSmall
};

// A second rotation at another temperature: the plan again from its first step, counted from
// first_sample (the tracker's sample count when it began), its orientations new again.
struct GuideRotation {
    int rotation = 1;  // 1: the first rotation; 2: the repeat
    std::size_t first_sample = 0;
    double min_temp_span_C = SiteFitOptions{}.min_temp_span_C;
};

GuideState guideState(const ProcedurePlan& plan, const ProcedureTracker& tracker,
                      const GuideRotation& rotation = {});

}  // namespace tensorcal
