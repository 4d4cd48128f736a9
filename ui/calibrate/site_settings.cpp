// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate/site_settings.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>

#include "text/retranslate.h"

namespace tensorcal::ui {
namespace {
int indexOf(QComboBox* box, int value) {
    const int i = box->findData(value);
    return i < 0 ? 0 : i;
}
}  // namespace

SiteSettingsBox::SiteSettingsBox(QWidget* parent) : QGroupBox(parent) {
    setObjectName("SiteSettings");
    auto* form = new QFormLayout(this);
    gradient_ = new QCheckBox(this);
    gradient_->setObjectName("siteGradient");
    form->addRow(gradient_);
    attitude_ = new QComboBox(this);
    attitude_->setObjectName("attitude");
    attitude_->addItem(QString(), int(AttitudeSource::Auto));
    attitude_->addItem(QString(), int(AttitudeSource::Columns));
    attitude_->addItem(QString(), int(AttitudeSource::Plan));
    auto* attitude_label = new QLabel(this);
    form->addRow(attitude_label, attitude_);
    temperature_ = new QComboBox(this);
    temperature_->setObjectName("temperatureModel");
    temperature_->addItem(QString(), int(TemperatureModel::None));
    temperature_->addItem(QString(), int(TemperatureModel::Offset));
    temperature_->addItem(QString(), int(TemperatureModel::OffsetScale));
    auto* temperature_label = new QLabel(this);
    form->addRow(temperature_label, temperature_);
    // Every word here, now and again on a language change.
    onLanguageChange(this, [this, attitude_label, temperature_label] {
        setTitle(tr("Site"));
        gradient_->setText(tr("Site gradient: estimate"));
        gradient_->setToolTip(
            tr("Estimates the gradient of the rotation site itself (constant in the lab frame) "
               "with the sensors, so that it no longer biases the offsets of sensors 3 and 4.\n"
               "Needs the array's attitude for every sample: qw,qx,qy,qz columns from a turntable "
               "encoder or an IMU, or the guided plan's nominal attitudes.\nC_T after is then of "
               "the measured tensor minus the modelled site gradient."));
        attitude_->setItemText(0, tr("Automatic (the log's qw,qx,qy,qz columns)"));
        attitude_->setItemText(1, tr("The log's qw,qx,qy,qz columns"));
        attitude_->setItemText(2, tr("The guided turntable plan (each row's step)"));
        attitude_->setToolTip(
            tr("Where the attitude of each sample comes from (site gradient only). The guided "
               "plan's nominal attitudes need a log with the step column."));
        attitude_label->setText(tr("Attitudes"));
        temperature_->setItemText(0, tr("None"));
        temperature_->setItemText(1, tr("Offset drift (nT/°C)"));
        temperature_->setItemText(2, tr("Offset and scale drift"));
        temperature_->setToolTip(
            tr("Linear temperature terms of sensors 3 and 4 about the log's mean temperature "
               "T_ref: Q(T) = Q + K (T - T_ref).\nNeeds a temp_C (or temp1_C..temp4_C) column and "
               "a span of at least 2 °C (a warm-up, or a second rotation at another "
               "temperature)."));
        temperature_label->setText(tr("Temperature term"));
    });

    setOptions(SiteFitOptions{});
    connect(gradient_, &QCheckBox::toggled, this, [this] {
        attitude_->setEnabled(gradient_->isChecked());
        emit changed();
    });
    for (QComboBox* box : {attitude_, temperature_})
        connect(box, &QComboBox::currentIndexChanged, this, &SiteSettingsBox::changed);
}

SiteFitOptions SiteSettingsBox::options() const {
    SiteFitOptions o;
    o.site_gradient = gradient_->isChecked();
    o.attitude = static_cast<AttitudeSource>(attitude_->currentData().toInt());
    o.temperature = static_cast<TemperatureModel>(temperature_->currentData().toInt());
    return o;
}

void SiteSettingsBox::setOptions(const SiteFitOptions& o) {
    gradient_->setChecked(o.site_gradient);
    attitude_->setCurrentIndex(indexOf(attitude_, int(o.attitude)));
    temperature_->setCurrentIndex(indexOf(temperature_, int(o.temperature)));
    attitude_->setEnabled(o.site_gradient);
}

bool SiteSettingsBox::siteFit() const {
    const SiteFitOptions o = options();
    return o.site_gradient || o.temperature != TemperatureModel::None;
}

void SiteSettingsBox::load(QSettings& s) {
    SiteFitOptions o;
    o.site_gradient = s.value("solver/site_gradient", o.site_gradient).toBool();
    AttitudeSource attitude{};
    if (parseAttitudeSource(
            s.value("solver/attitude", toString(o.attitude)).toString().toStdString(), &attitude))
        o.attitude = attitude;
    TemperatureModel model{};
    if (parseTemperatureModel(
            s.value("solver/temperature", toString(o.temperature)).toString().toStdString(),
            &model))
        o.temperature = model;
    setOptions(o);
}

void SiteSettingsBox::save(QSettings& s) const {
    const SiteFitOptions o = options();
    s.setValue("solver/site_gradient", o.site_gradient);
    s.setValue("solver/attitude", toString(o.attitude));
    s.setValue("solver/temperature", toString(o.temperature));
}

}  // namespace tensorcal::ui
