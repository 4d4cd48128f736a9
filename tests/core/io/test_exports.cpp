// SPDX-License-Identifier: GPL-3.0-or-later
// Exports: Geosoft XYZ of a known linear field parses back to the field and its tensor (closed
// form); the C header's and CSV's numbers read back bit-identical; outcomes that are not a
// success say so.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <utility>

#include "tensorcal/calibration_export.h"
#include "tensorcal/calibration_file.h"
#include "tensorcal/xyz_export.h"

using namespace tensorcal;

namespace {

// A symmetric, traceless gradient (nT/m): what a source-free linear field has.
Eigen::Matrix3d knownGradient() {
    Eigen::Matrix3d G;
    G << 120.5, -33.25, 14.0, -33.25, -80.75, 7.5, 14.0, 7.5, -39.75;
    return G;
}

// B(x) = B0 + G x at every sensor; sensor 2 not measured in row 1.
Dataset linearFieldLog() {
    Dataset log;
    log.geometry = crossGeometry(0.2);
    const Eigen::Matrix3d G = knownGradient();
    for (int r = 0; r < 3; ++r) {
        Sample s;
        s.t_s = 0.1 * r;
        const Eigen::Vector3d B0(47450.1 + r, 27395.4 - r, 4793.6 + 10 * r);
        for (int i = 0; i < 4; ++i)
            s.b_nT[std::size_t(i)] = B0 + G * log.geometry.positions_m[std::size_t(i)];
        if (r == 1) s.b_nT[1].setConstant(kNotMeasured);
        log.samples.push_back(s);
    }
    log.setMeta("site", "lab 2");
    return log;
}

struct Xyz {
    std::vector<std::string> comments, names;
    std::vector<std::vector<std::string>> rows;
};

Xyz parseXyz(const std::string& text) {
    Xyz x;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        if (line[0] == '/') {
            x.comments.push_back(line);
            continue;
        }
        std::istringstream cells(line);
        std::vector<std::string> row;
        for (std::string c; cells >> c;) row.push_back(c);
        x.rows.push_back(row);
    }
    std::istringstream last(x.comments.back().substr(1));
    for (std::string n; last >> n;) x.names.push_back(n);
    return x;
}

double cell(const Xyz& x, std::size_t row, const std::string& name) {
    for (std::size_t k = 0; k < x.names.size(); ++k)
        if (x.names[k] == name) {
            const std::string& c = x.rows[row][k];
            return c == "*" ? std::nan("") : std::strtod(c.c_str(), nullptr);
        }
    ADD_FAILURE() << "no column " << name;
    return 0;
}

CalibrationFile sampleCalibration() {
    CalibrationFile f;
    f.correction = ArrayCorrection::identity(4);
    f.correction_sd = ArrayCorrection::identity(4);
    f.correction.sensors[2].P << 1.0001234567890123, 2.5e-5, -3.1e-4, 1e-17, 0.99987654321, 0.0,
        -7.25e-6, 1.0 / 3.0, 1.00002;
    f.correction.sensors[2].Q_nT << -12.345678901234567, 0.1, 1e20;
    f.correction.sensors[3].Q_nT << 5.0, -0.0, 123456789.0;
    f.correction_sd.sensors[2].P(0, 1) = std::nan("");
    f.samples = 360;
    f.ct_before.rms = 2100;
    f.ct_after.rms = 0.5;
    f.log_sha256 = "ab12";
    f.created_utc = "2026-12-14T03:42:07Z";
    f.software_version = "0.1.0";
    return f;
}

// Every number of the initializer of `declaration` ("double tensorcal_P") in a C header.
std::vector<std::string> cNumbers(const std::string& header, const std::string& name) {
    const std::size_t at = header.find(name + "[");
    if (at == std::string::npos) return {};
    const std::size_t begin = header.find('{', at), end = header.find("};", at);
    if (begin == std::string::npos || end == std::string::npos || end < begin) return {};
    const std::string raw = header.substr(begin, end - begin);
    // Drop comments (an unterminated one runs to the end), then split on everything that
    // cannot be part of a number literal. Copied, not replace()d in place: GCC 12's
    // -Wrestrict misfires on string::replace here.
    std::string body;
    for (std::size_t i = 0; i < raw.size();) {
        if (raw.compare(i, 2, "/*") != 0) {
            body += raw[i++];
            continue;
        }
        body += ' ';
        const std::size_t close = raw.find("*/", i + 2);
        if (close == std::string::npos) break;
        i = close + 2;
    }
    std::vector<std::string> out;
    std::string token;
    for (const char ch : body + " ") {
        if (std::isdigit(static_cast<unsigned char>(ch)) || std::strchr("+-.eEf", ch))
            token += ch;
        else if (!token.empty())
            out.push_back(std::exchange(token, {}));
    }
    return out;
}

}  // namespace

