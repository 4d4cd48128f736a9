// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal: the desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>
#include <cstdio>

#include "shell/app_resources.h"
#include "shell/main_window.h"
#include "tensorcal/version.h"

int main(int argc, char** argv) {
    QApplication::setApplicationName("TensorCal");
    QApplication::setOrganizationName("TensorCal");
    QApplication::setApplicationVersion(QString::fromUtf8(tensorcal::versionString()));
    QApplication app(argc, argv);
    QApplication::setWindowIcon(tensorcal::ui::appIcon());  // dialogs too

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Calibration of magnetic gradient tensor arrays."));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption demo("demo", QApplication::translate("main", "Stream a simulated array."));
    QCommandLineOption lang(
        "lang", QApplication::translate("main", "Interface language (en, zh_CN)."), "code");
    parser.addOption(demo);
    parser.addOption(lang);
    parser.addPositionalArgument("log", QApplication::translate("main", "A log file to open."));
    parser.process(app);

    const QString code =
        parser.isSet(lang) ? parser.value(lang)
                           : QSettings().value("ui/language", QLocale::system().name()).toString();
    QTranslator translator;
    if (translator.load(QString(":/i18n/tensorcal_%1.qm").arg(code)))
        QApplication::installTranslator(&translator);

    tensorcal::ui::MainWindow window;
    window.show();
    const QStringList args = parser.positionalArguments();
    if (!args.isEmpty()) {
        QTimer::singleShot(0, &window, [&] { window.openLog(args.first()); });
    } else if (parser.isSet(demo)) {
        QTimer::singleShot(0, &window, [&] { window.startDemo(); });
    }
    return QApplication::exec();
}
