// SPDX-License-Identifier: GPL-3.0-or-later
#include "text/retranslate.h"

#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>
#include <QWidget>
#include <memory>

namespace tensorcal::ui {
namespace {

class LanguageFilter : public QObject {
  public:
    LanguageFilter(QWidget* widget, std::function<void()> run)
        : QObject(widget), run_(std::move(run)) {}
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::LanguageChange && watched == parent()) run_();
        return false;
    }

  private:
    std::function<void()> run_;
};

struct Installed {
    std::unique_ptr<QTranslator> ours, qt;
    QString code;
};

Installed& installed() {
    static Installed i;
    return i;
}

}  // namespace

void onLanguageChange(QWidget* widget, std::function<void()> retranslate) {
    retranslate();
    widget->installEventFilter(new LanguageFilter(widget, std::move(retranslate)));
}

QString savedLanguage() {
    return QSettings().value("ui/language", QLocale::system().name()).toString();
}

QString currentLanguage() {
    const QString code = installed().code.isEmpty() ? savedLanguage() : installed().code;
    return code.startsWith(QLatin1String("zh")) ? QStringLiteral("zh_CN") : QStringLiteral("en");
}

bool setLanguage(const QString& code, bool remember) {
    auto ours = std::make_unique<QTranslator>();
    if (!ours->load(QStringLiteral(":/i18n/tensorcal_%1.qm").arg(code))) return false;
    // Qt's own words (the buttons of standard dialogs), when the system has them.
    auto qt = std::make_unique<QTranslator>();
    if (!qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"),
                  QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        qt.reset();
    Installed& i = installed();
    if (i.ours) QCoreApplication::removeTranslator(i.ours.get());
    if (i.qt) QCoreApplication::removeTranslator(i.qt.get());
    i.ours = std::move(ours);
    i.qt = std::move(qt);
    if (i.qt) QCoreApplication::installTranslator(i.qt.get());
    QCoreApplication::installTranslator(i.ours.get());  // each install sends LanguageChange
    i.code = code;
    if (remember) QSettings().setValue("ui/language", code);
    return true;
}

}  // namespace tensorcal::ui