TEST(GeosoftXyz, LinearFieldReadsBackWithItsTensor) {
    const Dataset log = linearFieldLog();
    XyzWriteResult counts;
    const Xyz x = parseXyz(geosoftXyzText(log, {"calibration=cal.json"}, &counts));
    EXPECT_EQ(counts.rows, 3u);
    EXPECT_EQ(counts.tensor_rows, 2u);
    EXPECT_EQ(x.names, geosoftXyzColumns(log.geometry));
    ASSERT_EQ(x.names.size(), 1u + 12u + 9u + 1u);
    EXPECT_EQ(x.names[1], "b1x_nT");
    EXPECT_EQ(x.names[13], "Txx_nT_m");
    EXPECT_EQ(x.names.back(), "CT_nT_m");
    ASSERT_EQ(x.rows.size(), 3u);
    bool provenance = false, site = false;
    for (const std::string& c : x.comments) {
        provenance = provenance || c == "/ calibration=cal.json";
        site = site || c == "/ site=lab 2";
    }
    EXPECT_TRUE(provenance);
    EXPECT_TRUE(site);
    const Eigen::Matrix3d G = knownGradient();
    static const char* kAxis = "xyz";
    for (std::size_t r = 0; r < 3; ++r) {
        ASSERT_EQ(x.rows[r].size(), x.names.size());
        const Sample& s = log.samples[r];
        EXPECT_EQ(cell(x, r, "t_s"), s.t_s);
        for (int i = 0; i < 4; ++i)
            for (int a = 0; a < 3; ++a) {
                const double v = cell(x, r, "b" + std::to_string(i + 1) + kAxis[a] + "_nT");
                if (s.measured(i))
                    EXPECT_EQ(v, s.b_nT[std::size_t(i)](a));  // shortest form: bit-identical
                else
                    EXPECT_TRUE(std::isnan(v));
            }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double t = cell(x, r, std::string("T") + kAxis[i] + kAxis[j] + "_nT_m");
                if (r == 1)
                    EXPECT_TRUE(std::isnan(t)) << "a row without sensor 2 has no tensor";
                else
                    EXPECT_NEAR(t, G(i, j), 1e-8) << i << j;
            }
        const double ct = cell(x, r, "CT_nT_m");
        if (r == 1)
            EXPECT_TRUE(std::isnan(ct));
        else
            EXPECT_NEAR(ct, G.norm(), 1e-8);
    }
}

TEST(GeosoftXyz, SingleSensorHasNoTensorColumns) {
    Dataset log;
    log.geometry = singleGeometry();
    Sample s;
    s.t_s = 2.5;
    s.b_nT[0] = Eigen::Vector3d(1.5, -2.25, 3e4);
    log.samples.push_back(s);
    const Xyz x = parseXyz(geosoftXyzText(log, {}));
    EXPECT_EQ(x.names, (std::vector<std::string>{"t_s", "b1x_nT", "b1y_nT", "b1z_nT"}));
    ASSERT_EQ(x.rows.size(), 1u);
    EXPECT_EQ(x.rows[0], (std::vector<std::string>{"2.5", "1.5", "-2.25", "30000"}));
}

TEST(GeosoftXyz, ProvenanceCannotBreakIntoDataLines) {
    Dataset log = linearFieldLog();
    log.setMeta("note", "two\nlines");
    const Xyz x = parseXyz(geosoftXyzText(log, {"a\nb"}));
    EXPECT_EQ(x.rows.size(), 3u);
}

