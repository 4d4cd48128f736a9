// SPDX-License-Identifier: GPL-3.0-or-later
// `tensorcal-cli invariants LOG [--cal CAL.json] [--json]`: C_T, I1, I2 of every sample.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "command.h"
#include "missing_temperature.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/huge_pages.h"
#include "tensorcal/log_io.h"
#include "tensorcal/tensor.h"

namespace tensorcal::cli {
namespace {

struct InvariantsArgs {
    std::string log, cal;
    bool json = false, skip_bad_rows = false;
};

struct Stats {
    double mean = 0, sd = 0, min = 0, max = 0, p50 = 0, p95 = 0;
};

// Doubles as unsigned keys in the same order (finite values; -0 just below +0).
std::uint64_t orderKey(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return bits >> 63 ? ~bits : bits | (std::uint64_t(1) << 63);
}

// The per-sample values of one quantity in pieces (one per range of the log), in file order:
// statistics walk them in that order, so the sums are those of the concatenation.
using Pieces = std::vector<std::span<const double>>;

std::size_t totalSize(const Pieces& v) {
    std::size_t n = 0;
    for (std::span<const double> p : v) n += p.size();
    return n;
}

// Values bucketed by the top bits of their order keys over [lo, hi]: 2^12 buckets at most, so
// the counts (32 KiB) stay in the L1 cache; 2^16 took 2-3x as long over 1M values, and the
// two buckets selectRanks sorts still hold only a few hundred of them.
struct Buckets {
    std::uint64_t base = 0;
    int shift = 0;
    std::vector<std::size_t> count;
    Buckets(double lo, double hi) {
        constexpr int kBits = 12;
        // The extremes' keys; a zero extreme may be either zero.
        base = orderKey(lo == 0.0 ? -0.0 : lo);
        const std::uint64_t span = orderKey(hi == 0.0 ? 0.0 : hi) - base;
        while ((span >> shift) >= (std::uint64_t(1) << kBits)) ++shift;
        count.assign((span >> shift) + 1, 0);
    }
    std::size_t of(double x) const { return (orderKey(x) - base) >> shift; }
};

// The values of ranks ka <= kb (0-based, ascending) from the bucket counts and nth_element on
// the two buckets holding them: a few per cent of the values, not all of them twice. A finite
// non-zero value equals only itself bit for bit, so this is nth_element's answer; a zero
// (nth_element may pick -0 or +0) returns false.
bool selectRanks(const Pieces& v, const Buckets& buckets, std::size_t ka, std::size_t kb, double* a,
                 double* b) {
    const std::vector<std::size_t>& count = buckets.count;
    auto bucketOf = [&](std::size_t k, std::size_t* below) {
        std::size_t seen = 0, bucket = 0;
        while (seen + count[bucket] <= k) seen += count[bucket++];
        *below = seen;
        return bucket;
    };
    std::size_t below_a = 0, below_b = 0;
    const std::size_t ba = bucketOf(ka, &below_a), bb = bucketOf(kb, &below_b);
    std::vector<double> in_a, in_b;
    in_a.reserve(count[ba]);
    if (bb != ba) in_b.reserve(count[bb]);
    for (std::span<const double> p : v)
        for (double x : p) {
            const std::size_t bucket = buckets.of(x);
            if (bucket == ba) in_a.push_back(x);
            if (bucket == bb && bb != ba) in_b.push_back(x);
        }
    std::vector<double>& vb = bb == ba ? in_a : in_b;
    std::nth_element(in_a.begin(), in_a.begin() + std::ptrdiff_t(ka - below_a), in_a.end());
    *a = in_a[ka - below_a];
    std::nth_element(vb.begin(), vb.begin() + std::ptrdiff_t(kb - below_b), vb.end());
    *b = vb[kb - below_b];
    return *a != 0.0 && *b != 0.0;
}

// Sum and extremes in one pass, then the spread and the bucket counts in one more (both need
// only the first pass's results); percentiles by selectRanks, else (a zero) by nth_element on
// a copy, p95 only in the part above p50.
Stats stats(const Pieces& v) {
    Stats s;
    const std::size_t n = totalSize(v);
    if (n == 0) return s;
    double sum = 0;
    bool first = true;
    for (std::span<const double> p : v)
        for (double x : p) {
            if (first) s.min = s.max = x, first = false;
            sum += x;
            s.min = std::min(s.min, x);
            s.max = std::max(s.max, x);
        }
    s.mean = sum / double(n);
    Buckets buckets(s.min, s.max);
    double sq = 0;
    for (std::span<const double> p : v)
        for (double x : p) {
            sq += (x - s.mean) * (x - s.mean);
            ++buckets.count[buckets.of(x)];
        }
    s.sd = n > 1 ? std::sqrt(sq / double(n - 1)) : 0.0;
    auto rank = [&](double q) {
        return static_cast<std::ptrdiff_t>(std::llround(q * double(n - 1)));
    };
    const std::ptrdiff_t k50 = rank(0.5), k95 = rank(0.95);
    if (selectRanks(v, buckets, std::size_t(k50), std::size_t(k95), &s.p50, &s.p95)) return s;
    std::vector<double> w;
    w.reserve(n);
    for (std::span<const double> p : v) w.insert(w.end(), p.begin(), p.end());
    std::nth_element(w.begin(), w.begin() + k50, w.end());
    s.p50 = w[static_cast<std::size_t>(k50)];
    // Everything after k50 is >= p50, and k95 >= k50: the p95 element is in that part.
    std::nth_element(w.begin() + k50, w.begin() + k95, w.end());
    s.p95 = w[static_cast<std::size_t>(k95)];
    return s;
}

// JSON without a DOM: per-sample arrays of a million entries stay fast and small.
void appendNumber(std::string& out, double v) {
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}
void appendStats(std::string& out, const char* name, const Stats& s) {
    out += "\"" + std::string(name) + "\": {";
    const std::pair<const char*, double> fields[] = {{"mean", s.mean}, {"sd", s.sd},
                                                     {"min", s.min},   {"max", s.max},
                                                     {"p50", s.p50},   {"p95", s.p95}};
    for (std::size_t k = 0; k < 6; ++k) {
        out += (k ? ", \"" : "\"") + std::string(fields[k].first) + "\": ";
        appendNumber(out, fields[k].second);
    }
    out += "}";
}
// Written to stdout in blocks of ~1 MiB from one reused buffer: no output-sized string.
void appendArray(std::string& out, const char* name, const Pieces& v) {
    constexpr std::size_t kFlushBytes = std::size_t(1) << 20;
    out += "    \"" + std::string(name) + "\": [";
    bool first = true;
    for (std::span<const double> p : v)
        for (double x : p) {
            if (!first) out += ',';
            first = false;
            appendNumber(out, x);
            if (out.size() >= kFlushBytes) {
                std::fwrite(out.data(), 1, out.size(), stdout);
                out.clear();
            }
        }
    out += "]";
}

// f(0) .. f(n - 1), f(k) for k > 0 each on a thread of its own when one can be had (else
// here), f(0) here: three statistics on two cores end after 1.5 of them, not 2.
template <typename F>
void runEach(std::size_t n, F f) {
    std::vector<std::thread> others;
    for (std::size_t k = 1; k < n; ++k) {
        try {
            others.emplace_back([&f, k] { f(k); });
        } catch (const std::system_error&) {
            f(k);
        }
    }
    f(0);
    for (std::thread& t : others) t.join();
}

// Per-sample values of the complete samples, in order; t only when printed (--json).
struct Values {
    std::vector<double> t, ct, i1, i2;
    // The first sample whose invariants are not finite (its index here), and its time.
    std::ptrdiff_t first_bad = -1;
    double first_bad_t = 0.0;
    MissingTemperature missing;  // rows corrected at temp_ref_C for want of a temperature
    void reserve(std::size_t n, bool with_t) {
        for (std::vector<double>* v : {&t, &ct, &i1, &i2}) {
            if (v == &t && !with_t) continue;
            v->reserve(n);
            hugepages::advise(v->data(), n * sizeof(double));  // before a page is touched
        }
    }
};

// The invariants computed as the rows are read, block by block, on the reader's threads: no
// sample outlives its block (a kept sample would cost ~200 bytes of fresh memory per row).
// Two-pass logs (a pass column) keep their samples instead, to be paired by step afterwards.
class InvariantsSink final : public LogRowSink {
  public:
    InvariantsSink(const CalibrationFile* cal, bool keep_t) : cal_(cal), keep_t_(keep_t) {}

