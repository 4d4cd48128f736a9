// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/param_rows.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <set>

namespace tensorcal::ui {
namespace {
bool sdKnown(const CalibrationResult& r, int s) {
    return s < int(r.correction_sd.sensors.size());
}

// The scalar fit's sensor (every sensor of the scalar model, sensor 1 of the full model):
// P is upper-triangular by construction, and its rotation is not observable from |B|.
bool scalarFitted(const CalibrationResult& r, int s) {
    return r.model == ModelKind::Scalar || (r.model == ModelKind::Full && s == 0);
}
}  // namespace

std::vector<int> estimatedSensors(const CalibrationResult& result) {
    std::set<int> sensors;
    for (const Parameter& p : result.parameters)
        if (p.sensor >= 0) sensors.insert(p.sensor);
    return {sensors.begin(), sensors.end()};
}

QString sensorName(int sensor) {
    if (sensor < 0) return QCoreApplication::translate("ParamRows", "Site");  // the site terms
    return QCoreApplication::translate("ParamRows", "Sensor %1").arg(sensor + 1);
}

QString valueWithSd(double value, double sd, int decimals) {
    const QString v = QString::number(value, 'f', decimals);
    if (std::isnan(sd))
        return v + QString::fromUtf8(" ± ") + QCoreApplication::translate("ParamRows", "n/d");
    return v + QString::fromUtf8(" ± ") + QString::number(sd, 'g', 2);
}

std::vector<ParamRow> correctionRows(const CalibrationResult& result) {
    std::vector<ParamRow> rows;
    for (int s : estimatedSensors(result)) {
        if (s >= int(result.correction.sensors.size())) continue;
        const SensorCorrection& c = result.correction.sensors[std::size_t(s)];
        const bool has_sd = sdKnown(result, s);
        for (int r = 0; r < 3; ++r) {
            ParamRow row{s, QCoreApplication::translate("ParamRows", "P row %1").arg(r + 1), {}};
            for (int k = 0; k < 3; ++k) {
                const double sd =
                    has_sd ? result.correction_sd.sensors[std::size_t(s)].P(r, k) : std::nan("");
                // A structural zero is no estimate: "0.000000 ± 0" would claim one.
                const bool fixed = scalarFitted(result, s) && r > k && c.P(r, k) == 0.0;
                row.cells[std::size_t(k)] =
                    fixed
                        ? QCoreApplication::translate("ParamRows", "0 (fixed: upper-triangular P)")
                        : valueWithSd(c.P(r, k), sd, 6);
            }
            rows.push_back(row);
        }
        ParamRow q{s, QCoreApplication::translate("ParamRows", "Q (nT)"), {}};
        for (int k = 0; k < 3; ++k) {
            const double sd =
                has_sd ? result.correction_sd.sensors[std::size_t(s)].Q_nT(k) : std::nan("");
            q.cells[std::size_t(k)] = valueWithSd(c.Q_nT(k), sd, 3);
        }
        rows.push_back(q);
    }
    return rows;
}

PhysicalErrors physicalSd(const SensorCorrection& c, const SensorCorrection& sd) {
    using Vec12 = Eigen::Matrix<double, 12, 1>;
    auto flat = [](const PhysicalErrors& e) {
        Vec12 v;
        v << e.scale, e.nonorthogonality_deg, e.misalignment_deg, e.offset_nT;
        return v;
    };
    auto entry = [](SensorCorrection& x, int j) -> double& {
        return j < 9 ? x.P(j / 3, j % 3) : x.Q_nT(j - 9);
    };
    Vec12 var = Vec12::Zero();
    for (int j = 0; j < 12; ++j) {
        SensorCorrection s = sd;
        const double sigma = entry(s, j);
        if (std::isnan(sigma)) var.setConstant(std::nan(""));
        if (std::isnan(sigma)) break;
        if (sigma == 0.0) continue;
        // Steps far above rounding, far below the curvature of decompose().
        const double h = j < 9 ? 1e-6 : 1e-3;
        SensorCorrection plus = c, minus = c;
        entry(plus, j) += h;
        entry(minus, j) -= h;
        const Vec12 d = (flat(decompose(plus)) - flat(decompose(minus))) / (2.0 * h);
        var += (d * sigma).cwiseAbs2();
    }
    const Vec12 out = var.cwiseSqrt();
    PhysicalErrors e;
    e.scale = out.segment<3>(0);
    e.nonorthogonality_deg = out.segment<3>(3);
    e.misalignment_deg = out.segment<3>(6);
    e.offset_nT = out.segment<3>(9);
    return e;
}

std::vector<ParamRow> physicalRows(const CalibrationResult& result) {
    std::vector<ParamRow> rows;
    for (int s : estimatedSensors(result)) {
        if (s >= int(result.correction.sensors.size())) continue;
        const SensorCorrection& c = result.correction.sensors[std::size_t(s)];
        const PhysicalErrors e = decompose(c);
        const bool has_sd = sdKnown(result, s);
        const PhysicalErrors sd =
            has_sd ? physicalSd(c, result.correction_sd.sensors[std::size_t(s)]) : PhysicalErrors{};
        auto cells = [has_sd](const Eigen::Vector3d& v, const Eigen::Vector3d& sd, int decimals) {
            std::array<QString, 3> out;
            for (int k = 0; k < 3; ++k)
                out[std::size_t(k)] = has_sd ? valueWithSd(v(k), sd(k), decimals)
                                             : QString::number(v(k), 'f', decimals);
            return out;
        };
        rows.push_back({s, QCoreApplication::translate("ParamRows", "scale factor (x, y, z)"),
                        cells(e.scale, sd.scale, 6)});
        rows.push_back(
            {s, QCoreApplication::translate("ParamRows", "non-orthogonality (xy, xz, yz), deg"),
             cells(e.nonorthogonality_deg, sd.nonorthogonality_deg, 4)});
        const QString hidden = QCoreApplication::translate("ParamRows", "not observable from |B|");
        rows.push_back({s, QCoreApplication::translate("ParamRows", "misalignment (x, y, z), deg"),
                        scalarFitted(result, s)
                            ? std::array<QString, 3>{hidden, hidden, hidden}
                            : cells(e.misalignment_deg, sd.misalignment_deg, 4)});
        rows.push_back({s, QCoreApplication::translate("ParamRows", "offset B0 (x, y, z), nT"),
                        cells(e.offset_nT, sd.offset_nT, 2)});
    }
    return rows;
}

}  // namespace tensorcal::ui
