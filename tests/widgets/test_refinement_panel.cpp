// The Refinement panel's plots and replay slider, given a validation that failed: a contact lost,
// the object past its tolerance in the first shake. No simulation: the trace is written here.
#include "widgets/refinement_panel.h"

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QValueAxis>

#include <cmath>

using gw::widgets::RefinementPanel;

namespace {

/// 0.3 s to 1.8 s every 50 ms; the object slides out from 1.5 s (shake x) and the palm loses its
/// contact at 1.55 s.
RefinementPanel::Trace failedTrace()
{
    RefinementPanel::Trace t;
    t.rotationTolerance = 0.2; // 11.46 degrees: the two axes are scaled differently
    const char *names[] = { "settle", "lift", "hold", "shake x", "shake y", "shake z" };
    const double lengths[] = { 0.3, 0.3, 0.9, 0.5, 0.5, 0.5 };
    double start = 0.0;
    for (int i = 0; i < 6; ++i) {
        t.phases.push_back({ names[i], start, start + lengths[i], i <= 3 });
        start += lengths[i];
    }
    t.failedPhase = "shake x";
    t.contacts.push_back({ "thumb", 3.0, {}, 2.9, 0.0004, std::nullopt });
    t.contacts.push_back({ "palm", 5.0, {}, 4.1, 0.0031, 1.55 });
    t.frameTimes.push_back(0.0);
    for (int i = 0; i <= 30; ++i) {
        const double time = 0.3 + 0.05 * i;
        const double slide = time > 1.5 ? 0.1 * (time - 1.5) : 0.0; // up to 30 mm
        t.translation.push_back({ time, slide });
        t.rotation.push_back({ time, 0.5 * slide });
        t.contacts[0].normalForce.push_back({ time, 3.0 });
        t.contacts[1].normalForce.push_back({ time, time < 1.55 ? 5.0 : 0.0 });
        t.frameTimes.push_back(time);
    }
    return t;
}

QAbstractSeries *series(QChartView *view, const QString &name)
{
    for (QAbstractSeries *s : view->chart()->series())
        if (s->objectName() == name)
            return s;
    return nullptr;
}

QValueAxis *axis(QChartView *view, QAbstractSeries *s, Qt::Orientation o)
{
    const QList<QAbstractAxis *> axes = view->chart()->axes(o, s);
    return axes.size() == 1 ? qobject_cast<QValueAxis *>(axes[0]) : nullptr;
}

} // namespace

class TestRefinementPanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QTest::failOnWarning(QRegularExpression(".*")); }

    void aFailedValidationShowsWhereAndWhy()
    {
        RefinementPanel panel;
        panel.setTrace(failedTrace());
        auto *forces = panel.findChild<QChartView *>("ForceChart");
        auto *drift = panel.findChild<QChartView *>("DriftChart");
        QVERIFY(forces && drift);
        auto *palm = qobject_cast<QLineSeries *>(series(forces, "force:1"));
        QVERIFY(palm);
        QCOMPARE(palm->name(), QStringLiteral("palm"));
        QCOMPARE(palm->count(), 31);
        QCOMPARE(qobject_cast<QLineSeries *>(series(forces, "commanded:1"))->at(0).y(), 5.0);
        QVERIFY(!series(forces, "force:2"));

        // The failed phase shaded from its start to its end, over the whole plot's height.
        auto *band = qobject_cast<QAreaSeries *>(series(drift, "failed"));
        QVERIFY(band);
        QCOMPARE(band->name(), QStringLiteral("failed in shake x"));
        QCOMPARE(band->upperSeries()->at(0).x(), 1.5);
        QCOMPARE(band->upperSeries()->at(1).x(), 2.0);
        // 30 mm drift: the left axis reaches past it to a round 40 mm in steps of 10, and the right
        // one is scaled so the rotation tolerance lies at the translation tolerance's height.
        QValueAxis *left = axis(drift, series(drift, "translation"), Qt::Vertical);
        QValueAxis *right = axis(drift, series(drift, "rotation"), Qt::Vertical);
        QVERIFY(left && right);
        QCOMPARE(left->max(), 40.0);
        QCOMPARE(left->tickCount(), 5);
        QCOMPARE(right->tickCount(), 5);
        QVERIFY(std::abs(right->max() / left->max() - 0.2 * 180.0 / M_PI / 10.0) < 1e-12);
        QCOMPARE(qobject_cast<QLineSeries *>(series(drift, "tolerance"))->at(1).y(), 10.0);
        QCOMPARE(axis(drift, series(drift, "translation"), Qt::Horizontal)->max(), 3.0);

        auto *table = panel.findChild<QTableWidget *>("ValidationContactsTable");
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->item(0, 3)->text(), QStringLiteral("held"));
        QCOMPARE(table->item(1, 1)->text(), QStringLiteral("4.10"));
        QCOMPARE(table->item(1, 2)->text(), QStringLiteral("3.10"));
        QCOMPARE(table->item(1, 3)->text(), QStringLiteral("1.550"));
    }

    void theReplaySliderChoosesFramesAndBackToGraspEndsIt()
    {
        RefinementPanel panel;
        QSignalSpy chosen(&panel, &RefinementPanel::replayFrameChosen);
        QSignalSpy ended(&panel, &RefinementPanel::replayEnded);
        panel.setTrace(failedTrace());
        auto *slider = panel.findChild<QSlider *>("ReplaySlider");
        auto *back = panel.findChild<QPushButton *>("BackToGraspButton");
        auto *label = panel.findChild<QLabel *>("ReplayTimeLabel");
        QVERIFY(slider->isEnabled());
        QCOMPARE(slider->maximum(), 31);
        QVERIFY(!back->isEnabled());
        QCOMPARE(ended.count(), 0); // nothing was replaying

        slider->setValue(26); // 1.55 s
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(chosen.last().at(0).toInt(), 26);
        QCOMPARE(panel.replayFrame(), 26);
        QCOMPARE(label->text(), QStringLiteral("1.55 s, shake x"));
        auto *cursor = qobject_cast<QLineSeries *>(series(panel.findChild<QChartView *>("ForceChart"), "cursor"));
        QCOMPARE(cursor->count(), 2);
        QCOMPARE(cursor->at(1).x(), 1.55);
        QVERIFY(back->isEnabled());

        back->click();
        QCOMPARE(ended.count(), 1);
        QCOMPARE(panel.replayFrame(), -1);
        QCOMPARE(slider->value(), 0);
        QCOMPARE(cursor->count(), 0);
        QCOMPARE(chosen.count(), 1); // putting the slider back chose no frame
        panel.endReplay();
        QCOMPARE(ended.count(), 1); // once only

        // A new trace ends a replay under way; an empty one offers none.
        panel.showReplayFrame(5);
        QCOMPARE(chosen.count(), 2);
        QCOMPARE(slider->value(), 5);
        panel.setTrace({});
        QCOMPARE(ended.count(), 2);
        QVERIFY(!slider->isEnabled());
        QVERIFY(!panel.findChild<QChartView *>("ForceChart")->isVisibleTo(&panel));
        panel.showReplayFrame(0);
        QCOMPARE(chosen.count(), 2);
    }
};

QTEST_MAIN(TestRefinementPanel)
#include "test_refinement_panel.moc"
