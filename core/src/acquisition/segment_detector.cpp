// SPDX-License-Identifier: GPL-3.0-or-later
// Holds and swept orientations found from the data: a window of a rate-derived number of
// samples is still when its variance is what the sensor noise explains (the noise estimated
// from the windows themselves), and every moving sample with a new field direction counts.
#include <algorithm>
#include <cmath>

#include "tensorcal/procedure.h"

namespace tensorcal {
namespace {
constexpr double kDeg = M_PI / 180.0;

// Quantile of chi-square with k degrees of freedom (Wilson-Hilferty: within ~1 % for k >= 3).
double chiSquareQuantile(double z, double k) {
    const double a = 2.0 / (9.0 * k);
    const double c = 1.0 - a + z * std::sqrt(a);
    return k * c * c * c;
}
constexpr double kZ05 = -1.644854;   // the noise estimate starts at the 5 % quantile
constexpr double kZ9999 = 3.719016;  // a still window's variance: below the 0.9999 quantile
// A sample joins a hold when within the 0.99999 quantile of chi2(3) of the hold's mean: the
// window's variance alone would let the first samples of a turn in.
constexpr double kChi2Three99999 = 25.90;
constexpr std::size_t kRateIntervals = 32;  // the rate: median of the first intervals
// Noise histogram: log10 of the per-window sigma^2 estimate, 0.01 decade bins.
constexpr double kHistLo = -6.0, kHistStep = 0.01;
constexpr int kHistBins = 2000;
// Swept directions: never finer than this, so the candidates stay bounded (~1.6e5).
constexpr double kMinSweptDeg = 0.5;

int firstMeasured(const Sample& s) {
    for (int i = 0; i < kMaxSensors; ++i)
        if (s.measured(i)) return i;
    return -1;
}

char passOf(const bool measured[kMaxSensors]) {
    if (measured[0] && measured[2] && !measured[1] && !measured[3]) return 'A';
    if (measured[1] && measured[3] && !measured[0] && !measured[2]) return 'B';
    return 0;
}

// The rotation axis between two field directions: a turn about array axis k leaves the
// field's k component unchanged, so it is the one that changed least.
int axisBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const Eigen::Vector3d change = to - from;
    if (change.norm() < 1e-9) return -1;
    int axis = -1;
    change.cwiseAbs().minCoeff(&axis);
    return axis;
}

// The rotation axis of a turn through three directions a chord apart: both chords lie in the
// plane normal to the axis, so their cross product points along it. Reading it from one chord
// (axisBetween) fails where the chord runs along an array axis: two components then barely
// change and the noise picks. -1 when the three are too nearly in line to say.
int turnAxis(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1, const Eigen::Vector3d& d2) {
    const Eigen::Vector3d a = d1 - d0, b = d2 - d1;
    const Eigen::Vector3d n = a.cross(b);
    if (!(n.norm() > 0.01 * a.norm() * b.norm())) return -1;  // chords within 0.6 deg
    int axis = -1;
    n.cwiseAbs().maxCoeff(&axis);
    return axis;
}

double sweptChord(const SegmentOptions& o) {
    return 2.0 * std::sin(0.5 * std::max(o.same_orientation_deg, kMinSweptDeg) * kDeg);
}

std::int64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t off = 1 << 20;
    return ((x + off) << 42) | ((y + off) << 21) | (z + off);
}
}  // namespace

bool SegmentOptions::isValid(std::string* why) const {
    if (!(noise_nT >= 0.0) || !(noise_floor_nT > 0.0) || !(still_nT > 0.0) ||
        !(min_hold_s >= 0.0) || min_hold_samples < 2 || !(same_orientation_deg >= 0.0)) {
        if (why)
            *why =
                "noise_nT and min_hold_s must be >= 0, noise_floor_nT and still_nT > 0, "
                "min_hold_samples >= 2, same_orientation_deg >= 0";
        return false;
    }
    return true;
}