    bool begin(const Dataset& header, std::span<const std::size_t> estimated_rows) override {
        sensors_ = header.geometry.sensorCount();
        geometry_ = header.geometry;
        correction_ = ArrayCorrection::identity(sensors_);
        // A calibration that does not fit the log is reported after the log's own errors.
        usable_ = header.geometry.hasTensor() &&
                  (!cal_ || static_cast<int>(cal_->correction.sensors.size()) == sensors_);
        identity_ = !(cal_ && usable_);
        if (cal_ && usable_) {
            correction_ = cal_->correction;
            if (cal_->temperature && cal_->temperature->identifiable)
                temperature_ = cal_->temperature;
        }
        keep_ = header.has_pass;
        const std::size_t n = estimated_rows.size();
        ranges_.assign(n, {});
        kept_.assign(keep_ ? n : 0, {});
        rows_.assign(n, 0);
        // Each range keeps its own values: the statistics walk them in order, no concatenation.
        for (std::size_t k = 0; usable_ && !keep_ && k < n; ++k)
            ranges_[k].reserve(estimated_rows[k], keep_t_);
        return true;
    }

    // The kept samples of a two-pass log might need their lines, and rows without a
    // temperature are named by theirs.
    bool needsLines() const override { return keep_ || temperature_.has_value(); }

