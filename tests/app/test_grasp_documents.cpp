// Grasp files as documents: a grasp file names its hand and object, opens with them ready to edit,
// saves back; one that names no hand says so and opens with the hand given; files dropped onto the
// window open as File > Open would.
#include "sample_window.h"
#include "widget_helpers.h"

#include "model/grasp/grasp_xml.h"
#include "widgets/panels/joint_panel.h"

#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QFile>
#include <QMimeData>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QUrl>

using namespace gw;

class TestGraspDocuments : public QObject {
    Q_OBJECT

private:
    const QString m_sample = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");
    const QString m_hand = QStringLiteral(GW_RESOURCES "/hands/trident/trident.gwhand.xml");
    const QString m_object = QStringLiteral(GW_RESOURCES "/objects/pen/pen.gwobject.xml");
    test::SampleWindow m_app;
    app::Document *m_document = nullptr;
    app::MainWindow *m_window = nullptr;
    QTemporaryDir m_dir;

    double value(const char *joint) const { return m_document->hand()->state.q[m_document->jointIndex(joint)]; }

    static QString read(const QString &path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    }

    /// The sample's grasp saved as a grasp file in the temporary folder, the sample then closed.
    QString sampleGraspFile()
    {
        const QString path = m_dir.filePath("pen.gwgrasp.xml");
        QString error;
        if (!m_document->save(path, &error))
            qWarning() << error;
        m_document->clear();
        return path;
    }

    void drop(const QStringList &files)
    {
        QMimeData data;
        QList<QUrl> urls;
        for (const QString &f : files)
            urls << QUrl::fromLocalFile(f);
        data.setUrls(urls);
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent dropped(QPointF(50, 50), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window, &dropped);
        QApplication::processEvents(); // the files open once the drop has ended
    }

private slots:
    void init()
    {
        QVERIFY(m_dir.isValid());
        QVERIFY(m_app.open(m_sample));
        m_document = m_app.document.get();
        m_window = m_app.window.get();
    }

    void cleanup() { m_app.close(); }

    void aGraspFileNamesItsHandAndObjectRelativeToItself()
    {
        const QString path = sampleGraspFile();
        const QString text = read(path);
        const QString hand = QDir(m_dir.path()).relativeFilePath(m_hand);
        const QString object = QDir(m_dir.path()).relativeFilePath(m_object);
        QVERIFY2(text.contains(QString("version=\"3\"")), qPrintable(text));
        QVERIFY2(text.contains(QString("<hand href=\"%1\"/>\n  <object href=\"%2\"/>\n").arg(hand, object)),
            qPrintable(text));
        const model::GraspFile file = model::loadGraspFile(path.toStdString());
        QCOMPARE(QString::fromStdString(file.hand.string()), QFileInfo(m_hand).canonicalFilePath());
        QCOMPARE(QString::fromStdString(file.object.string()), QFileInfo(m_object).canonicalFilePath());
    }

    void aGraspFileOpensWithItsHandAndObjectAndSavesBack()
    {
        const Eigen::VectorXd q = m_document->hand()->state.q;
        const QString path = sampleGraspFile();
        const QString written = read(path);
        QVERIFY(!m_document->hand());

        QVERIFY(m_window->openFile(path));
        QVERIFY(m_document->isGraspDocument());
        QCOMPARE(m_document->hand()->name, std::string("trident"));
        QCOMPARE(m_document->world().objects.size(), std::size_t(1));
        QVERIFY(m_document->hand()->state.q.isApprox(q, 1e-12));
        QCOMPARE(m_window->jointPanel()->rowCount(), 7);
        QVERIFY(!m_document->isModified());
        QVERIFY(!m_document->undoStack()->canUndo()); // the grasp as opened is where the history starts
        QCOMPARE(m_window->windowTitle(), QStringLiteral("pen.gwgrasp.xml[*] — Graspwright"));

        // Saved unchanged, the file is the same bytes: its name, provenance and records stay.
        QString error;
        QVERIFY2(m_document->save(path, &error), qPrintable(error));
        QCOMPARE(read(path), written);

        // An edit saves back into the grasp file, which opens with it.
        m_document->setJointValue(m_document->jointIndex("finger_1_distal_joint"), 0.9);
        QVERIFY(m_document->isModified());
        QVERIFY2(m_document->save(path, &error), qPrintable(error));
        QVERIFY(!m_document->isModified());
        m_document->clear();
        QVERIFY(m_window->openFile(path));
        QCOMPARE(value("finger_1_distal_joint"), 0.9);
    }

