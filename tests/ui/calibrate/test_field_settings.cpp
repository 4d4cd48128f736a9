// SPDX-License-Identifier: GPL-3.0-or-later
// The settings' total field: "From the data", "Given" or "IGRF-14 at a place
// and date" reach CalibrationOptions (field_nT, field_igrf), persist through QSettings, and a
// scalar calibration with the IGRF choice records source igrf with F = IGRF-14's |B| there,
// which the results' field line shows with the place.
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "calibrate/calib_settings.h"
#include "calibrate/field_settings.h"
#include "calibrate/field_text.h"
#include "tensorcal/simulation.h"
#include "ui/calib_test_support.h"

using namespace tensorcal;
using namespace tensorcal::ui;

class TestFieldSettings : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { useTestSettings("test_field_settings"); }

    void choicesReachTheOptionsAndPersist() {
        CalibSettingsWidget w;
        auto* source = w.findChild<QComboBox*>("fieldSource");
        auto* field = w.findChild<QDoubleSpinBox*>("fieldNt");
        auto* lat = w.findChild<QDoubleSpinBox*>("igrfLatitude");
        auto* lon = w.findChild<QDoubleSpinBox*>("igrfLongitude");
        auto* alt = w.findChild<QDoubleSpinBox*>("igrfAltitude");
        auto* date = w.findChild<QDateEdit*>("igrfDate");
        QVERIFY(source && field && lat && lon && alt && date);
        // Default: from the data, as core's default options. The default paper model fits no
        // F: the box is off until a scalar or full model is chosen.
        QVERIFY(!w.options().field_nT && !w.options().field_igrf);
        auto* model = w.findChild<QComboBox*>("model");
        QVERIFY(model);
        QCOMPARE(model->currentData().toInt(), int(ModelKind::Paper));
        QVERIFY(!source->isEnabled());
        model->setCurrentIndex(model->findData(int(ModelKind::Scalar)));
        QVERIFY(source->isEnabled());
        QVERIFY(!lat->isEnabled() && !field->isEnabled());
        source->setCurrentIndex(FieldSettingsBox::Given);
        field->setValue(48250.5);
        QVERIFY(field->isEnabled() && !lat->isEnabled());
        QCOMPARE(*w.options().field_nT, 48250.5);
        QVERIFY(!w.options().field_igrf);
        source->setCurrentIndex(FieldSettingsBox::Igrf);
        lat->setValue(47.9);
        lon->setValue(106.9);
        alt->setValue(1300.0);
        date->setDate(QDate(2026, 6, 1));
        QVERIFY(lat->isEnabled() && !field->isEnabled());
        QVERIFY(!w.options().field_nT);
        QVERIFY(w.options().field_igrf.has_value());
        const IgrfQuery q = *w.options().field_igrf;
        QCOMPARE(q.lat_deg, 47.9);
        QCOMPARE(q.lon_deg, 106.9);
        QCOMPARE(q.alt_m, 1300.0);
        QCOMPARE(igrfDateText(q), std::string("2026-06-01"));
        QVERIFY(w.options().isValid(nullptr));
        // The model is never extrapolated: the date editor stops at 2030-01-01.
        date->setDate(QDate(2031, 5, 1));
        QCOMPARE(date->date(), QDate(2030, 1, 1));
        date->setDate(QDate(2026, 6, 1));

        QTemporaryDir dir;
        QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
        w.save(store);
        QCOMPARE(store.value("solver/igrf_date").toString(), QString("2026-06-01"));
        CalibSettingsWidget b;
        b.load(store);
        QVERIFY(b.options().field_igrf.has_value());
        QVERIFY(*b.options().field_igrf == q);
        w.restoreDefaults();
        QVERIFY(!w.options().field_nT && !w.options().field_igrf);
    }

    void igrfCalibrationRecordsThePlace() {
        // A scalar calibration of sensor 1 of the paper's array, F from IGRF-14 at
        // Ulaanbaatar on 2026-06-01 (NOAA: 21568.1, -2104.8, 55327.5 nT; test_igrf).
        CalibSettingsWidget w;
        w.findChild<QComboBox*>("fieldSource")->setCurrentIndex(FieldSettingsBox::Igrf);
        w.findChild<QDoubleSpinBox*>("igrfLatitude")->setValue(47.9);
        w.findChild<QDoubleSpinBox*>("igrfLongitude")->setValue(106.9);
        w.findChild<QDoubleSpinBox*>("igrfAltitude")->setValue(1300.0);
        w.findChild<QDateEdit*>("igrfDate")->setDate(QDate(2026, 6, 1));
        CalibrationOptions o = w.options();
        o.model = ModelKind::Scalar;
        const SimulationResult sim = simulate(paperScenario());
        CalibrationData d;
        d.geometry = sim.log.geometry;
        d.measured_nT = completeReadings(sim.log);
        const CalibrationResult r = calibrate(d, o);
        QVERIFY2(r.field.has_value(), r.status.message.c_str());
        QCOMPARE(r.field->source, FieldSource::Igrf);
        const double noaa = std::sqrt(21568.1 * 21568.1 + 2104.8 * 2104.8 + 55327.5 * 55327.5);
        QVERIFY2(std::abs(r.field->F_nT - noaa) < 0.5, std::to_string(r.field->F_nT).c_str());
        const QString text = fieldUsedText(r);
        QVERIFY2(
            text.contains("IGRF-14 at 47.9 deg, 106.9 deg, 1300 m") && text.contains("2026-06-01"),
            qPrintable(text));
    }
};

QTEST_MAIN(TestFieldSettings)
#include "test_field_settings.moc"
