// SPDX-License-Identifier: GPL-3.0-or-later
// tensorcal: the desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "acquire/acquisition_panel.h"
#include "session/journal_session.h"
#include "shell/app_resources.h"
#include "shell/guarded_application.h"
#include "shell/main_window.h"
#include "tensorcal/version.h"
#include "text/retranslate.h"

namespace {
struct Options {
    QCommandLineOption demo{"demo",
                            QCoreApplication::translate("main", "Stream a simulated array.")};
    QCommandLineOption lang{
        "lang", QCoreApplication::translate("main", "Interface language (en, zh_CN)."), "code"};
};

void describe(QCommandLineParser& parser, const Options& o) {
    parser.setApplicationDescription(
        QCoreApplication::translate("main", "Calibration of magnetic gradient tensor arrays."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption(o.demo);
    parser.addOption(o.lang);
    parser.addPositionalArgument("log", QCoreApplication::translate("main", "A log file to open."));
}

// --help and --version print and exit before a display is needed (over ssh, in scripts).
bool onlyInformation(int argc, char** argv) {
    for (int k = 1; k < argc; ++k) {
        const QByteArray a(argv[k]);
        if (a == "-h" || a == "--help" || a == "--help-all" || a == "-v" || a == "--version" ||
            a == "-?")
            return true;
    }
    return false;
}
}  // namespace

int main(int argc, char** argv) {
    QApplication::setApplicationName("TensorCal");
    QApplication::setOrganizationName("TensorCal");
    QApplication::setApplicationVersion(QString::fromUtf8(tensorcal::versionString()));
    if (onlyInformation(argc, argv)) {
        QCoreApplication core(argc, argv);
        QCommandLineParser parser;
        Options o;
        describe(parser, o);
        parser.process(core);  // prints and exits
        return 0;
    }
    tensorcal::ui::GuardedApplication app(argc, argv);      // an escaping exception is shown
    QApplication::setWindowIcon(tensorcal::ui::appIcon());  // dialogs too

    QCommandLineParser parser;
    Options options;
    describe(parser, options);
    parser.process(app);
    const QCommandLineOption& demo = options.demo;
    const QCommandLineOption& lang = options.lang;

    // --lang is for this run; View > Language is remembered.
    const QString code = parser.isSet(lang) ? parser.value(lang) : tensorcal::ui::savedLanguage();
    tensorcal::ui::setLanguage(
        code.startsWith("zh") ? QStringLiteral("zh_CN") : QStringLiteral("en"), false);

    tensorcal::ui::MainWindow window;
    tensorcal::ui::GuardedApplication::setJournalPathProvider([&window] {
        const tensorcal::ui::JournalSession* j = window.acquisition()->journal();
        return j && !j->currentPath().isEmpty() ? j->currentPath() : QString();
    });
    window.show();
    const QStringList args = parser.positionalArguments();
    if (!args.isEmpty()) {
        QTimer::singleShot(0, &window, [&] { window.openLog(args.first()); });
    } else if (parser.isSet(demo)) {
        QTimer::singleShot(0, &window, [&] { window.startDemo(); });
    }
    const int rc = QApplication::exec();
    tensorcal::ui::GuardedApplication::setJournalPathProvider({});  // the window goes first
    return rc;
}
