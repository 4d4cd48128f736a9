// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_pdf.h"

#include <QFontMetricsF>
#include <QPdfWriter>
#include <algorithm>

namespace tensorcal::ui {

ReportLayout::ReportLayout(QPdfWriter* writer, QPainter* painter, QString footer)
    : writer_(writer), p_(painter), footer_(std::move(footer)) {
    const QRectF page(QPointF(0, 0), QSizeF(writer_->width(), writer_->height()));
    body_ = page.adjusted(0, 0, 0, -mm(10));
    y_ = body_.top();
    base_ = QFont("DejaVu Sans");
    base_.setPointSizeF(9.5);
    // No ligatures: "fi" must stay two letters for pdftotext and copy-paste.
    base_.setStyleStrategy(QFont::PreferNoShaping);
    p_->setFont(base_);
}

double ReportLayout::mm(double v) const {
    return v * writer_->resolution() / 25.4;
}

double ReportLayout::textHeight(const QString& text, const QFont& font, double width) const {
    const QFontMetricsF fm(font, writer_);
    return fm.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap, text).height();
}

void ReportLayout::ensure(double height) {
    if (y_ + height > body_.bottom() && y_ > body_.top()) newPage();
}

void ReportLayout::drawFooter() {
    QFont f = base_;
    f.setPointSizeF(7.5);
    p_->setFont(f);
    p_->setPen(QColor(90, 90, 90));
    const QRectF r(body_.left(), body_.bottom() + mm(3), body_.width(), mm(6));
    p_->drawText(r, Qt::AlignLeft | Qt::AlignVCenter, footer_);
    p_->drawText(r, Qt::AlignRight | Qt::AlignVCenter, QString("Page %1").arg(page_));
    p_->setPen(Qt::black);
    p_->setFont(base_);
}

void ReportLayout::newPage() {
    drawFooter();
    writer_->newPage();
    ++page_;
    y_ = body_.top();
}

void ReportLayout::finish() {
    drawFooter();
}

void ReportLayout::space(double v) {
    y_ += mm(v);
}

void ReportLayout::title(const QString& text, const QString& subtitle) {
    QFont f = base_;
    f.setPointSizeF(18);
    f.setBold(true);
    p_->setFont(f);
    const double h = textHeight(text, f, body_.width());
    p_->drawText(QRectF(body_.left(), y_, body_.width(), h), Qt::TextWordWrap, text);
    y_ += h;
    QFont s = base_;
    s.setPointSizeF(10.5);
    p_->setFont(s);
    p_->setPen(QColor(70, 70, 70));
    const double hs = textHeight(subtitle, s, body_.width());
    p_->drawText(QRectF(body_.left(), y_, body_.width(), hs), Qt::TextWordWrap, subtitle);
    p_->setPen(QPen(QColor(30, 90, 200), mm(0.5)));
    y_ += hs + mm(2);
    p_->drawLine(QPointF(body_.left(), y_), QPointF(body_.right(), y_));
    p_->setPen(Qt::black);
    p_->setFont(base_);
    y_ += mm(4);
}

void ReportLayout::heading(const QString& text) {
    QFont f = base_;
    f.setPointSizeF(12.5);
    f.setBold(true);
    const double h = textHeight(text, f, body_.width());
    ensure(h + mm(25));  // never a heading alone at the bottom of a page
    if (y_ > body_.top()) y_ += mm(2.5);
    p_->setFont(f);
    p_->setPen(QColor(20, 50, 120));
    p_->drawText(QRectF(body_.left(), y_, body_.width(), h), Qt::TextWordWrap, text);
    p_->setPen(Qt::black);
    p_->setFont(base_);
    y_ += h + mm(1.5);
}

void ReportLayout::paragraph(const QString& text, bool bold, QColor colour) {
    QFont f = base_;
    f.setBold(bold);
    const double h = textHeight(text, f, body_.width());
    ensure(h);
    p_->setFont(f);
    p_->setPen(colour);
    p_->drawText(QRectF(body_.left(), y_, body_.width(), h), Qt::TextWordWrap, text);
    p_->setPen(Qt::black);
    p_->setFont(base_);
    y_ += h + mm(1.2);
}