ProcedureTracker::ProcedureTracker(SegmentOptions options) : options_(options) {
    reset();
}

void ProcedureTracker::reset() {
    done_.clear();
    temp_lo_C_ = temp_hi_C_ = std::numeric_limits<double>::quiet_NaN();
    count_ = 0;
    window_.clear();
    anchor_sensor_ = -1;
    intervals_s_.clear();
    rate_Hz_ = 0.0;
    noise_hist_.assign(kHistBins, 0);
    noise_windows_ = 0;
    noise_var_ = 0.0;
    in_run_ = false;
    run_samples_ = 0;
    swept_.clear();
    swept_hash_.clear();
    for (auto& h : axis_hash_) h.clear();
    turn_.clear();
}

double ProcedureTracker::runSeconds() const {
    return in_run_ ? run_t1_ - run_t0_ : 0.0;
}

double ProcedureTracker::rate_Hz() const {
    return rate_Hz_;
}

int ProcedureTracker::windowSamples() const {
    const int by_rate = static_cast<int>(std::ceil(options_.min_hold_s * rate_Hz_ - 1e-9));
    return std::max(options_.min_hold_samples, by_rate);
}

double ProcedureTracker::noise_nT() const {
    if (options_.noise_nT > 0.0) return options_.noise_nT;
    if (noise_windows_ == 0) return 0.0;
    return std::max(std::sqrt(noise_var_), options_.noise_floor_nT);
}

void ProcedureTracker::add(std::span<const Sample> samples) {
    for (const Sample& s : samples) {
        for (int k = 0; k < kMaxSensors; ++k) {  // temperature(k): its own, else the array's
            const double T = s.temperature(k);
            if (!std::isfinite(T)) continue;
            if (!(T >= temp_lo_C_)) temp_lo_C_ = T;  // NaN compares false: the first one
            if (!(T <= temp_hi_C_)) temp_hi_C_ = T;
        }
        const int ref = firstMeasured(s);
        if (ref >= 0) push(s, ref);  // nothing measured: cannot be still or moving, only counted
        ++count_;
    }
}

void ProcedureTracker::push(const Sample& s, int ref) {
    // A change of the measured sensor set (the next pass) ends the run and the window.
    if (ref != anchor_sensor_) {
        closeRun();
        flushWindow();
        anchor_sensor_ = ref;
    }
    if (!window_.empty() && intervals_s_.size() < kRateIntervals) {
        const double dt = s.t_s - window_.back().sample.t_s;
        if (dt > 0.0 && std::isfinite(dt)) {
            intervals_s_.push_back(dt);
            std::vector<double> sorted = intervals_s_;
            std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
            rate_Hz_ = 1.0 / sorted[sorted.size() / 2];
        }
    }
    window_.push_back({count_, s, false});
    const auto m = static_cast<std::size_t>(windowSamples());
    while (window_.size() > m) {
        if (!window_.front().in_run) sweep(window_.front());
        window_.pop_front();
    }
    if (window_.size() < m) return;

    Eigen::Vector3d mean;
    const double variance = windowVariance(&mean);
    const int dof = 3 * (static_cast<int>(m) - 1);
    noteVariance(variance, static_cast<int>(m));
    const double sigma = noise_nT();
    const double limit = sigma * sigma * chiSquareQuantile(kZ9999, dof) / dof;
    bool quiet = variance <= limit && variance <= options_.still_nT * options_.still_nT;
    const Eigen::Vector3d direction = mean.normalized();
    // A slow turn whose windows all look still is split where it has turned too far.
    const bool drifted = in_run_ && direction.dot(run_direction_) <
                                        std::cos(0.5 * options_.same_orientation_deg * kDeg);
    if (in_run_ && quiet) {
        const auto ref = static_cast<std::size_t>(anchor_sensor_);
        const Eigen::Vector3d run_mean = sum_[ref] / static_cast<double>(n_[ref]);
        if ((window_.back().sample.b_nT[ref] - run_mean).squaredNorm() >
            kChi2Three99999 * sigma * sigma)
            quiet = false;
    }
    if (in_run_ && (!quiet || drifted)) {
        closeRun();
        if (drifted) window_.clear();  // its samples are the closed hold's
        return;
    }
    if (!quiet) return;
    if (!in_run_) {
        // The first samples may be the end of the braking, hidden in the window's variance.
        const auto ref = static_cast<std::size_t>(anchor_sensor_);
        std::size_t first = 0;
        while (first + 1 < window_.size() &&
               (window_[first].sample.b_nT[ref] - mean).squaredNorm() >
                   kChi2Three99999 * sigma * sigma)
            ++first;
        in_run_ = true;
        run_begin_ = window_[first].index;
        run_t0_ = window_[first].sample.t_s;
        run_samples_ = 0;
        run_direction_ = direction;
        sum_.fill(Eigen::Vector3d::Zero());
        n_.fill(0);
        q_sum_.setZero();
        q_n_ = 0;
        for (std::size_t k = first; k < window_.size(); ++k) accumulate(window_[k]);
    } else {
        accumulate(window_.back());
    }
}

