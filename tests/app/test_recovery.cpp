// The recovery of unsaved edits as a user meets it: the real program killed (SIGKILL) after ten edits
// of the world and of the database, and the next start restoring them. What it restores is what was
// there before the kill, and the database it saves is, file for file, what the same edits saved give.
#include "database/database_controller.h"
#include "editing/document.h"
#include "recovery/recovery.h"
#include "window/main_window.h"

#include "model/io/package_path.h"

#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

namespace {

/// A script of tests/app/recovery.
QString script(const QString &name)
{
    QFile f(GW_TESTS_SOURCE "/app/recovery/" + name);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

/// The files of a folder and their bytes, the provenance times a grasp added now has (to the
/// second) blanked: the reference run and the killed one add theirs at different moments.
QMap<QString, QByteArray> filesOf(const QString &folder)
{
    static const QRegularExpression time("time=\"\\d{4}-\\d\\d-\\d\\dT[^\"]*\"");
    QMap<QString, QByteArray> out;
    QDirIterator it(folder, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile f(path);
        f.open(QIODevice::ReadOnly);
        out[QDir(folder).relativeFilePath(path)] = QString::fromUtf8(f.readAll()).replace(time, "time=\"T\"").toUtf8();
    }
    return out;
}

void copyFolder(const QString &from, const QString &to)
{
    QDir().mkpath(to);
    QDirIterator it(from, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        const QString target = QDir(to).filePath(QDir(from).relativeFilePath(path));
        QDir().mkpath(QFileInfo(target).path());
        QFile::copy(path, target);
    }
}

} // namespace

class TestRecovery : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        // The program's names: its data folder, where the recovery keeps the runs' folders.
        QCoreApplication::setOrganizationName("Graspwright");
        QCoreApplication::setApplicationName("Graspwright");
    }

    void init()
    {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        copyFolder(GW_RESOURCES "/databases/sample", path("edited"));
        copyFolder(GW_RESOURCES "/databases/sample", path("reference"));
        qputenv("XDG_DATA_HOME", path("data").toLocal8Bit()); // this process's windows too
    }

    void theStartOffersWhatARunLeft()
    {
        runUntilKilled("hand.setJoint('knuckle', 0.3); app.database.rename('pen', 'pen <kept>'); recovery.write();"
                       "console.log('KEPT 1'); app.wait(600000);",
            "edited", "KEPT ");
        QSettings settings(path("settings.ini"), QSettings::IniFormat);
        gw::app::Document document(gw::model::PackagePath{});
        gw::app::MainWindow window(&document, &settings, true);
        window.show();
        QString text, shot = qEnvironmentVariable("GW_RECOVERY_SCREENSHOT");
        // The offer is modal: answered from a timer, as a user's click would.
        auto answer = [&](const QString &button) {
            QTimer::singleShot(50, [&, button] {
                auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
                QVERIFY(box);
                QCOMPARE(box->objectName(), QStringLiteral("RecoveryDialog"));
                text = box->text();
                if (!shot.isEmpty())
                    box->grab().save(shot);
                for (QAbstractButton *b : box->buttons())
                    if (b->text() == button)
                        b->click();
            });
        };
        answer("Not Now");
        window.offerRecovery();
        QVERIFY2(text.contains(QRegularExpression("^Graspwright ended without saving the world pen_grasp.gwworld.xml "
                                                  "and 1 edit of the database edited, kept at 20[0-9-]+ [0-9:]+\\.$")),
            qPrintable(text));
        QCOMPARE(int(gw::app::Recovery::abandoned().size()), 1); // kept for the next start
        QVERIFY(!document.isModified());

        shot.clear();
        answer("Restore");
        window.offerRecovery();
        QVERIFY(document.isModified());
        QCOMPARE(document.hand()->state.q[document.jointIndex("knuckle")], 0.3);
        QVERIFY(window.databaseController()->isModified());
        QVERIFY(window.databaseController()->database()->find("pen <kept>"));
        QCOMPARE(int(gw::app::Recovery::abandoned().size()), 0);
        QCOMPARE(window.windowTitle(), QStringLiteral("pen_grasp.gwworld.xml[*] · trident-sample* — Graspwright"));
    }

    void tenEditsSurviveAKillAndComeBackExactly()
    {
        // The reference: the same edits, saved.
        const QString reference = run(script("edits.js") + "db.save(); console.log('STATE ' + state());", "reference");
        const QString expected = line(reference, "STATE ");
        QVERIFY2(!expected.isEmpty(), qPrintable(reference));

        // Killed after the tenth edit, which keeps them: nothing saved.
        const QString killed = runUntilKilled(script("edits.js")
                + "console.log('STATE ' + state()); console.log('KEPT ' + recovery.writes()); app.wait(600000);",
            "edited", "KEPT ");
        QCOMPARE(line(killed, "STATE "), expected);
        QVERIFY(filesOf(path("edited")) != filesOf(path("reference")));

        // The next start finds the session, restores it unsaved, and can undo it back to the files.
        const QString restored = run(script("restore.js"));
        QCOMPARE(line(restored, "SESSIONS "), QStringLiteral("1 5 true"));
        QCOMPARE(line(restored, "DESCRIBED "),
            QStringLiteral("the world pen_grasp.gwworld.xml and 5 edits of the database edited"));
        QCOMPARE(line(restored, "STATE "), expected);
        QCOMPARE(line(restored, "UNSAVED "), QStringLiteral("true true LEFT 0"));
        QCOMPARE(filesOf(path("edited")), filesOf(path("reference")));
        // That run ended normally: it left nothing to recover.
        QCOMPARE(line(run("console.log('LEFT ' + recovery.sessions().length);"), "LEFT "), QStringLiteral("0"));
    }

    void theTimerKeepsEditsShortOfTen()
    {
        // Two edits and a timer of a second; then the kill. Undo after the restore returns to the file.
        const QString killed = runUntilKilled(script("timer_kill.js"), "edited", "KEPT ");
        QCOMPARE(line(killed, "KEPT "), QStringLiteral("1"));
        const QString restored = run(script("timer_restore.js"));
        QCOMPARE(line(restored, "AFTER "), QStringLiteral("0.4 timed"));
        QCOMPARE(line(restored, "UNDONE "), QStringLiteral("0 false false"));
    }

    void aDiscardedSessionIsGoneAndAnEmptyOneIsNoSession()
    {
        runUntilKilled("hand.setJoint('knuckle', 0.2); recovery.write(); console.log('KEPT 1'); app.wait(600000);",
            "edited", "KEPT ");
        runUntilKilled("console.log('KEPT 0'); app.wait(600000);", "edited", "KEPT "); // killed with nothing unsaved
        const QString out = run(script("discard.js"));
        QCOMPARE(line(out, "BEFORE "), QStringLiteral("1 true "));
        QCOMPARE(line(out, "AFTER "), QStringLiteral("0"));
        QCOMPARE(
            line(out, "ERROR "), QStringLiteral("recovery.restore: there is no session 0 to restore (0 left unsaved)"));
        QCOMPARE(
            QDir(m_dir->filePath("data/Graspwright/Graspwright/recovery")).entryList(QDir::Dirs | QDir::NoDotAndDotDot),
            QStringList());
    }

