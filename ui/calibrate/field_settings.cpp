// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/field_settings.h"

#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <algorithm>

#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, int decimals,
                     double value) {
    auto* s = new QDoubleSpinBox(parent);
    s->setObjectName(name);
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setValue(value);
    return s;
}

}  // namespace

FieldSettingsBox::FieldSettingsBox(QWidget* parent) : QGroupBox(parent) {
    setObjectName("FieldSettings");
    auto* form = new QFormLayout(this);
    source_ = new QComboBox(this);
    source_->setObjectName("fieldSource");
    for (int i = 0; i < 3; ++i) source_->addItem(QString(), i);
    auto* source_label = new QLabel(this);
    form->addRow(source_label, source_);
    field_ = spin(this, "fieldNt", 1.0, 1e9, 1, 50000.0);
    auto* field_label = new QLabel(this);
    form->addRow(field_label, field_);
    lat_ = spin(this, "igrfLatitude", -90.0, 90.0, 6, 0.0);
    lon_ = spin(this, "igrfLongitude", -180.0, 360.0, 6, 0.0);
    alt_ = spin(this, "igrfAltitude", -1e5, 1e6, 1, 0.0);
    date_ = new QDateEdit(QDate::currentDate(), this);
    date_->setObjectName("igrfDate");
    date_->setDisplayFormat("yyyy-MM-dd");
    date_->setDateRange(QDate(1900, 1, 1), QDate(2030, 1, 1));  // IGRF-14, never extrapolated
    auto* lat_label = new QLabel(this);
    auto* lon_label = new QLabel(this);
    auto* alt_label = new QLabel(this);
    auto* date_label = new QLabel(this);
    form->addRow(lat_label, lat_);
    form->addRow(lon_label, lon_);
    form->addRow(alt_label, alt_);
    form->addRow(date_label, date_);
    onLanguageChange(this, [=, this] {
        setTitle(tr("Total field F (scalar and full models)"));
        source_->setItemText(FromData, tr("From the data (f_ref, else the ellipsoid)"));
        source_->setItemText(Given, tr("Given"));
        source_->setItemText(Igrf, tr("IGRF-14 (place, date)"));
        source_->setToolTip(
            tr("The total field |P B + Q| = F the scalar fit aims at.\nFrom the data: the log's "
               "f_ref column, else the fitted ellipsoid's mean radius (no absolute scale).\n"
               "IGRF-14: the main field at the place and date (WGS84); steel and crustal fields "
               "indoors can differ from it by hundreds of nT."));
        source_label->setText(tr("Source"));
        field_label->setText(tr("F (nT)"));
        lat_label->setText(tr("Latitude (°N)"));
        lon_label->setText(tr("Longitude (°E)"));
        alt_label->setText(tr("Height (m, WGS84)"));
        date_label->setText(tr("Date (UTC)"));
    });
    updateEnabled();
    connect(source_, &QComboBox::currentIndexChanged, this, [this] {
        updateEnabled();
        emit changed();
    });
    for (QDoubleSpinBox* s : {field_, lat_, lon_, alt_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &FieldSettingsBox::changed);
    connect(date_, &QDateEdit::dateChanged, this, &FieldSettingsBox::changed);
}

void FieldSettingsBox::updateEnabled() {
    const int source = source_->currentIndex();
    field_->setEnabled(source == Given);
    for (QWidget* w : {static_cast<QWidget*>(lat_), static_cast<QWidget*>(lon_),
                       static_cast<QWidget*>(alt_), static_cast<QWidget*>(date_)})
        w->setEnabled(source == Igrf);
}

void FieldSettingsBox::apply(CalibrationOptions* o) const {
    o->field_nT.reset();
    o->field_igrf.reset();
    if (source_->currentIndex() == Given) o->field_nT = field_->value();
    if (source_->currentIndex() == Igrf) {
        IgrfQuery q;
        q.lat_deg = lat_->value();
        q.lon_deg = lon_->value();
        q.alt_m = alt_->value();
        q.year = date_->date().year();
        q.month = date_->date().month();
        q.day = date_->date().day();
        o->field_igrf = q;
    }
}

void FieldSettingsBox::setOptions(const CalibrationOptions& o) {
    source_->setCurrentIndex(o.field_igrf ? Igrf : o.field_nT ? Given : FromData);
    if (o.field_nT) field_->setValue(*o.field_nT);
    if (const auto& q = o.field_igrf) {
        lat_->setValue(q->lat_deg);
        lon_->setValue(q->lon_deg);
        alt_->setValue(q->alt_m);
        date_->setDate(QDate(q->year, q->month, q->day));
    }
    updateEnabled();
}

void FieldSettingsBox::load(QSettings& s) {
    source_->setCurrentIndex(
        std::clamp(s.value("solver/field_source", int(FromData)).toInt(), 0, 2));
    field_->setValue(s.value("solver/field_nT", field_->value()).toDouble());
    lat_->setValue(s.value("solver/igrf_lat_deg", lat_->value()).toDouble());
    lon_->setValue(s.value("solver/igrf_lon_deg", lon_->value()).toDouble());
    alt_->setValue(s.value("solver/igrf_alt_m", alt_->value()).toDouble());
    const QDate d = QDate::fromString(s.value("solver/igrf_date").toString(), Qt::ISODate);
    if (d.isValid()) date_->setDate(d);
    updateEnabled();
}

void FieldSettingsBox::save(QSettings& s) const {
    s.setValue("solver/field_source", source_->currentIndex());
    s.setValue("solver/field_nT", field_->value());
    s.setValue("solver/igrf_lat_deg", lat_->value());
    s.setValue("solver/igrf_lon_deg", lon_->value());
    s.setValue("solver/igrf_alt_m", alt_->value());
    s.setValue("solver/igrf_date", date_->date().toString(Qt::ISODate));
}

}  // namespace tensorcal::ui
