// The document's grasp as the database stores it, and a stored grasp put back onto the hand as one
// undo step: wrist in the object frame, joints by name, path, contacts and type survive the trip.
#include "editing/document.h"

#include "model/kinematics/kinematics.h"
#include "model/kinematics/pose.h"

#include <QRegularExpression>
#include <QTest>
#include <QUndoStack>

using namespace gw;

class TestDocumentGrasp : public QObject {
    Q_OBJECT

private:
    const QString m_world = QStringLiteral(GW_RESOURCES "/samples/pen_grasp.gwworld.xml");

private slots:
    void graspIsInTheObjectFrame()
    {
        app::Document document{ model::PackagePath{} };
        QString error;
        QVERIFY2(document.open(m_world, &error), qPrintable(error));
        document.setContact(1, { 3.5, false });
        document.recordWaypoint("approach");
        const model::Grasp g = document.grasp();
        QVERIFY(g.wrist.isApprox(document.objectPose().inverse() * document.wristPose(), 1e-12));
        QCOMPARE(g.joints.size(), std::size_t(document.hand()->model->actuatedJoints().size()));
        QCOMPARE(g.joints.at("knuckle"), document.hand()->state.q[document.jointIndex("knuckle")]);
        QCOMPARE(g.contacts.size(), document.fingertips().size());
        QCOMPARE(g.contacts[1].force, 3.5);
        QVERIFY(!g.contacts[1].active);
        QVERIFY(g.contacts[0].point.isApprox(document.objectPose().inverse() * document.fingertip(0), 1e-12));
        QVERIFY(std::abs(g.contacts[0].normal.norm() - 1.0) < 1e-12);
        QCOMPARE(g.path.size(), std::size_t(1));
        QCOMPARE(g.path[0].phase, std::string("approach"));
        QCOMPARE(g.type, std::string("fingertip"));
        QCOMPARE(g.provenance.method, std::string("supervised"));
        QVERIFY2(QRegularExpression("^\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ$")
                     .match(QString::fromStdString(g.provenance.time))
                     .hasMatch(),
            g.provenance.time.c_str());
    }

    void setGraspIsOneUndoStepAndRoundTrips()
    {
        app::Document document{ model::PackagePath{} };
        QString error;
        QVERIFY2(document.open(m_world, &error), qPrintable(error));
        document.recordWaypoint("preshape");
        document.setContact(0, { 1.25, true });
        model::Grasp stored = document.grasp();
        stored.type = "whole-hand";
        document.undoStack()->clear();

        // Somewhere else entirely, then the stored grasp back.
        document.setJointValue(document.jointIndex("knuckle"), 0.0);
        document.setWristPose(Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.2, 0.5)));
        document.removeWaypoint(0);
        document.setContact(0, { 4.0, false });
        const int before = document.undoStack()->count();
        document.setGrasp(stored, "Load grasp");
        QCOMPARE(document.undoStack()->count(), before + 1);
        QCOMPARE(document.undoStack()->undoText(), QString("Load grasp"));
        const model::Grasp back = document.grasp();
        QVERIFY(back.wrist.isApprox(stored.wrist, 1e-12));
        QCOMPARE(back.joints, stored.joints);
        QCOMPARE(back.type, std::string("whole-hand"));
        QCOMPARE(back.path.size(), std::size_t(1));
        QCOMPARE(back.path[0].joints, stored.path[0].joints);
        QCOMPARE(document.contacts()[0].force, 1.25);
        for (std::size_t c = 0; c < back.contacts.size(); ++c)
            QVERIFY(back.contacts[c].point.isApprox(stored.contacts[c].point, 1e-9));

        document.undoStack()->undo(); // all of it at once
        QVERIFY(document.wristPose().translation().isApprox(Eigen::Vector3d(0.3, 0.2, 0.5)));
        QCOMPARE(document.graspType(), QString("fingertip"));
        QVERIFY(document.fingerPath().empty());
        QCOMPARE(document.contacts()[0].force, 4.0);

        // The same grasp again changes nothing and leaves no step.
        document.undoStack()->redo();
        const int count = document.undoStack()->count();
        document.setGrasp(stored, "Load grasp");
        QCOMPARE(document.undoStack()->count(), count);
    }

    void replacingTheObjectKeepsItsPose()
    {
        app::Document document{ model::PackagePath{} };
        QString error;
        QVERIFY2(document.open(m_world, &error), qPrintable(error));
        const Eigen::Isometry3d pose = document.objectPose();
        const std::size_t objects = document.world().objects.size();
        QVERIFY2(document.replaceObject(GW_RESOURCES "/objects/golf_ball/golf_ball.gwobject.xml", &error),
            qPrintable(error));
        QCOMPARE(document.object()->name, std::string("golf_ball"));
        QCOMPARE(document.world().objects.size(), objects);
        QVERIFY(document.objectPose().isApprox(pose, 0));
        QCOMPARE(document.undoStack()->count(), 1);
        document.undoStack()->undo();
        QCOMPARE(document.object()->name, std::string("pen"));
        QVERIFY(!document.replaceObject("no/such.gwobject.xml", &error));
        QVERIFY(error.contains("no/such.gwobject.xml"));
        QCOMPARE(document.object()->name, std::string("pen"));
    }

    void jointsTheHandLacksAreIgnored()
    {
        app::Document document{ model::PackagePath{} };
        QString error;
        QVERIFY2(document.open(m_world, &error), qPrintable(error));
        model::Grasp g = document.grasp();
        g.joints["elbow"] = 1.0;
        g.joints["knuckle"] = 1e3; // clamped to the limit
        document.setGrasp(g, "Load");
        const model::KinematicModel &m = *document.hand()->model;
        QCOMPARE(
            document.hand()->state.q[document.jointIndex("knuckle")], m.upperLimits()[document.jointIndex("knuckle")]);
    }

    void aStoredWristIsKeptARotationAsTheWristPanelKeepsIt()
    {
        // A wrist written with a rotation a little off (1e-3 of scale, as a hand-edited or
        // float-rounded file has): setGrasp makes it a rotation again, as setWristPose does.
        app::Document document{ model::PackagePath{} };
        QString error;
        QVERIFY2(document.open(m_world, &error), qPrintable(error));
        model::Grasp g = document.grasp();
        const Eigen::Matrix3d exact = g.wrist.linear();
        g.wrist.linear() *= 1.001;
        g.path.push_back({ "approach", 0.0, {}, g.wrist });
        document.setWristPose(Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.2, 0.5)));
        document.setGrasp(g, "Load");
        const Eigen::Matrix3d r = document.wristPose().linear();
        QVERIFY((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        QVERIFY((document.objectPose().inverse() * document.wristPose()).linear().isApprox(exact, 1e-12));
        const Eigen::Matrix3d p = document.fingerPath().back().wrist.linear();
        QVERIFY((p * p.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        // The same for the single edit.
        Eigen::Isometry3d scaled = document.wristPose();
        scaled.linear() *= 0.999;
        QVERIFY(document.setWristPose(scaled));
        const Eigen::Matrix3d s = document.wristPose().linear();
        QVERIFY((s * s.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    }
};

QTEST_MAIN(TestDocumentGrasp)
#include "test_document_grasp.moc"