    void aGraspFileThatNamesNoHandSaysSoAndOpensWithTheHandGiven()
    {
        const QString path = m_dir.filePath("bare.gwgrasp.xml");
        model::saveGrasp(m_document->grasp(), path.toStdString());
        QVERIFY(!m_window->openFile(path));
        QCOMPARE(m_document->filePath(), m_sample); // the open document stays
        QCOMPARE(m_window->statusBar()->currentMessage(),
            path
                + " names no hand (a grasp file names it with <hand href>): give the hand, with --hand HAND on the "
                  "command line");

        QVERIFY(m_window->openGraspFile(path, m_hand, m_object));
        QCOMPARE(m_document->hand()->name, std::string("trident"));
        QCOMPARE(m_document->world().objects.size(), std::size_t(1));
        QCOMPARE(value("finger_1_distal_joint"), 1.1944);
        // Without an object the grasp stands on the hand alone, and the status bar says so.
        QVERIFY(m_window->openGraspFile(path, m_hand));
        QVERIFY(m_document->world().objects.empty());
        QCOMPARE(m_window->statusBar()->currentMessage(),
            QStringLiteral("Opened bare.gwgrasp.xml; it names no object, the grasp is shown on the hand alone"));
    }

    void aGraspFileThatDoesNotLoadKeepsTheDocument()
    {
        const QString path = m_dir.filePath("broken.gwgrasp.xml");
        QVERIFY(test::writeFile(path,
            "<?xml version=\"1.0\"?>\n<grasp xmlns=\"http://graspwright.org/xml/1\" version=\"3\">\n"
            "  <hand href=\"missing.urdf\"/>\n</grasp>\n"));
        QVERIFY(!m_window->openFile(path));
        QCOMPARE(m_document->filePath(), m_sample);
        QVERIFY2(m_window->statusBar()->currentMessage().contains("missing.urdf"),
            qPrintable(m_window->statusBar()->currentMessage()));
    }

    void droppedFilesOpenAsFileOpenWould()
    {
        const QString path = sampleGraspFile();
        drop({ path });
        QCOMPARE(m_document->filePath(), path);
        QCOMPARE(m_document->world().objects.size(), std::size_t(1));

        // A hand and an object together: the hand replaces the document, the object joins it.
        drop({ m_object, m_hand });
        QCOMPARE(m_document->hand()->name, std::string("trident"));
        QCOMPARE(m_document->world().objects.size(), std::size_t(1));
        QVERIFY(m_document->filePath().isEmpty());

        // An object alone joins the world as it stands, one undo step.
        drop({ QStringLiteral(GW_RESOURCES "/objects/golf_ball/golf_ball.gwobject.xml") });
        QCOMPARE(m_document->world().objects.size(), std::size_t(2));
        QCOMPARE(m_document->hand()->name, std::string("trident"));
        QCOMPARE(m_document->undoStack()->count(), 1);
        m_document->undoStack()->undo();
        QCOMPARE(m_document->world().objects.size(), std::size_t(1));

        // A URDF without fingers (an object's) dropped alone joins the world too.
        drop({ QStringLiteral(GW_RESOURCES "/objects/scissors/scissors.urdf") });
        QCOMPARE(m_document->world().objects.size(), std::size_t(2));
        QCOMPARE(m_document->hand()->name, std::string("trident"));
        m_document->undoStack()->undo();

        // Anything that is not a local file is not taken.
        QMimeData web;
        web.setUrls({ QUrl("https://example.org/hand.urdf") });
        QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &web, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window, &enter);
        QVERIFY(!enter.isAccepted());
    }
};

QTEST_MAIN(TestGraspDocuments)
#include "test_grasp_documents.moc"
