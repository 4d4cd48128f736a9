// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The guided rotation procedure: what to do next, steps recorded, per-axis counts, the
// coverage map and the "enough data" signal, all computed by core (procedure.h) from the
// session store, polled on a timer. One-pass or two-pass rig (1 & 3, then 2 & 4). The
// sentences are the interface language's (guide_text.h), not core's English.
#include <QElapsedTimer>
#include <QStringList>
#include <QWidget>

#include "tensorcal/procedure.h"

class QComboBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTimer;

namespace tensorcal::ui {

class SessionStore;
class CoverageMapView;

// The plan for a one-sensor log: no tensor, so the scalar calibration (|B| = F) is all there
// is, and it needs the field's direction over the whole sphere of the sensor frame, not the
// four-sensor plan's part of it. Tilts about x every 30 deg through a full turn (the field
// sweeps every elevation, z = sin(elevation) in all six rows of the coverage map even at the
// equator), and at each the table in 60 deg steps (the azimuths): 72 steps, as many as the
// four-sensor plan.
ProcedurePlan oneSensorPlan();

class GuidePanel : public QWidget {
    Q_OBJECT
  public:
    explicit GuidePanel(SessionStore* store, QWidget* parent = nullptr);

    void setTwoPass(bool two_pass);
    bool twoPass() const { return plan_.two_pass; }
    void setPlan(const ProcedurePlan& plan);
    // A custom plan from a plan file (docs/formats.md "Plan file"); false, with the reason in the
    // interface language, when the file is not a plan. The guide keeps its plan then.
    bool loadPlan(const QString& path, QString* error = nullptr);
    void useDefaultPlan();
    const ProcedurePlan& plan() const { return plan_; }
    QString planText() const;  // the plan line as shown
    void restart();            // forget what was seen (the store was replaced)
    void poll();               // reads new samples from the store; what the timer calls
    void refresh();  // poll, then assess even if the last assessment was under a second ago

    const GuideState& state() const { return state_; }
    const ProcedureAssessment& assessment() const { return assessment_; }
    const ProcedureTracker& tracker() const { return tracker_; }
    QString instructionText() const;
    QString verdictText() const;
    QStringList stepTexts() const;  // the step list as shown
    // The rotation repeated at another temperature: offered when the first is
    // done and the log has temperatures; the guide then counts the plan's steps afresh.
    void repeatRotation();
    int rotation() const { return rotation_.rotation; }
    QPushButton* repeatButton() const { return repeat_; }
    QString temperatureText() const;  // the span so far against the temperature term's need

  signals:
    void enoughChanged(bool enough);

  private:
    void assess();
    void showInstruction();
    void choosePlanFile();
    void showPlanName();
    void fillSteps();
    void retranslateUi();
    void followSensorCount();
    void nameModes();

    SessionStore* store_;
    ProcedurePlan plan_;
    ProcedureTracker tracker_;
    GuideState state_;
    ProcedureAssessment assessment_;
    std::size_t consumed_ = 0;
    std::uint64_t seen_revision_ = ~std::uint64_t(0);
    std::size_t assessed_segments_ = ~std::size_t(0);
    std::size_t assessed_swept_ = ~std::size_t(0);
    QElapsedTimer assessed_clock_;
    int shown_step_ = -1;
    std::vector<char> shown_done_;
    QComboBox* mode_ = nullptr;
    QLabel* plan_label_ = nullptr;
    QString plan_path_;        // empty: the built-in turntable plan
    bool one_sensor_ = false;  // the store's log has one sensor: the one-sensor plan, one pass
    QLabel* instruction_ = nullptr;
    QLabel* motion_ = nullptr;
    QProgressBar* steps_bar_ = nullptr;
    QLabel* counts_ = nullptr;
    QLabel* coverage_label_ = nullptr;
    CoverageMapView* map_ = nullptr;
    QLabel* verdict_ = nullptr;
    QListWidget* steps_ = nullptr;
    QTimer* timer_ = nullptr;
    GuideRotation rotation_;
    QPushButton* repeat_ = nullptr;
    QLabel* temperature_ = nullptr;
};

}  // namespace tensorcal::ui