    bool rows(const LogRowBlock& block) override {
        const auto k = static_cast<std::size_t>(block.range);
        rows_[k] += block.samples.size();
        if (keep_)
            kept_[k].insert(kept_[k].end(), block.samples.begin(), block.samples.end());
        else if (usable_)
            compute(block.samples, ranges_[k]);
        return true;
    }

    void compute(std::span<const Sample> samples, Values& out) const {
        for (const Sample& s : samples) {
            bool complete = true;
            for (int i = 0; i < sensors_; ++i) complete = complete && s.measured(i);
            if (!complete) continue;
            if (temperature_) out.missing.add(s, *temperature_, sensors_);
            // Raw readings need no correction: the identity returns every non-zero component
            // bit for bit (a zero may come back with the other sign, so zeros take it).
            bool raw = identity_;
            for (int i = 0; raw && i < sensors_; ++i)
                raw = s.b_nT[i].x() != 0.0 && s.b_nT[i].y() != 0.0 && s.b_nT[i].z() != 0.0;
            const Invariants inv = invariants(gradientTensor(
                geometry_,
                raw ? s.b_nT
                    : applyCorrection(correction_, temperature_ ? &*temperature_ : nullptr, s)));
            if (out.first_bad < 0 &&
                !(std::isfinite(inv.CT_nT_m) && std::isfinite(inv.I1) && std::isfinite(inv.I2))) {
                out.first_bad = static_cast<std::ptrdiff_t>(out.ct.size());
                out.first_bad_t = s.t_s;
            }
            if (keep_t_) out.t.push_back(s.t_s);
            out.ct.push_back(inv.CT_nT_m);
            out.i1.push_back(inv.I1);
            out.i2.push_back(inv.I2);
        }
    }

    std::size_t rows() const {
        std::size_t n = 0;
        for (std::size_t r : rows_) n += r;
        return n;
    }
    bool kept() const { return keep_; }
    const TemperatureTerms* temperature() const { return temperature_ ? &*temperature_ : nullptr; }
    // The kept samples of every range, in file order (two-pass logs).
    std::vector<Sample> takeSamples() {
        std::vector<Sample> all;
        for (std::vector<Sample>& k : kept_) {
            all.insert(all.end(), k.begin(), k.end());
            std::vector<Sample>().swap(k);
        }
        return all;
    }
    // The values of every range, in file order.
    std::vector<Values> takeValues() { return std::move(ranges_); }

