// The joint panel driven as a user drives it: drags, clicks and typing.
#include "widgets/panels/joint_panel.h"

#include "model/io/urdf_import.h"
#include "widget_helpers.h"

#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTest>

#include <numbers>

using gw::widgets::JointPanel;

class TestJointPanel : public QObject {
    Q_OBJECT

private:
    std::shared_ptr<const gw::model::KinematicModel> m_hand;

private slots:
    void initTestCase()
    {
        QTest::failOnWarning(QRegularExpression(".*"));
        m_hand = gw::model::importUrdf(std::string(GW_RESOURCES) + "/hands/trident/trident.urdf").model;
    }

    void oneRowPerActuatedJoint()
    {
        JointPanel panel;
        panel.setModel(m_hand);
        QCOMPARE(panel.rowCount(), 7);
        const int knuckle = m_hand->joints()[m_hand->jointIndex("knuckle")].qIndex;
        QVERIFY(panel.slider(knuckle));
        // 0 to 60 degrees in tenths of a degree
        QCOMPARE(panel.slider(knuckle)->minimum(), 0);
        QCOMPARE(panel.slider(knuckle)->maximum(), 600);
        QCOMPARE(panel.spinBox(knuckle)->suffix(), QStringLiteral("°"));
        // the mimic joint has no row of its own
        QCOMPARE(panel.findChildren<QSlider *>().size(), 7);
        panel.setModel(nullptr);
        QCOMPARE(panel.rowCount(), 0);
    }

    void dragEmitsOneMergeKey()
    {
        JointPanel panel;
        panel.setModel(m_hand);
        panel.resize(500, 300);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const int q = m_hand->joints()[m_hand->jointIndex("finger_1_proximal_joint")].qIndex;
        QSlider *slider = panel.slider(q);
        QSignalSpy spy(&panel, &JointPanel::jointEdited);
        const QPoint start = gw::test::sliderHandleCentre(slider);
        QTest::mousePress(slider, Qt::LeftButton, {}, start);
        for (int i = 1; i <= 20; ++i)
            QTest::mouseMove(slider, start + QPoint(i * 3, 0));
        QTest::mouseRelease(slider, Qt::LeftButton, {}, start + QPoint(60, 0));
        QVERIFY(spy.count() >= 2);
        const int key = spy.first().at(2).toInt();
        QVERIFY(key != 0);
        for (const auto &call : spy) {
            QCOMPARE(call.at(0).toInt(), q);
            QCOMPARE(call.at(2).toInt(), key);
        }
        const double last = spy.last().at(1).toDouble();
        QVERIFY(last > 0.0);
        QCOMPARE(last, slider->value() / (JointPanel::kStepsPerUnit * 180.0 / std::numbers::pi));
    }

    void typingInTheSpinBoxEmitsRadians()
    {
        JointPanel panel;
        panel.setModel(m_hand);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const int q = m_hand->joints()[m_hand->jointIndex("thumb_distal_joint")].qIndex;
        QDoubleSpinBox *spin = panel.spinBox(q);
        QSignalSpy spy(&panel, &JointPanel::jointEdited);
        gw::test::typeInto(spin, "45");
        QCOMPARE(spy.count(), 1);
        QCOMPARE(spy.first().at(0).toInt(), q);
        QVERIFY(qAbs(spy.first().at(1).toDouble() - std::numbers::pi / 4) < 1e-12);
        QCOMPARE(spy.first().at(2).toInt(), 0);
    }

    void showingAConfigurationEmitsNothing()
    {
        JointPanel panel;
        panel.setModel(m_hand);
        QSignalSpy spy(&panel, &JointPanel::jointEdited);
        Eigen::VectorXd q = Eigen::VectorXd::Constant(m_hand->nq(), 0.5);
        panel.setConfiguration(q);
        QCOMPARE(spy.count(), 0);
        QCOMPARE(panel.slider(0)->value(), 286); // 0.5 rad = 28.6 degrees
        QCOMPARE(panel.spinBox(0)->value(), 28.6);
    }
};

QTEST_MAIN(TestJointPanel)
#include "test_joint_panel.moc"
