// SPDX-License-Identifier: GPL-3.0-or-later
// The instrument register: add, list, diff against changes worked out by hand from the two
// files' numbers, trend against a least-squares line computed by hand, limits.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "register_fixture.h"
#include "tensorcal/log_io.h"
#include "tensorcal/register.h"

namespace tensorcal {
namespace {

using test::calibrationBytes;
using test::CalSpec;
using test::findParameter;
using test::ScratchDir;

Register openAt(const std::string& path) {
    RegisterOpenResult r = openRegister({path});
    EXPECT_TRUE(r.status.ok()) << r.status.message;
    return std::move(*r.reg);
}

RegisterAddOptions instrument(const std::string& name) {
    RegisterAddOptions o;
    o.fallback.instrument = name;
    return o;
}

TEST(Register, DefaultPathFollowsXdg) {
    const char* old_xdg = std::getenv("XDG_DATA_HOME");
    const std::string keep = old_xdg ? old_xdg : "";
    setenv("XDG_DATA_HOME", "/data/x", 1);
    EXPECT_EQ(defaultRegisterPath(), "/data/x/tensorcal/register.sqlite");
    unsetenv("XDG_DATA_HOME");
    setenv("HOME", "/home/lab", 1);
    EXPECT_EQ(defaultRegisterPath(), "/home/lab/.local/share/tensorcal/register.sqlite");
    if (old_xdg) setenv("XDG_DATA_HOME", keep.c_str(), 1);
}

TEST(Register, AddStoresBytesMetadataAndParameters) {
    ScratchDir dir("reg-add");
    Register reg = openAt(dir.file("sub/folder/r.sqlite"));  // folders created
    CalSpec spec;
    spec.Q3 = {10, -5, 3};
    spec.P3(0, 1) = 0.001;
    spec.session = {{"instrument", "GT-7"},
                    {"operator", "A. Smith"},
                    {"array_serials", "FG-1,FG-2,FG-3,FG-4"},
                    {"acquisition_start_utc", "2026-03-01T08:00:00Z"}};
    const std::string bytes = calibrationBytes(spec);
    RegisterAddOptions o = instrument("ignored: the session names it");
    o.fallback.site = "lab 2";  // the session has none
    const RegisterAddResult a = reg.addBytes(bytes, "/x/cal-a.json", o);
    ASSERT_TRUE(a.status.ok()) << a.status.message;

    const RegisterEntryResult e = reg.entry(a.id);
    ASSERT_TRUE(e.status.ok()) << e.status.message;
    EXPECT_EQ(e.entry.meta.instrument, "GT-7");
    EXPECT_EQ(e.entry.meta.operator_name, "A. Smith");
    EXPECT_EQ(e.entry.meta.serials, "FG-1,FG-2,FG-3,FG-4");
    EXPECT_EQ(e.entry.meta.site, "lab 2");
    EXPECT_EQ(e.entry.meta.acquired_utc, "2026-03-01T08:00:00Z");
    EXPECT_EQ(e.entry.file_name, "cal-a.json");
    EXPECT_EQ(e.entry.file_sha256, sha256(bytes));
    EXPECT_EQ(e.entry.outcome, "calibrated");
    EXPECT_EQ(e.entry.model, "paper");
    EXPECT_EQ(e.entry.sensors, 4);
    std::string stored;
    ASSERT_TRUE(reg.fileBytes(a.id, &stored).ok());
    EXPECT_EQ(stored, bytes);
    // 4 sensors x (9 P + 3 Q + 12 physical).
    EXPECT_EQ(e.entry.parameters.size(), 4u * 24u);
    const RegisterParameter* q = findParameter(e.entry, "Q3[0]");
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(q->value, 10.0);
    EXPECT_EQ(q->sd, 0.1);
    const RegisterParameter* p = findParameter(e.entry, "P3[0][1]");
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->value, 0.001);
    EXPECT_EQ(p->sd, 1e-4);
    EXPECT_EQ(findParameter(e.entry, "offset_nT3[0]")->kind, "physical");

