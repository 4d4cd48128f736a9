// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A small flowing layout over QPainter for the PDF report: headings, paragraphs, key-value
// blocks and tables drawn as text (so pdftotext finds every number), with page breaks.
#include <QFont>
#include <QPainter>
#include <QRectF>
#include <QStringList>
#include <functional>
#include <vector>

class QPdfWriter;

namespace tensorcal::ui {

class ReportLayout {
  public:
    ReportLayout(QPdfWriter* writer, QPainter* painter, QString footer);

    void title(const QString& text, const QString& subtitle);
    void heading(const QString& text);
    void paragraph(const QString& text, bool bold = false, QColor colour = Qt::black);
    void banner(const QString& title, const QString& text, const QColor& background);
    void keyValues(const std::vector<std::pair<QString, QString>>& rows);
    // Column widths as fractions of the text width; header row repeated after a page break.
    void table(const QStringList& headers, const std::vector<QStringList>& rows,
               const std::vector<double>& widths);
    // A figure of the given height (fraction of text width) drawn by `draw` into its rect.
    void figure(double aspect, const std::function<void(QPainter&, const QRectF&)>& draw);
    void space(double mm);
    void newPage();
    void finish();
    int pages() const { return page_; }

  private:
    double mm(double v) const;
    void ensure(double height);
    double textHeight(const QString& text, const QFont& font, double width) const;
    void drawFooter();

    QPdfWriter* writer_;
    QPainter* p_;
    QString footer_;
    QRectF body_;
    double y_ = 0.0;
    int page_ = 1;
    QFont base_;
};

}  // namespace tensorcal::ui