void ReportLayout::banner(const QString& title, const QString& text, const QColor& background) {
    QFont bold = base_;
    bold.setBold(true);
    bold.setPointSizeF(11);
    const double w = body_.width() - mm(6);
    const double h1 = textHeight(title, bold, w), h2 = textHeight(text, base_, w);
    const double h = h1 + h2 + mm(5);
    ensure(h);
    p_->fillRect(QRectF(body_.left(), y_, body_.width(), h), background);
    p_->setPen(Qt::white);
    p_->setFont(bold);
    p_->drawText(QRectF(body_.left() + mm(3), y_ + mm(2), w, h1), Qt::TextWordWrap, title);
    p_->setFont(base_);
    p_->drawText(QRectF(body_.left() + mm(3), y_ + mm(2) + h1 + mm(1), w, h2), Qt::TextWordWrap,
                 text);
    p_->setPen(Qt::black);
    y_ += h + mm(3);
}

void ReportLayout::keyValues(const std::vector<std::pair<QString, QString>>& rows) {
    const double key_w = body_.width() * 0.26, val_w = body_.width() - key_w;
    QFont bold = base_;
    bold.setBold(true);
    for (const auto& [key, value] : rows) {
        // A long unbroken value (a SHA-256) is shrunk to one line, so it copies whole.
        QFont vf = base_;
        if (!value.contains(' ')) {
            const double w = QFontMetricsF(vf, writer_).horizontalAdvance(value);
            if (w > val_w) vf.setPointSizeF(std::max(5.5, vf.pointSizeF() * val_w / w * 0.97));
        }
        const double h = std::max(textHeight(key, bold, key_w), textHeight(value, vf, val_w));
        ensure(h);
        p_->setFont(bold);
        p_->drawText(QRectF(body_.left(), y_, key_w, h), Qt::TextWordWrap, key);
        p_->setFont(vf);
        p_->drawText(
            QRectF(body_.left() + key_w, y_ + (h - textHeight(value, vf, val_w)) / 2, val_w, h),
            Qt::TextWordWrap, value);
        p_->setFont(base_);
        y_ += h + mm(0.6);
    }
    y_ += mm(2);
}

void ReportLayout::table(const QStringList& headers, const std::vector<QStringList>& rows,
                         const std::vector<double>& widths) {
    QFont small = base_;
    small.setPointSizeF(8.5);
    QFont bold = small;
    bold.setBold(true);
    const double pad = mm(1.0);
    std::vector<double> w;
    for (double f : widths) w.push_back(f * body_.width());
    auto rowHeight = [&](const QStringList& cells, const QFont& font) {
        double h = 0.0;
        for (int i = 0; i < cells.size() && i < int(w.size()); ++i)
            h = std::max(h, textHeight(cells[i], font, w[std::size_t(i)] - 2 * pad));
        return h + 2 * pad;
    };
    auto drawRow = [&](const QStringList& cells, const QFont& font, bool header, bool shade) {
        const double h = rowHeight(cells, font);
        const QRectF full(body_.left(), y_, body_.width(), h);
        if (header)
            p_->fillRect(full, QColor(225, 232, 245));
        else if (shade)
            p_->fillRect(full, QColor(246, 247, 250));
        p_->setFont(font);
        double x = body_.left();
        for (int i = 0; i < cells.size() && i < int(w.size()); ++i) {
            const int align =
                (i >= 2 ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter | Qt::TextWordWrap;
            p_->drawText(QRectF(x + pad, y_ + pad, w[std::size_t(i)] - 2 * pad, h - 2 * pad), align,
                         cells[i]);
            x += w[std::size_t(i)];
        }
        p_->setPen(QPen(QColor(200, 200, 200), mm(0.15)));
        p_->drawLine(full.bottomLeft(), full.bottomRight());
        p_->setPen(Qt::black);
        y_ += h;
    };
    ensure(rowHeight(headers, bold) * 3);
    drawRow(headers, bold, true, false);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        if (y_ + rowHeight(rows[r], small) > body_.bottom()) {
            newPage();
            drawRow(headers, bold, true, false);
        }
        drawRow(rows[r], small, false, r % 2 == 1);
    }
    p_->setFont(base_);
    y_ += mm(3);
}

void ReportLayout::figure(double aspect,
                          const std::function<void(QPainter&, const QRectF&)>& draw) {
    const double h = body_.width() * aspect;
    ensure(h);
    const QRectF r(body_.left(), y_, body_.width(), h);
    p_->save();
    draw(*p_, r);
    p_->restore();
    p_->setFont(base_);
    y_ += h + mm(3);
}

}  // namespace tensorcal::ui