    // The same bytes again: refused, nothing added.
    const RegisterAddResult again = reg.addBytes(bytes, "/x/cal-a.json", o);
    EXPECT_EQ(again.status.code, StatusCode::BadInput);
    EXPECT_NE(again.status.message.find("already in the register"), std::string::npos);
    EXPECT_EQ(reg.entries("", false).entries.size(), 1u);
}

TEST(Register, InstrumentFromOptionsWhenNoSessionElseRefused) {
    ScratchDir dir("reg-noinst");
    Register reg = openAt(dir.file("r.sqlite"));
    const std::string bytes = calibrationBytes({});
    const RegisterAddResult none = reg.addBytes(bytes, "cal.json", {});
    EXPECT_EQ(none.status.code, StatusCode::BadInput);
    EXPECT_NE(none.status.message.find("cal.json names no instrument"), std::string::npos);
    RegisterAddOptions o = instrument("GT-9");
    o.fallback.acquired_utc = "2026-05-05T05:05:05Z";
    const RegisterAddResult a = reg.addBytes(bytes, "cal.json", o);
    ASSERT_TRUE(a.status.ok()) << a.status.message;
    EXPECT_EQ(a.entry.meta.instrument, "GT-9");
    EXPECT_EQ(a.entry.meta.acquired_utc, "2026-05-05T05:05:05Z");
    // Without any time given, the calibration's own creation time.
    CalSpec later;
    later.created_utc = "2026-06-01T00:00:00Z";
    const RegisterAddResult b = reg.addBytes(calibrationBytes(later), "b.json", instrument("GT-9"));
    ASSERT_TRUE(b.status.ok());
    EXPECT_EQ(b.entry.meta.acquired_utc, "2026-06-01T00:00:00Z");
}

TEST(Register, AddRefusesWhatTheCalibrationReaderRefuses) {
    ScratchDir dir("reg-bad");
    Register reg = openAt(dir.file("r.sqlite"));
    const RegisterAddResult r =
        reg.addBytes("{\"format\": \"other\"}", "odd.json", instrument("X"));
    EXPECT_EQ(r.status.code, StatusCode::BadInput);
    EXPECT_NE(r.status.message.find("odd.json"), std::string::npos);
    const RegisterAddResult missing = reg.add(dir.file("missing.json"), instrument("X"));
    EXPECT_FALSE(missing.status.ok());
    EXPECT_TRUE(reg.entries("", false).entries.empty());
}

TEST(Register, ListsByInstrumentInAcquisitionOrder) {
    ScratchDir dir("reg-list");
    Register reg = openAt(dir.file("r.sqlite"));
    const char* times[] = {"2026-03-01T00:00:00Z", "2026-01-01T00:00:00Z", "2026-02-01T00:00:00Z"};
    for (int k = 0; k < 3; ++k) {
        CalSpec s;
        s.Q3 = {double(k), 0, 0};
        s.session = {{"acquisition_start_utc", times[k]}};
        ASSERT_TRUE(reg.addBytes(calibrationBytes(s), "c.json", instrument("A")).status.ok());
    }
    ASSERT_TRUE(reg.addBytes(calibrationBytes({}), "d.json", instrument("B")).status.ok());
    const RegisterEntriesResult a = reg.entries("A", true);
    ASSERT_EQ(a.entries.size(), 3u);
    EXPECT_EQ(a.entries[0].meta.acquired_utc, times[1]);
    EXPECT_EQ(a.entries[1].meta.acquired_utc, times[2]);
    EXPECT_EQ(a.entries[2].meta.acquired_utc, times[0]);
    EXPECT_EQ(findParameter(a.entries[0], "Q3[0]")->value, 1.0);
    EXPECT_EQ(reg.entries("", false).entries.size(), 4u);
    EXPECT_EQ(reg.instruments(), (std::vector<std::string>{"A", "B"}));
}

// A: Q3 = (10, -5, 3), P3[0][1] = 0.001, sds 0.1 nT and 1e-4. B: Q3 = (11, -5, 3.3), P3[0][1] =
// 0.0013, sds 0.2 nT and 1e-4. By hand: Q3[0] changes by 1 nT, z = 1 / sqrt(0.1^2 + 0.2^2) =
// 4.4721; P3[0][1] by 3e-4, z = 3e-4 / (sqrt(2) 1e-4) = 2.1213; Q3[2] by 0.3, z = 1.3416; the
// rest of sensors 3 and 4 by 0 (z 0); the references (sd 0, no change) are left out.
TEST(Register, DiffGivesChangeInSdUnitsLargestFirst) {
    ScratchDir dir("reg-diff");
    Register reg = openAt(dir.file("r.sqlite"));
    CalSpec a, b;
    a.Q3 = {10, -5, 3};
    a.P3(0, 1) = 0.001;
    a.session = {{"acquisition_start_utc", "2026-01-01T00:00:00Z"}};
    b.Q3 = {11, -5, 3.3};
    b.P3(0, 1) = 0.0013;
    b.sd_Q = 0.2;
    b.session = {{"acquisition_start_utc", "2026-02-01T00:00:00Z"}};
    ASSERT_TRUE(reg.addBytes(calibrationBytes(b), "b.json", instrument("I")).status.ok());
    ASSERT_TRUE(reg.addBytes(calibrationBytes(a), "a.json", instrument("I")).status.ok());
    const RegisterDiff d = reg.diff("I");
    ASSERT_TRUE(d.status.ok()) << d.status.message;
    EXPECT_EQ(d.before.file_name, "a.json");  // by acquisition time, not by order of adding
    EXPECT_EQ(d.after.file_name, "b.json");
    ASSERT_EQ(d.changes.size(), 2u * 12u);  // sensors 3 and 4, P and Q
    EXPECT_EQ(d.changes[0].name, "Q3[0]");
    EXPECT_NEAR(d.changes[0].before, 10.0, 1e-12);
    EXPECT_NEAR(d.changes[0].after, 11.0, 1e-12);
    EXPECT_NEAR(d.changes[0].change, 1.0, 1e-12);
    EXPECT_NEAR(d.changes[0].z, 4.472136, 1e-6);
    EXPECT_EQ(d.changes[1].name, "P3[0][1]");
    EXPECT_NEAR(d.changes[1].change, 3e-4, 1e-12);
    EXPECT_NEAR(d.changes[1].z, 2.121320, 1e-5);
    EXPECT_EQ(d.changes[2].name, "Q3[2]");
    EXPECT_NEAR(d.changes[2].z, 1.341641, 1e-5);
    for (std::size_t k = 3; k < d.changes.size(); ++k) {
        EXPECT_EQ(d.changes[k].change, 0.0) << d.changes[k].name;
        EXPECT_EQ(d.changes[k].z, 0.0) << d.changes[k].name;
    }
    EXPECT_TRUE(d.checks.empty());  // no limits set
    // Explicit ids, the other way round: the signs flip.
    const RegisterDiff back = reg.diff("I", d.after.id, d.before.id);
    EXPECT_NEAR(back.changes[0].z, -4.472136, 1e-6);
}

TEST(Register, DiffNeedsTwoCalibrations) {
    ScratchDir dir("reg-diff1");
    Register reg = openAt(dir.file("r.sqlite"));
    ASSERT_TRUE(reg.addBytes(calibrationBytes({}), "a.json", instrument("I")).status.ok());
    const RegisterDiff d = reg.diff("I");
    EXPECT_EQ(d.status.code, StatusCode::BadInput);
    EXPECT_NE(d.status.message.find("1 calibration in the register"), std::string::npos);
    EXPECT_EQ(reg.diff("I", 1, 99).status.code, StatusCode::BadInput);
}

// A file not in the register compared with the last calibration acquired before it: A (Q3[0]
// = 10, sd 0.1) then this file (Q3[0] = 10.5, sd 0.1): z = 0.5 / sqrt(0.02) = 3.5355. A later
// calibration (C) and the file's own bytes are not "previous".
TEST(Register, ChangeSincePreviousForAFileNotAdded) {
    ScratchDir dir("reg-prev");
    Register reg = openAt(dir.file("r.sqlite"));
    CalSpec a, now, later;
    a.Q3 = {10, 0, 0};
    a.session = {{"acquisition_start_utc", "2026-01-01T00:00:00Z"}};
    now.Q3 = {10.5, 0, 0};
    now.session = {{"acquisition_start_utc", "2026-02-01T00:00:00Z"}};
    later.Q3 = {20, 0, 0};
    later.session = {{"acquisition_start_utc", "2026-03-01T00:00:00Z"}};
    ASSERT_TRUE(reg.addBytes(calibrationBytes(a), "a.json", instrument("P")).status.ok());
    ASSERT_TRUE(reg.addBytes(calibrationBytes(later), "c.json", instrument("P")).status.ok());
    const std::string bytes = calibrationBytes(now);
    const RegisterEntryResult e = registerEntryOf(bytes, "now.json", instrument("P"));
    ASSERT_TRUE(e.status.ok()) << e.status.message;
    RegisterDiff d = reg.changeSincePrevious(e.entry);
    ASSERT_TRUE(d.status.ok()) << d.status.message;
    EXPECT_EQ(d.before.file_name, "a.json");
    EXPECT_EQ(d.changes[0].name, "Q3[0]");
    EXPECT_NEAR(d.changes[0].z, 3.535534, 1e-6);
    // Added itself, it is still compared with A, not with itself.
    ASSERT_TRUE(reg.addBytes(bytes, "now.json", instrument("P")).status.ok());
    EXPECT_EQ(reg.changeSincePrevious(e.entry).before.file_name, "a.json");
    const RegisterEntryResult first =
        registerEntryOf(calibrationBytes(a), "a.json", instrument("P"));
    d = reg.changeSincePrevious(first.entry);
    EXPECT_EQ(d.status.code, StatusCode::BadInput);
    EXPECT_NE(d.status.message.find("no earlier calibration of P"), std::string::npos);
}

// Q3[0] = 10, 11.2, 12 at days 0, 10, 20. By hand: slope = sxy / sxx = 20 / 200 = 0.1 / day;
// residuals -1/15, 2/15, -1/15, ss = 6/225, sd = sqrt(ss / (n - 2) / sxx) = 0.0115470.
TEST(Register, TrendFitsALineAgainstTime) {
    ScratchDir dir("reg-trend");
    Register reg = openAt(dir.file("r.sqlite"));
    const double q[] = {10, 11.2, 12};
    const char* t[] = {"2026-01-01T00:00:00Z", "2026-01-11T00:00:00Z", "2026-01-21T00:00:00Z"};
    for (int k = 0; k < 3; ++k) {
        CalSpec s;
        s.Q3 = {q[k], 0, 0};
        s.session = {{"instrument", "T"}, {"acquisition_start_utc", t[k]}};
        ASSERT_TRUE(reg.addBytes(calibrationBytes(s), "c.json", {}).status.ok());
    }
    const RegisterTrend tr = reg.trend("T", "Q3[0]");
    ASSERT_TRUE(tr.status.ok()) << tr.status.message;
    ASSERT_EQ(tr.points.size(), 3u);
    EXPECT_EQ(tr.points[1].value, 11.2);
    EXPECT_EQ(tr.points[1].sd, 0.1);
    EXPECT_NEAR(tr.slope_per_day, 0.1, 1e-12);
    EXPECT_NEAR(tr.slope_sd_per_day, 0.0115470, 1e-7);
    EXPECT_EQ(reg.trend("T", "Q9[0]").status.code, StatusCode::BadInput);
}

// Sensor 3 made from physical errors (SensorErrors, the inverse of decompose()): A has scale x
// 1.0005 (500 ppm) and offset x 2 nT, B scale 1.0007 and offset 2.5 nT.
TEST(Register, LimitsOnValuesAndOnChanges) {
    ScratchDir dir("reg-limits");
    Register reg = openAt(dir.file("r.sqlite"));
    SensorErrors ea, eb;
    ea.scale = {1.0005, 1, 1};
    ea.offset_nT = {2, 0, 0};
    eb.scale = {1.0007, 1, 1};
    eb.offset_nT = {2.5, 0, 0};
    CalSpec a, b;
    a.P3 = ea.correction().P;
    a.Q3 = ea.correction().Q_nT;
    a.session = {{"acquisition_start_utc", "2026-01-01T00:00:00Z"}};
    b.P3 = eb.correction().P;
    b.Q3 = eb.correction().Q_nT;
    b.session = {{"acquisition_start_utc", "2026-02-01T00:00:00Z"}};
    ASSERT_TRUE(reg.addBytes(calibrationBytes(a), "a.json", instrument("L")).status.ok());
    ASSERT_TRUE(reg.addBytes(calibrationBytes(b), "b.json", instrument("L")).status.ok());
    const std::string limits = R"({"format": "tensorcal-limits", "version": 1,
        "absolute": {"scale_ppm": 600, "offset_nT": 2.2},
        "change": {"scale_ppm": 150, "offset_nT": 1, "parameters": {"Q3[1]": 0.01}}})";
    ASSERT_TRUE(reg.setLimits("L", limits, "limits.json").ok());
    const RegisterLimitsResult got = reg.limits("L");
    ASSERT_TRUE(got.status.ok()) << got.status.message;
    EXPECT_EQ(*got.limits.absolute.scale_ppm, 600.0);

    const auto entries = reg.entries("L", true).entries;
    auto find = [](const std::vector<LimitCheck>& checks, const std::string& name) {
        for (const LimitCheck& c : checks)
            if (c.name == name) return c;
        return LimitCheck{"missing", NAN, NAN, false};
    };
    const auto ca = checkLimits(entries[0], got.limits.absolute);
    EXPECT_NEAR(find(ca, "scale_ppm3[0]").value, 500.0, 1e-6);
    EXPECT_TRUE(find(ca, "scale_ppm3[0]").pass);
    EXPECT_NEAR(find(ca, "offset_nT3[0]").value, 2.0, 1e-9);
    EXPECT_TRUE(find(ca, "offset_nT3[0]").pass);
    const auto cb = checkLimits(entries[1], got.limits.absolute);
    EXPECT_NEAR(find(cb, "scale_ppm3[0]").value, 700.0, 1e-6);
    EXPECT_FALSE(find(cb, "scale_ppm3[0]").pass);  // 700 > 600 ppm
    EXPECT_FALSE(find(cb, "offset_nT3[0]").pass);  // 2.5 > 2.2 nT

    const RegisterDiff d = reg.diff("L");
    ASSERT_TRUE(d.status.ok());
    EXPECT_NEAR(find(d.checks, "scale_ppm3[0]").value, 200.0, 1e-6);
    EXPECT_FALSE(find(d.checks, "scale_ppm3[0]").pass);  // 200 > 150 ppm
    EXPECT_NEAR(find(d.checks, "offset_nT3[0]").value, 0.5, 1e-9);
    EXPECT_TRUE(find(d.checks, "offset_nT3[0]").pass);
    EXPECT_TRUE(find(d.checks, "Q3[1]").pass);  // unchanged
    EXPECT_FALSE(d.pass());
}

TEST(Register, LimitsFilesAreChecked) {
    for (const char* bad : {"[1]", "{\"change\": {\"scale\": 3}}", "{\"change\": {\"z\": -1}}",
                            "{}", "{\"format\": \"x\", \"change\": {\"z\": 3}}", "not json"}) {
        const RegisterLimitsResult r = parseRegisterLimits(bad, "lim.json");
        EXPECT_EQ(r.status.code, StatusCode::BadInput) << bad;
        EXPECT_EQ(r.status.message.rfind("lim.json: ", 0), 0u) << r.status.message;
    }
    ScratchDir dir("reg-limits-bad");
    Register reg = openAt(dir.file("r.sqlite"));
    EXPECT_FALSE(reg.setLimits("L", "{}", "lim.json").ok());
    EXPECT_TRUE(reg.limits("L").limits.empty());
}

}  // namespace
}  // namespace tensorcal
