// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the calibration-side UI tests share: settings kept apart from a user's, and the text
// a command-line tool (pdftotext, pdfinfo) prints for a file.
#include <QCoreApplication>
#include <QProcess>
#include <QString>
#include <QStringList>

// QSettings under "TensorCalTest", never the real "TensorCal" organisation.
inline void useTestSettings(const QString& application) {
    QCoreApplication::setOrganizationName("TensorCalTest");
    QCoreApplication::setApplicationName(application);
}

// Standard output of program run with args; empty when it does not finish within 30 s.
inline QString toolOutput(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(30000)) return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}
