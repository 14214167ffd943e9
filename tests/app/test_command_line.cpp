// Parsing of the command line, as every batch feature and test goes through it.
#include "application.h"

#include <QTest>

using gw::app::parseCommandLine;

class TestCommandLine : public QObject {
    Q_OBJECT

private slots:
    void offscreenOptions()
    {
        QString out, err;
        int code = -1;
        const auto o = parseCommandLine(
            { "--offscreen", "--size", "640x480", "--screenshot", "a.png", "w.gwworld.xml" }, &out, &err, &code);
        QVERIFY2(o, qPrintable(err));
        QVERIFY(o->offscreen);
        QCOMPARE(*o->size, QSize(640, 480));
        QCOMPARE(o->screenshot, QStringLiteral("a.png"));
        QCOMPARE(o->files, QStringList{ "w.gwworld.xml" });
    }

    void unknownOptionIsExitTwoWithUsage()
    {
        QString out, err;
        int code = -1;
        QVERIFY(!parseCommandLine({ "--bogus" }, &out, &err, &code));
        QCOMPARE(code, 2);
        QVERIFY2(err.startsWith("Unknown option 'bogus'.\nUsage: graspwright"), qPrintable(err));
    }

    void badSizeIsExitTwo()
    {
        QString out, err;
        int code = -1;
        QVERIFY(!parseCommandLine({ "--size", "big" }, &out, &err, &code));
        QCOMPARE(code, 2);
        QVERIFY2(err.startsWith("--size expects WIDTHxHEIGHT in pixels, such as 1280x800, not 'big'"), qPrintable(err));
    }

    void versionAndHelpAreExitZero()
    {
        QString out, err;
        int code = -1;
        QVERIFY(!parseCommandLine({ "--version" }, &out, &err, &code));
        QCOMPARE(code, 0);
        QCOMPARE(out, QStringLiteral("graspwright " GW_TEST_VERSION "\n"));
        QVERIFY(!parseCommandLine({ "--help" }, &out, &err, &code));
        QCOMPARE(code, 0);
        QVERIFY(out.contains("--offscreen"));
        QVERIFY(!out.contains("platformpluginpath")); // Qt's own options are accepted but not advertised
    }
};

QTEST_APPLESS_MAIN(TestCommandLine)
#include "test_command_line.moc"