double ProcedureTracker::windowVariance(Eigen::Vector3d* mean) const {
    const auto ref = static_cast<std::size_t>(anchor_sensor_);
    // About the first sample: the field's 5e4 nT would cost digits in a sum of squares.
    const Eigen::Vector3d origin = window_.front().sample.b_nT[ref];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double sq = 0.0;
    for (const Pending& p : window_) {
        const Eigen::Vector3d d = p.sample.b_nT[ref] - origin;
        sum += d;
        sq += d.squaredNorm();
    }
    const double n = static_cast<double>(window_.size());
    *mean = origin + sum / n;
    return std::max(0.0, (sq - sum.squaredNorm() / n) / (3.0 * (n - 1.0)));
}

void ProcedureTracker::noteVariance(double variance, int samples) {
    const int bin =
        variance > 0.0
            ? std::clamp(static_cast<int>(std::floor((std::log10(variance) - kHistLo) / kHistStep)),
                         0, kHistBins - 1)
            : 0;
    ++noise_hist_[static_cast<std::size_t>(bin)];
    ++noise_windows_;
    // Refreshed on every window at first, then every 64th: cheap on long logs.
    if (noise_windows_ > 256 && noise_windows_ % 64 != 0) return;
    auto centre = [](int b) {
        return b == 0 ? 0.0 : std::pow(10.0, kHistLo + (b + 0.5) * kHistStep);
    };
    // A still window's variance is sigma^2 chi2(dof)/dof. Start from the 5 % quantile (inside
    // the still windows when they are at least a tenth of the data), then take the mean of the
    // windows that this sigma calls still, twice: the still windows' own mean, unbiased by how
    // much of the data moves.
    const double dof = 3.0 * (samples - 1);
    const double target = 0.05 * static_cast<double>(noise_windows_);
    double cumulative = 0.0;
    int b = 0;
    for (; b < kHistBins - 1; ++b) {
        cumulative += noise_hist_[static_cast<std::size_t>(b)];
        if (cumulative >= target) break;
    }
    double var = centre(b) * dof / chiSquareQuantile(kZ05, dof);
    for (int iteration = 0; iteration < 3 && var > 0.0; ++iteration) {
        const double limit = var * chiSquareQuantile(kZ9999, dof) / dof;
        double n = 0.0, sum = 0.0;
        for (int k = 0; k < kHistBins && centre(k) <= limit; ++k) {
            n += noise_hist_[static_cast<std::size_t>(k)];
            sum += noise_hist_[static_cast<std::size_t>(k)] * centre(k);
        }
        if (n > 0.0) var = sum / n;
    }
    noise_var_ = var;
}