  private:
    const CalibrationFile* cal_;
    int sensors_ = 0;
    ArrayGeometry geometry_;
    ArrayCorrection correction_;
    std::optional<TemperatureTerms> temperature_;  // each sensor at its own temperature
    bool keep_t_;
    bool usable_ = false, keep_ = false, identity_ = true;
    std::vector<Values> ranges_;
    std::vector<std::vector<Sample>> kept_;
    std::vector<std::size_t> rows_;
};

int run(const InvariantsArgs& a) {
    // The calibration is read first (the rows need it as they come), its errors reported after
    // the log's, as they always were.
    std::optional<CalibrationFileResult> cal;
    if (!a.cal.empty()) cal = readCalibrationFile(a.cal);
    InvariantsSink sink(cal && cal->status.ok() ? &cal->file : nullptr, a.json);
    LogReadOptions options;
    options.skip_bad_rows = a.skip_bad_rows;
    LogReadResult r = readLogRows(a.log, options, sink);
    if (!r.status.ok()) {
        std::cerr << "invariants: " << r.status.message << "\n";
        return kBadInput;
    }
    if (r.skipped_rows)
        std::cerr << "invariants: skipped " << r.skipped_rows
                  << " bad rows (first: " << r.first_skipped << ")\n";
    Dataset& raw = r.log;  // the header: the rows went to the sink
    if (!raw.geometry.hasTensor()) {
        std::cerr << "invariants: " << a.log << ": layout " << toString(raw.geometry.layout)
                  << " has no gradient tensor (needs layout=cross)\n";
        return kBadInput;
    }
    if (cal) {
        if (!cal->status.ok()) {
            std::cerr << "invariants: " << cal->status.message << "\n";
            return kBadInput;
        }
        if (static_cast<int>(cal->file.correction.sensors.size()) != raw.geometry.sensorCount()) {
            std::cerr << "invariants: " << a.cal << " holds " << cal->file.correction.sensors.size()
                      << " sensors, the log " << raw.geometry.sensorCount() << "\n";
            return kBadInput;
        }
    }
    const std::size_t rows = sink.rows();
    // Two-pass logs are paired by step first; otherwise only complete rows count.
    bool two_pass = false;
    int unpaired = 0;
    std::vector<Values> ranges(1);
    if (sink.kept()) {
        raw.samples = sink.takeSamples();
        for (const Sample& s : raw.samples)
            if (s.pass) {
                two_pass = true;
                break;
            }
        const Dataset paired = two_pass ? pairTwoPass(raw, &unpaired) : Dataset{};
        const Dataset& log = two_pass ? paired : raw;
        sink.compute(log.samples, ranges[0]);
    } else {
        ranges = sink.takeValues();
    }
    Pieces t, ct, i1, i2;
    for (const Values& v : ranges) {
        t.emplace_back(v.t);
        ct.emplace_back(v.ct);
        i1.emplace_back(v.i1);
        i2.emplace_back(v.i2);
    }
    if (const TemperatureTerms* terms = sink.temperature()) {
        MissingTemperature missing;
        for (const Values& v : ranges) missing.merge(v.missing);
        missing.warn("invariants", a.log, *terms);
    }
    const std::size_t samples = totalSize(ct);
    if (samples == 0) {
        std::cerr << "invariants: " << a.log << ": no sample has every sensor measured"
                  << (two_pass ? " (no step appears in both passes)" : "") << "\n";
        return kBadInput;
    }
    // Never print inf or NaN as a statistic: say where the invariants overflowed instead.
    std::size_t before = 0;
    for (const Values& v : ranges) {
        if (v.first_bad >= 0) {
            std::cerr << "invariants: " << a.log << ": the invariants of sample "
                      << before + static_cast<std::size_t>(v.first_bad) + 1
                      << " (t = " << v.first_bad_t << " s) are not finite"
                      << (a.cal.empty() ? "" : " with " + a.cal) << "\n";
            return kBadInput;
        }
        before += v.ct.size();
    }
    // The statistics leave the values in order (JSON prints them per sample afterwards).
    Stats sct, si1, si2;
    runEach(3, [&](std::size_t k) {
        if (k == 0) sct = stats(ct);
        if (k == 1) si1 = stats(i1);
        if (k == 2) si2 = stats(i2);
    });
    if (a.json) {
        std::string out = "{\n  \"log\": " + jsonString(a.log) +
                          ",\n  \"calibration\": " + (a.cal.empty() ? "null" : jsonString(a.cal)) +
                          ",\n  \"rows\": " + std::to_string(rows) +
                          ",\n  \"samples\": " + std::to_string(samples) +
                          ",\n  \"two_pass\": " + (two_pass ? "true" : "false") +
                          ",\n  \"unpaired_steps\": " + std::to_string(unpaired) +
                          ",\n  \"skipped_rows\": " + std::to_string(r.skipped_rows) +
                          ",\n  \"stats\": {\n    ";
        appendStats(out, "CT_nT_m", sct);
        out += ",\n    ";
        appendStats(out, "I1", si1);
        out += ",\n    ";
        appendStats(out, "I2", si2);
        out += "\n  },\n  \"per_sample\": {\n";
        out.reserve(std::size_t(1) << 21);
        appendArray(out, "t_s", t);
        out += ",\n";
        appendArray(out, "CT_nT_m", ct);
        out += ",\n";
        appendArray(out, "I1", i1);
        out += ",\n";
        appendArray(out, "I2", i2);
        out += "\n  }\n}\n";
        std::fwrite(out.data(), 1, out.size(), stdout);
        return kOk;
    }
    std::printf("log: %s, %zu %s, %zu complete %s%s\n", a.log.c_str(), rows,
                rows == 1 ? "row" : "rows", samples, samples == 1 ? "sample" : "samples",
                two_pass ? " (two-pass, paired by step)" : "");
    std::printf("calibration: %s\n", a.cal.empty() ? "none (raw readings)" : a.cal.c_str());
    std::printf("%-14s %12s %12s %12s %12s %12s %12s\n", "", "mean", "sd", "min", "max", "p50",
                "p95");
    auto row = [](const char* name, const Stats& s) {
        std::printf("%-14s %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g\n", name, s.mean, s.sd, s.min,
                    s.max, s.p50, s.p95);
    };
    row("C_T (nT/m)", sct);
    row("I1 (nT/m)^2", si1);
    row("I2 (nT/m)^3", si2);
    return kOk;
}

const CommandRegistration kInvariants(50, [](CLI::App& root, int& exit_code) {
    auto args = std::make_shared<InvariantsArgs>();
    CLI::App* cmd = root.add_subcommand(
        "invariants", "Tensor invariants C_T, I1, I2 of a log, raw or with a calibration.");
    cmd->footer(
        "In a uniform field every invariant is 0 at every attitude; a calibrated array brings\n"
        "C_T down towards the noise floor. Two-pass logs are paired by step.\n"
        "Examples:\n"
        "  tensorcal-cli invariants run.csv\n"
        "  tensorcal-cli invariants run.csv --cal cal.json\n"
        "  tensorcal-cli invariants run.csv --cal cal.json --json > invariants.json");
    cmd->add_option("LOG", args->log, "log (tensorcal log v1)")->required();
    cmd->add_option("--cal", args->cal, "calibration file to apply first");
    cmd->add_flag("--json", args->json, "JSON with statistics and per-sample values");
    cmd->add_flag("--skip-bad-rows", args->skip_bad_rows, "skip unparsable rows and count them");
    cmd->callback([args, &exit_code] { exit_code = run(*args); });
});

}  // namespace
}  // namespace tensorcal::cli
