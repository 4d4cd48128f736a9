// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the tests of translated core sentences share: a check that a text is Chinese and the
// zh_CN translation installed for a scope.
#include <QCoreApplication>
#include <QRegularExpression>
#include <QString>
#include <QTranslator>
#include <QtTest>

// Two English words in a row (letters only, so P3[2][0], C_T, nT/m and LM do not count).
inline bool hasEnglishSentence(const QString& text) {
    static const QRegularExpression words(QStringLiteral("[A-Za-z]{3,}[ ,:]+[A-Za-z]{3,}"));
    return words.match(text).hasMatch();
}

inline bool hasChinese(const QString& text) {
    for (QChar c : text)
        if (c.unicode() >= 0x4e00 && c.unicode() <= 0x9fff) return true;
    return false;
}

#define CHECK_CHINESE(text)                                                                    \
    do {                                                                                       \
        const QString t_ = (text);                                                             \
        QVERIFY2(hasChinese(t_) && !hasEnglishSentence(t_), qPrintable("not Chinese: " + t_)); \
    } while (false)

// The zh_CN translation installed for a scope.
struct ZhTranslation {
    QTranslator translator;
    ZhTranslation() {
        if (!translator.load(":/i18n/tensorcal_zh_CN.qm")) qFatal("no zh_CN translation");
        QCoreApplication::installTranslator(&translator);
    }
    ~ZhTranslation() { QCoreApplication::removeTranslator(&translator); }
};
