// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The solver settings form: every field of CalibrationOptions an operator may change, with
// defaults that work on a hand-rotated cross and tooltips that say what each does.
#include <QWidget>

#include "tensorcal/calibration.h"
#include "tensorcal/site_gradient.h"

class QComboBox;
class QSpinBox;
class QDoubleSpinBox;
class QCheckBox;
class QSettings;

namespace tensorcal::ui {

class FieldSettingsBox;
class SiteSettingsBox;

class CalibSettingsWidget : public QWidget {
    Q_OBJECT
  public:
    explicit CalibSettingsWidget(QWidget* parent = nullptr);

    // The options the form describes (progress and cancel are left empty).
    CalibrationOptions options() const;
    void setOptions(const CalibrationOptions& options);
    void restoreDefaults();
    // The site terms (site_settings.h): the site gradient, attitudes, temperature term.
    SiteFitOptions siteOptions() const;
    SiteSettingsBox* site() const { return site_; }
    FieldSettingsBox* field() const { return field_; }

    void load(QSettings& settings);  // group "solver/"
    void save(QSettings& settings) const;

  signals:
    void changed();

  private:
    void updateEnabled();
    void retranslateUi();  // on QEvent::LanguageChange

    QComboBox* model_ = nullptr;
    QComboBox* objective_ = nullptr;
    QComboBox* ct_residual_ = nullptr;
    QComboBox* pipeline_ = nullptr;
    QCheckBox* uniform_ = nullptr;
    QSpinBox* population_ = nullptr;
    QSpinBox* iterations_ = nullptr;
    QDoubleSpinBox* p_bound_ = nullptr;
    QDoubleSpinBox* q_bound_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QSpinBox* lm_iterations_ = nullptr;
    QComboBox* loss_ = nullptr;
    QComboBox* balance_ = nullptr;  // --balance none | cells
    QSpinBox* folds_ = nullptr;     // 1 shows "Off" (no validation)
    FieldSettingsBox* field_ = nullptr;
    SiteSettingsBox* site_ = nullptr;
};

}  // namespace tensorcal::ui
