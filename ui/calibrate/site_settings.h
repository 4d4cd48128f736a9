// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The site terms of the solver settings: "Site gradient: estimate" (needs attitudes), where the
// attitudes come from, and the temperature term. A group of its own inside the settings form.
#include <QGroupBox>

#include "tensorcal/site_gradient.h"

class QCheckBox;
class QComboBox;
class QSettings;

namespace tensorcal::ui {

class SiteSettingsBox : public QGroupBox {
    Q_OBJECT
  public:
    explicit SiteSettingsBox(QWidget* parent = nullptr);

    SiteFitOptions options() const;
    void setOptions(const SiteFitOptions& options);
    bool siteFit() const;  // the site gradient or a temperature term asked for

    void load(QSettings& settings);  // "solver/site_gradient", "solver/attitude", ...
    void save(QSettings& settings) const;

    QCheckBox* siteGradient() const { return gradient_; }
    QComboBox* attitude() const { return attitude_; }
    QComboBox* temperature() const { return temperature_; }

  signals:
    void changed();

  private:
    QCheckBox* gradient_ = nullptr;
    QComboBox* attitude_ = nullptr;
    QComboBox* temperature_ = nullptr;
};

}  // namespace tensorcal::ui
