#include "param_rows.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <set>

namespace tensorcal::ui {
namespace {
bool sdKnown(const CalibrationResult& r, int s) {
    return s < int(r.correction_sd.sensors.size());
}
}  // namespace

std::vector<int> estimatedSensors(const CalibrationResult& result) {
    std::set<int> sensors;
    for (const Parameter& p : result.parameters)
        if (p.sensor >= 0) sensors.insert(p.sensor);
    return {sensors.begin(), sensors.end()};
}

QString sensorName(int sensor) {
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
                row.cells[std::size_t(k)] = valueWithSd(c.P(r, k), sd, 6);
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

std::vector<ParamRow> physicalRows(const CalibrationResult& result) {
    std::vector<ParamRow> rows;
    auto cells = [](const Eigen::Vector3d& v, int decimals) {
        return std::array<QString, 3>{QString::number(v.x(), 'f', decimals),
                                      QString::number(v.y(), 'f', decimals),
                                      QString::number(v.z(), 'f', decimals)};
    };
    for (int s : estimatedSensors(result)) {
        if (s >= int(result.correction.sensors.size())) continue;
        const PhysicalErrors e = decompose(result.correction.sensors[std::size_t(s)]);
        rows.push_back({s, QCoreApplication::translate("ParamRows", "scale factor (x, y, z)"),
                        cells(e.scale, 6)});
        rows.push_back(
            {s, QCoreApplication::translate("ParamRows", "non-orthogonality (xy, xz, yz), deg"),
             cells(e.nonorthogonality_deg, 4)});
        rows.push_back({s, QCoreApplication::translate("ParamRows", "misalignment (x, y, z), deg"),
                        cells(e.misalignment_deg, 4)});
        rows.push_back({s, QCoreApplication::translate("ParamRows", "offset B0 (x, y, z), nT"),
                        cells(e.offset_nT, 2)});
    }
    return rows;
}

}  // namespace tensorcal::ui
