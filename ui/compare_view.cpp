#include "compare_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "calib_runner.h"
#include "results_plots.h"
#include "results_text.h"

namespace tensorcal::ui {
namespace {
QColor caseColour(std::size_t i) {
    static const QColor colours[] = {QColor(20, 140, 90), QColor(220, 120, 20), QColor(30, 90, 200),
                                     QColor(120, 60, 170)};
    return colours[i % 4];
}

QString num(double v) {
    return QString::number(v, 'g', 4);
}
}  // namespace

std::vector<CompareCase> defaultCompareCases(const CalibrationOptions& base) {
    std::vector<CompareCase> cases;
    CalibrationOptions linear = base;
    linear.pipeline = Pipeline::Linear;
    linear.objective = Objective::Components;
    cases.push_back({QObject::tr("Linear (components)"), linear});
    CalibrationOptions paper = base;
    paper.pipeline = Pipeline::DALM;
    paper.objective = Objective::I1;
    cases.push_back({QObject::tr("DA-LM, I1 objective (the paper)"), paper});
    CalibrationOptions def = base;
    def.pipeline = Pipeline::Default;
    def.objective.reset();
    cases.push_back({QObject::tr("Default"), def});
    return cases;
}

CompareView::CompareView(QWidget* parent) : QWidget(parent) {
    setObjectName("CompareView");
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    run_ = new QPushButton(tr("Run comparison"), this);
    run_->setObjectName("runComparison");
    run_->setToolTip(
        tr("Calibrate the same data with the linear closed form, the paper's DA-LM "
           "on I1, and the default pipeline, one after another."));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setEnabled(false);
    status_ = new QLabel(tr("Compare what each pipeline buys on the current data."), this);
    status_->setWordWrap(true);
    row->addWidget(run_);
    row->addWidget(cancel_);
    row->addWidget(status_, 1);
    layout->addLayout(row);

    auto* split = new QSplitter(Qt::Vertical, this);
    table_ = new QTableWidget(0, 8, split);
    table_->setObjectName("compareTable");
    table_->setHorizontalHeaderLabels(
        {tr("Case"), tr("Pipeline used"), tr("Objective"), tr("Outcome"),
         tr("C_T max after (nT/m)"), tr("C_T RMS after (nT/m)"), tr("Final cost"), tr("Time (s)")});
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    split->addWidget(table_);
    plot_ = new OverlayPlot(split);
    split->addWidget(plot_);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);

    runner_ = new CalibRunner(this);
    connect(runner_, &CalibRunner::finished, this, &CompareView::onFinished);
    connect(run_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancel_, &QPushButton::clicked, this, &CompareView::cancel);
}

void CompareView::setSources(std::function<CalibrationData()> data,
                             std::function<CalibrationOptions()> options) {
    data_source_ = std::move(data);
    options_source_ = std::move(options);
}

bool CompareView::running() const {
    return runner_->running();
}

bool CompareView::start() {
    if (runner_->running() || !data_source_ || !options_source_) return false;
    data_ = data_source_();
    if (data_.measured_nT.empty()) {
        status_->setText(
            tr("<span style='color:#b3261e'>No complete samples: acquire or open a "
               "log first.</span>"));
        return false;
    }
    cases_ = defaultCompareCases(options_source_());
    results_.clear();
    next_ = 0;
    cancelled_ = false;
    table_->setRowCount(0);
    plot_->clearCurves();
    const ArrayCorrection identity = ArrayCorrection::identity(data_.geometry.sensorCount());
    plot_->addCurve(tr("before"),
                    invariantColumn(invariantSeries(data_.geometry, identity, data_.measured_nT),
                                    InvariantKind::CT),
                    beforeColour());
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    runNext();
    return true;
}

void CompareView::cancel() {
    cancelled_ = true;
    runner_->cancel();
}

void CompareView::runNext() {
    if (next_ >= cases_.size() || cancelled_) {
        run_->setEnabled(true);
        cancel_->setEnabled(false);
        status_->setText(cancelled_ ? tr("Comparison cancelled.")
                                    : tr("Done: %1 pipelines on %2 samples.")
                                          .arg(results_.size())
                                          .arg(data_.measured_nT.size()));
        emit allFinished();
        return;
    }
    status_->setText(
        tr("Running %1 of %2: %3 ...").arg(next_ + 1).arg(cases_.size()).arg(cases_[next_].name));
    runner_->start(data_, cases_[next_].options);
}

void CompareView::onFinished(std::shared_ptr<const CalibrationResult> result) {
    runner_->takeProgress();
    if (result->status.code != StatusCode::Cancelled) {
        addRow(cases_[next_], *result);
        plot_->addCurve(cases_[next_].name, invariantColumn(result->after, InvariantKind::CT),
                        caseColour(next_));
        results_.push_back(result);
    }
    ++next_;
    runNext();
}

void CompareView::addRow(const CompareCase& c, const CalibrationResult& r) {
    const int i = table_->rowCount();
    table_->insertRow(i);
    const bool usable = r.status.code != StatusCode::BadInput;
    const QStringList cells = {c.name,
                               pipelineName(r.pipeline_used),
                               objectiveName(r.objective),
                               outcomeTitle(outcomeOf(r)).section(':', 0, 0),
                               usable ? num(r.ct_after.max) : "-",
                               usable ? num(r.ct_after.rms) : "-",
                               usable ? num(r.final_cost) : "-",
                               QString::number(r.wall_seconds, 'f', 2)};
    for (int k = 0; k < cells.size(); ++k) {
        auto* item = new QTableWidgetItem(cells[k]);
        if (k >= 4) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        if (k == 3) item->setForeground(QColor(outcomeColour(outcomeOf(r))));
        if (!r.status.ok() || !r.warnings.empty()) item->setToolTip(verdictText(r));
        table_->setItem(i, k, item);
    }
}

}  // namespace tensorcal::ui