TEST(CalibrationExport, CHeaderNumbersReadBackBitIdentical) {
    const CalibrationFile f = sampleCalibration();
    const CalibrationExportText h =
        calibrationCHeader(f, {"cal.json", "cd34", "2026-12-16T00:00:00Z"});
    ASSERT_TRUE(h.status.ok()) << h.status.message;
    EXPECT_NE(h.text.find("#define TENSORCAL_SENSOR_COUNT 4"), std::string::npos);
    EXPECT_NE(h.text.find("static const int tensorcal_identifiable = 1;"), std::string::npos);
    EXPECT_NE(h.text.find("Sensor 1: identity."), std::string::npos);
    EXPECT_EQ(h.text.find("Sensor 3: identity."), std::string::npos);
    EXPECT_NE(h.text.find("SHA-256 ab12"), std::string::npos);
    EXPECT_NE(h.text.find("SHA-256 cd34"), std::string::npos);
    const std::vector<std::string> P = cNumbers(h.text, "double tensorcal_P");
    const std::vector<std::string> Q = cNumbers(h.text, "double tensorcal_Q");
    const std::vector<std::string> Pf = cNumbers(h.text, "float tensorcal_P_f");
    ASSERT_EQ(P.size(), 36u);
    ASSERT_EQ(Q.size(), 12u);
    ASSERT_EQ(Pf.size(), 36u);
    for (std::size_t i = 0; i < 4; ++i)
        for (int r = 0; r < 3; ++r) {
            for (int k = 0; k < 3; ++k) {
                const std::size_t at = i * 9 + std::size_t(r * 3 + k);
                const double want = f.correction.sensors[i].P(r, k);
                EXPECT_EQ(std::strtod(P[at].c_str(), nullptr), want) << P[at];
                EXPECT_NE(P[at].find_first_of(".e"), std::string::npos) << "not a double literal";
                EXPECT_EQ(Pf[at].back(), 'f');
                EXPECT_EQ(std::strtof(Pf[at].c_str(), nullptr), static_cast<float>(want));
            }
            EXPECT_EQ(std::strtod(Q[i * 3 + std::size_t(r)].c_str(), nullptr),
                      f.correction.sensors[i].Q_nT(r));
        }
}

TEST(CalibrationExport, FailuresAreNotShownAsSuccess) {
    CalibrationFile f = sampleCalibration();
    EXPECT_EQ(calibrationOutcome(f).rfind("calibrated; C_T RMS 2.1e+03 -> 0.5 nT/m", 0), 0u)
        << calibrationOutcome(f);
    // The file's own outcome decides, whatever its statistics look like.
    f.outcome = CalibrationOutcome::NotConverged;
    EXPECT_EQ(calibrationOutcome(f).rfind("NOT converged", 0), 0u) << calibrationOutcome(f);
    EXPECT_NE(calibrationCHeader(f, {}).text.find("tensorcal_outcome[] = \"not_converged\""),
              std::string::npos);
    EXPECT_NE(calibrationCsv(f).text.find(",not_converged\n"), std::string::npos);
    f.outcome = CalibrationOutcome::MadeWorse;
    EXPECT_EQ(calibrationOutcome(f).rfind("MADE WORSE", 0), 0u);
    // A file older than "outcome" reads as calibrated: its identifiable flag still counts.
    f.outcome = CalibrationOutcome::Calibrated;
    f.identifiable = false;
    EXPECT_EQ(exportedOutcome(f), CalibrationOutcome::NotIdentifiable);
    EXPECT_EQ(calibrationOutcome(f).rfind("NOT identifiable", 0), 0u);
    const CalibrationExportText h = calibrationCHeader(f, {});
    EXPECT_NE(h.text.find("static const int tensorcal_identifiable = 0;"), std::string::npos);
    EXPECT_NE(h.text.find("static const int tensorcal_calibrated = 0;"), std::string::npos);
    // A value no float can hold is refused, not written as inf.
    f.correction.sensors[3].Q_nT(0) = 1e300;
    const CalibrationExportText bad = calibrationCHeader(f, {});
    EXPECT_FALSE(bad.status.ok());
    EXPECT_NE(bad.status.message.find("sensor 4: Q[0]"), std::string::npos) << bad.status.message;
}

TEST(CalibrationExport, CsvOneRowPerSensor) {
    const CalibrationFile f = sampleCalibration();
    const CalibrationExportText csv = calibrationCsv(f);
    ASSERT_TRUE(csv.status.ok());
    std::istringstream in(csv.text);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::size_t start = 0;
        for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos;
             start = comma + 1)
            cells.push_back(line.substr(start, comma - start));
        cells.push_back(line.substr(start));
        rows.push_back(cells);
    }
    ASSERT_EQ(rows.size(), 5u);
    for (const auto& r : rows) EXPECT_EQ(r.size(), rows[0].size());
    EXPECT_EQ(rows[0][0], "sensor");
    EXPECT_EQ(rows[0][1], "P_xx");
    EXPECT_EQ(rows[0][10], "Q_x_nT");
    EXPECT_EQ(rows[0][14], "P_sd_xy");
    EXPECT_EQ(rows[3][0], "3");
    EXPECT_EQ(std::strtod(rows[3][9].c_str(), nullptr), 1.00002);  // P_zz of sensor 3
    EXPECT_EQ(std::strtod(rows[3][10].c_str(), nullptr), -12.345678901234567);
    EXPECT_EQ(rows[3][14], "") << "an undetermined sd is an empty cell";
}
