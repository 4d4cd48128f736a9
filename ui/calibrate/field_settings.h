// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scalar and full models' total field F in the solver settings: from the data (the log's
// f_ref, else the fitted ellipsoid), a given F, or IGRF-14 at a place and date (the CLI's
// --field and --igrf). A group of its own inside the settings form.
#include <QGroupBox>

#include "tensorcal/calibration.h"

class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QSettings;

namespace tensorcal::ui {

class FieldSettingsBox : public QGroupBox {
    Q_OBJECT
  public:
    enum Source { FromData = 0, Given = 1, Igrf = 2 };

    explicit FieldSettingsBox(QWidget* parent = nullptr);

    // Sets o's field_nT or field_igrf (or neither: from the data).
    void apply(CalibrationOptions* o) const;
    void setOptions(const CalibrationOptions& o);

    void load(QSettings& settings);  // "solver/field_source", "solver/field_nT", "solver/igrf_*"
    void save(QSettings& settings) const;

    QComboBox* source() const { return source_; }
    QDoubleSpinBox* field() const { return field_; }
    QDoubleSpinBox* latitude() const { return lat_; }
    QDoubleSpinBox* longitude() const { return lon_; }
    QDoubleSpinBox* altitude() const { return alt_; }
    QDateEdit* date() const { return date_; }

  signals:
    void changed();

  private:
    void updateEnabled();

    QComboBox* source_ = nullptr;
    QDoubleSpinBox* field_ = nullptr;
    QDoubleSpinBox* lat_ = nullptr;
    QDoubleSpinBox* lon_ = nullptr;
    QDoubleSpinBox* alt_ = nullptr;
    QDateEdit* date_ = nullptr;
};

}  // namespace tensorcal::ui