private:
    QString path(const QString &name) const { return m_dir->filePath(name); }

    QStringList arguments(const QString &script, const QString &database)
    {
        const QString file = path("script.js");
        QFile f(file);
        f.open(QIODevice::WriteOnly | QIODevice::Truncate);
        f.write(script.toUtf8());
        f.close();
        QStringList args{ "--offscreen", "--script", file, GW_RESOURCES "/samples/pen_grasp.gwworld.xml" };
        if (!database.isEmpty())
            args << path(database);
        return args;
    }

    void start(QProcess &p, const QStringList &args)
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("XDG_DATA_HOME", path("data")); // the recovery folder of these runs alone
        p.setProcessEnvironment(env);
        p.setProcessChannelMode(QProcess::SeparateChannels);
        p.start(GW_EXECUTABLE, args);
        QVERIFY(p.waitForStarted());
    }

    /// A run to its end; its standard output.
    QString run(const QString &script, const QString &database = QString())
    {
        QProcess p;
        start(p, arguments(script, database));
        [&] { QVERIFY(p.waitForFinished(240000)); }();
        const QString err = QString::fromUtf8(p.readAllStandardError());
        [&] { QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, qPrintable(err)); }();
        return QString::fromUtf8(p.readAllStandardOutput());
    }

    /// A run killed with SIGKILL once its output has a line starting with `marker`.
    QString runUntilKilled(const QString &script, const QString &database, const QString &marker)
    {
        QProcess p;
        start(p, arguments(script, database));
        QString out;
        QElapsedTimer clock;
        clock.start();
        while (line(out, marker).isNull() && clock.elapsed() < 240000 && p.state() == QProcess::Running) {
            p.waitForReadyRead(200);
            out += QString::fromUtf8(p.readAllStandardOutput());
        }
        p.kill(); // SIGKILL: no destructor runs
        p.waitForFinished();
        [&] {
            QVERIFY2(!line(out, marker).isNull(), qPrintable(out + QString::fromUtf8(p.readAllStandardError())));
            QCOMPARE(p.exitStatus(), QProcess::CrashExit);
        }();
        return out;
    }

    /// The rest of the first line of `text` that starts with `prefix`; null when there is none.
    static QString line(const QString &text, const QString &prefix)
    {
        for (const QString &l : text.split('\n'))
            if (l.startsWith(prefix))
                return l.mid(prefix.size());
        return {};
    }

    std::unique_ptr<QTemporaryDir> m_dir;
};

QTEST_MAIN(TestRecovery)
#include "test_recovery.moc"
