// Grasp > New from Template in the main window: the hand's own template placed on the object, as
// `graspwright db add` without a grasp seeds it, as one undo step; an object wider than the hand
// opens, or no object at all, changes nothing and says why in the status bar.
#include "editing/document.h"
#include "window/main_window.h"

#include "model/grasp/grasp_template.h"

#include <QAction>
#include <QFile>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace gw;

namespace {

/// Everything the action may change, to compare before and after.
struct Snapshot {
    Eigen::Matrix4d wrist;
    Eigen::VectorXd q;
    QString type;
    std::vector<app::Waypoint> path;
    std::vector<app::ContactSetting> contacts;

    explicit Snapshot(const app::Document &d)
        : wrist(d.wristPose().matrix())
        , q(d.hand() ? d.hand()->state.q : Eigen::VectorXd())
        , type(d.graspType())
        , path(d.fingerPath())
        , contacts(d.contacts())
    {
    }
    bool operator==(const Snapshot &o) const
    {
        return wrist == o.wrist && q.size() == o.q.size() && q == o.q && type == o.type && path == o.path
            && contacts == o.contacts;
    }
};

/// A URDF of one box of 1 kg, `size` metres on every side.
QString writeBox(const QTemporaryDir &dir, double size)
{
    const QString path = dir.filePath("big_box.urdf");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    const QString inertia = QString::number(size * size / 6.0);
    f.write(QStringLiteral(R"(<?xml version="1.0"?>
<robot name="big_box">
  <link name="box">
    <inertial><mass value="1"/><inertia ixx="%2" iyy="%2" izz="%2" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="%1 %1 %1"/></geometry></visual>
    <collision><geometry><box size="%1 %1 %1"/></geometry></collision>
  </link>
</robot>
)")
                .arg(size)
                .arg(inertia)
                .toUtf8());
    return path;
}

} // namespace

class TestSeedGrasp : public QObject {
    Q_OBJECT

private:
    const QString m_sample = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<app::Document> m_document;
    std::unique_ptr<app::MainWindow> m_window;

    QAction *action() { return m_window->findChild<QAction *>("actionNewFromTemplate"); }

private slots:
    void init()
    {
        m_settings = std::make_unique<QSettings>(m_dir.filePath("settings.ini"), QSettings::IniFormat);
        m_settings->clear();
        m_document = std::make_unique<app::Document>(model::PackagePath{});
        m_window = std::make_unique<app::MainWindow>(m_document.get(), m_settings.get(), false);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(m_window->openFile(m_sample));
        QVERIFY(action());
    }

    void cleanup()
    {
        m_window.reset();
        m_document.reset();
    }

    void seedsTheTemplateAsOneUndoStep()
    {
        const Snapshot before(*m_document);
        const model::Hand &hand = *m_document->hand()->hand;
        const model::ShapeMeasures &measures = m_document->object()->measures;
        const std::string type = model::GraspTemplate::typeFor(measures);
        const model::Grasp expected = model::GraspTemplate(hand).place(measures, type);

        action()->trigger();

        QCOMPARE(m_document->undoStack()->count(), 1);
        QCOMPARE(m_document->undoStack()->text(0), QStringLiteral("New Grasp from Template"));
        const Eigen::Matrix4d wrist = (m_document->objectPose() * expected.wrist).matrix();
        QVERIFY2((m_document->wristPose().matrix() - wrist).cwiseAbs().maxCoeff() < 1e-9,
            "the hand's base at objectPose * the template's wrist");
        QVERIFY(!expected.joints.empty());
        for (const auto &[name, value] : expected.joints) {
            const int qi = m_document->jointIndex(QString::fromStdString(name));
            QVERIFY2(qi >= 0, name.c_str());
            QVERIFY2(qAbs(m_document->hand()->state.q[qi] - value) < 1e-9, name.c_str());
        }
        QCOMPARE(m_document->graspType(), QString::fromStdString(type));
        QCOMPARE(m_document->graspType(), QStringLiteral("fingertip")); // a pen is narrow
        QCOMPARE(m_document->fingerPath().size(), expected.path.size());
        QCOMPARE(m_document->fingerPath().front().phase, QStringLiteral("approach"));
        QVERIFY(!(Snapshot(*m_document) == before));
        // The seeded grasp, read back, is the template's.
        const model::Grasp seeded = m_document->grasp();
        QVERIFY((seeded.wrist.matrix() - expected.wrist.matrix()).cwiseAbs().maxCoeff() < 1e-9);

        m_document->undoStack()->undo();
        QVERIFY(Snapshot(*m_document) == before);
        m_document->undoStack()->redo();
        QVERIFY((m_document->wristPose().matrix() - wrist).cwiseAbs().maxCoeff() < 1e-9);
        // Seeding again where it already stands adds no step.
        action()->trigger();
        QCOMPARE(m_document->undoStack()->count(), 1);
    }

    void anObjectOverFiveCentimetresWideTakesAWholeHandGrasp()
    {
        QString error;
        QVERIFY2(m_document->replaceObject(GW_RESOURCES "/objects/tennis_ball/tennis_ball.gwobject.xml", &error),
            qPrintable(error));
        QVERIFY(m_document->object()->measures.extents[1] > 0.05);
        action()->trigger();
        QCOMPARE(m_document->undoStack()->count(), 2);
        QCOMPARE(m_document->graspType(), QStringLiteral("whole-hand"));
        m_document->undoStack()->undo();
        QCOMPARE(m_document->graspType(), QStringLiteral("fingertip"));
    }

    void objectWiderThanTheHandOpensChangesNothing()
    {
        QString error;
        // The trident's fingertips open to about 35 cm over its workspace: a 50 cm box is too wide.
        QVERIFY2(m_document->replaceObject(writeBox(m_dir, 0.5), &error), qPrintable(error));
        const int steps = m_document->undoStack()->count();
        const Snapshot before(*m_document);
        const model::GraspTemplate seed(*m_document->hand()->hand);
        const std::string why = seed.outOfReach(m_document->object()->measures);
        QVERIFY2(why.starts_with("out of reach for hand 'trident': the object's narrowest extent, 500.0 mm, is "
                                 "wider than the hand opens ("),
            why.c_str());

        action()->trigger();

        QCOMPARE(m_window->statusBar()->currentMessage(), "Cannot seed a grasp: " + QString::fromStdString(why));
        QCOMPARE(m_document->undoStack()->count(), steps);
        QVERIFY(Snapshot(*m_document) == before);
    }

    void withoutAHandAndAnObjectItSaysWhatToLoad()
    {
        m_document->clear();
        action()->trigger();
        QCOMPARE(m_window->statusBar()->currentMessage(),
            QStringLiteral("Cannot seed a grasp: load a hand and an object first"));
        QCOMPARE(m_document->undoStack()->count(), 0);

        QVERIFY(m_window->openFile(GW_RESOURCES "/hands/trident/trident.urdf")); // a hand alone
        const Snapshot before(*m_document);
        m_window->statusBar()->clearMessage();
        action()->trigger();
        QCOMPARE(m_window->statusBar()->currentMessage(),
            QStringLiteral("Cannot seed a grasp: load a hand and an object first"));
        QVERIFY(Snapshot(*m_document) == before);
        QCOMPARE(m_document->undoStack()->count(), 0);
    }
};

QTEST_MAIN(TestSeedGrasp)
#include "test_seed_grasp.moc"