void ProcedureTracker::accumulate(Pending& p) {
    p.in_run = true;
    for (int i = 0; i < kMaxSensors; ++i) {
        if (!p.sample.measured(i)) continue;
        sum_[static_cast<std::size_t>(i)] += p.sample.b_nT[static_cast<std::size_t>(i)];
        ++n_[static_cast<std::size_t>(i)];
    }
    if (p.sample.hasAttitude()) {  // q and -q are one attitude: sum them on one side
        Eigen::Vector4d q(p.sample.q[0], p.sample.q[1], p.sample.q[2], p.sample.q[3]);
        if (q.dot(q_sum_) < 0.0) q = -q;
        q_sum_ += q;
        ++q_n_;
    }
    run_t1_ = p.sample.t_s;
    ++run_samples_;
}

void ProcedureTracker::closeRun() {
    if (in_run_) {
        StaticSegment s = makeSegment();
        classify(s, done_);
        done_.push_back(s);
    }
    in_run_ = false;
    run_samples_ = 0;
}

void ProcedureTracker::flushWindow() {
    for (const Pending& p : window_)
        if (!p.in_run) sweep(p);
    window_.clear();
}

void ProcedureTracker::sweep(const Pending& p) {
    SweptSample w;
    w.index = p.index;
    w.t_s = p.sample.t_s;
    w.b_nT = p.sample.b_nT;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    bool measured[kMaxSensors] = {};
    for (int i = 0; i < kMaxSensors; ++i) {
        measured[i] = p.sample.measured(i);
        if (measured[i]) sum += p.sample.b_nT[static_cast<std::size_t>(i)];
    }
    if (!(sum.norm() > 0.0) || !std::isfinite(sum.norm())) return;
    w.pass = passOf(measured);
    w.direction = sum.normalized();
    const double chord = sweptChord(options_);
    // The axis first, from the plane of the turn: the last two directions a chord apart.
    if (!turn_.empty() && turn_.back().first != w.pass) turn_.clear();
    const Eigen::Vector3d* d1 = nullptr;
    const Eigen::Vector3d* d0 = nullptr;
    for (auto it = turn_.rbegin(); it != turn_.rend(); ++it) {
        const Eigen::Vector3d& d = it->second;
        if (!d1) {
            if ((d - w.direction).norm() >= chord) d1 = &d;
        } else if ((d - *d1).norm() >= chord) {
            d0 = &d;
            break;
        }
    }
    if (d0) w.axis = turnAxis(*d0, *d1, w.direction);
    // Where the turn changes axis, d0 and d1 lie on the old circle: the plane is a mix. The
    // last chord itself must keep the axis' component (a turn about k leaves it unchanged);
    // if it does not, the last chord's own reading is the better one.
    if (w.axis >= 0) {
        const Eigen::Vector3d last = w.direction - *d1;
        if (std::abs(last(w.axis)) > 0.25 * last.norm()) w.axis = axisBetween(*d1, w.direction);
    }
    if (w.axis < 0) {  // the turn's start (or a straight line): the last new one's way
        for (auto it = swept_.rbegin(); it != swept_.rend(); ++it)
            if (it->pass == w.pass) {
                w.axis = axisBetween(it->direction, w.direction);
                break;
            }
    }
    turn_.emplace_back(w.pass, w.direction);
    if (turn_.size() > 64) turn_.pop_front();

    const Eigen::Vector3d cell = (w.direction / chord).array().floor();
    const auto cx = static_cast<std::int64_t>(cell.x());
    const auto cy = static_cast<std::int64_t>(cell.y());
    const auto cz = static_cast<std::int64_t>(cell.z());
    // Two directions closer than the chord sit in the same or a neighbouring cell.
    auto seen = [&](const std::unordered_multimap<std::int64_t, std::uint32_t>& hash) {
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    const auto range = hash.equal_range(cellKey(cx + dx, cy + dy, cz + dz));
                    for (auto it = range.first; it != range.second; ++it) {
                        const SweptSample& o = swept_[it->second];
                        if (o.pass == w.pass && (o.direction - w.direction).norm() < chord)
                            return true;
                    }
                }
        return false;
    };
    // The very first orientation has no turn before it: it belongs to the turn it starts
    // (attributed before this one is judged, so the two are not both new for the axis).
    if (w.axis >= 0 && !swept_.empty() && swept_[0].axis < 0 && swept_[0].pass == w.pass) {
        swept_[0].axis = w.axis;
        const Eigen::Vector3d c0 = (swept_[0].direction / chord).array().floor();
        axis_hash_[static_cast<std::size_t>(w.axis)].emplace(
            cellKey(static_cast<std::int64_t>(c0.x()), static_cast<std::int64_t>(c0.y()),
                    static_cast<std::int64_t>(c0.z())),
            0u);
    }
    w.new_orientation = !seen(swept_hash_);
    const bool new_for_axis = w.axis >= 0 && !seen(axis_hash_[static_cast<std::size_t>(w.axis)]);
    if (!w.new_orientation && !new_for_axis) return;
    const auto index = static_cast<std::uint32_t>(swept_.size());
    if (w.new_orientation) swept_hash_.emplace(cellKey(cx, cy, cz), index);
    if (new_for_axis)
        axis_hash_[static_cast<std::size_t>(w.axis)].emplace(cellKey(cx, cy, cz), index);
    swept_.push_back(w);
}

StaticSegment ProcedureTracker::makeSegment() const {
    StaticSegment s;
    s.begin = run_begin_;
    s.end = run_begin_ + run_samples_;
    s.t_begin_s = run_t0_;
    s.t_end_s = run_t1_;
    Eigen::Vector3d sum_dir = Eigen::Vector3d::Zero();
    bool measured[kMaxSensors] = {};
    for (int i = 0; i < kMaxSensors; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (n_[k] == 0) {
            s.mean_nT[k].setConstant(kNotMeasured);
            continue;
        }
        measured[i] = true;
        s.mean_nT[k] = sum_[k] / static_cast<double>(n_[k]);
        sum_dir += s.mean_nT[k];
    }
    s.pass = passOf(measured);
    if (sum_dir.norm() > 0.0) s.direction = sum_dir.normalized();
    if (q_n_ == run_samples_ && q_n_ > 0 && q_sum_.norm() > 0.0) {
        const Eigen::Vector4d q = q_sum_.normalized();
        s.has_attitude = true;
        s.attitude = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
    }
    return s;
}

void ProcedureTracker::classify(StaticSegment& s, const std::vector<StaticSegment>& before) const {
    const double same = std::cos(options_.same_orientation_deg * kDeg);
    const StaticSegment* previous = nullptr;
    for (const StaticSegment& b : before) {
        if (b.pass != s.pass || !b.new_orientation) continue;
        if (b.direction.dot(s.direction) >= same) s.new_orientation = false;
        previous = &b;
    }
    if (!s.new_orientation || !previous) return;
    s.axis = axisBetween(previous->direction, s.direction);
}

std::vector<StaticSegment> ProcedureTracker::segments() const {
    std::vector<StaticSegment> out = done_;
    if (in_run_) {
        StaticSegment s = makeSegment();
        classify(s, done_);
        out.push_back(s);
    }
    return out;
}

std::vector<SweptSample> ProcedureTracker::swept() const {
    const std::vector<StaticSegment> held = segments();
    const double same = std::cos(options_.same_orientation_deg * kDeg);
    std::vector<SweptSample> out;
    out.reserve(swept_.size());
    for (const SweptSample& w : swept_) {
        bool near_hold = false;
        for (const StaticSegment& h : held)
            if (h.new_orientation && h.pass == w.pass && h.direction.dot(w.direction) >= same) {
                near_hold = true;
                break;
            }
        if (!near_hold) out.push_back(w);
    }
    return out;
}

}  // namespace tensorcal
