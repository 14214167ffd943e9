// The Refinement panel's plots and replay slider, given a validation that failed: a contact lost,
// the object past its tolerance in the first shake; and its row per direction of gravity, each
// direction's run plotted on choice. No simulation: the traces are written here.
#include "widgets/refinement/refinement_panel.h"

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QChartView>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardItemModel>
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

/// Gravity along +x, failed in the hold: settle, lift and hold only (no shake), 0.3 s to 1.6 s;
/// the object slides out from 1.0 s, 12 mm at the end.
RefinementPanel::Trace sideTrace()
{
    RefinementPanel::Trace t;
    const char *names[] = { "settle", "lift", "hold" };
    const double lengths[] = { 0.3, 0.3, 1.0 };
    double start = 0.0;
    for (int i = 0; i < 3; ++i) {
        t.phases.push_back({ names[i], start, start + lengths[i], true });
        start += lengths[i];
    }
    t.failedPhase = "hold";
    t.contacts.push_back({ "thumb", 3.0, {}, 2.5, 0.002, std::nullopt });
    t.frameTimes.push_back(0.0);
    for (int i = 0; i <= 26; ++i) {
        const double time = 0.3 + 0.05 * i;
        t.translation.push_back({ time, time > 1.0 ? 0.02 * (time - 1.0) : 0.0 });
        t.rotation.push_back({ time, 0.0 });
        t.contacts[0].normalForce.push_back({ time, 2.5 });
        t.frameTimes.push_back(time);
    }
    return t;
}

/// Six directions: -z held (with the shake), +x failed in the hold, +y's run not kept.
QList<RefinementPanel::Direction> sixDirections()
{
    RefinementPanel::Trace held = failedTrace();
    held.failedPhase.clear();
    const QString why = "the object moved 12.0 mm in the hand at 1.60 s (tolerance 10.0 mm)";
    return { { "-z", true, 0.0004, 0.002, {}, held }, { "+z", true, 0.0011, 0.004, {}, sideTrace() },
        { "+x", false, 0.012, 0.0593, why, sideTrace() }, { "-x", true, 0.0008, 0.001, {}, sideTrace() },
        { "+y", true, 0.0009, 0.003, {}, {} }, { "-y", true, 0.0007, 0.002, {}, sideTrace() } };
}

/// The phases named along the top of a chart.
QStringList phaseLabels(QChartView *view)
{
    for (QAbstractAxis *a : view->chart()->axes(Qt::Horizontal))
        if (auto *c = qobject_cast<QCategoryAxis *>(a))
            return c->categoriesLabels();
    return {};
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

    void eachDirectionOfGravityHasARowAndItsOwnPlots()
    {
        RefinementPanel panel;
        QSignalSpy chosen(&panel, &RefinementPanel::directionChosen);
        panel.setDirections(sixDirections(), 2); // the validation's shown run: the first that failed
        auto *table = panel.findChild<QTableWidget *>("GravityTable");
        auto *list = panel.findChild<QComboBox *>("GravityDirectionCombo");
        auto *drift = panel.findChild<QChartView *>("DriftChart");
        QVERIFY(table && list && drift);

        // A row per direction: its name, whether it held, the largest drift in mm and degrees,
        // and why it failed.
        QCOMPARE(table->rowCount(), 6);
        QCOMPARE(table->columnCount(), 5);
        const QStringList header = { "Gravity", "Held", "Drift (mm)", "Drift (°)", "Why it failed" };
        for (int c = 0; c < 5; ++c)
            QCOMPARE(table->horizontalHeaderItem(c)->text(), header[c]);
        const QStringList failed
            = { "+x", "no", "12.0", "3.4", "the object moved 12.0 mm in the hand at 1.60 s (tolerance 10.0 mm)" };
        const QStringList held = { "-z", "yes", "0.4", "0.1", "" };
        for (int c = 0; c < 5; ++c) {
            QCOMPARE(table->item(2, c)->text(), failed[c]);
            QCOMPARE(table->item(0, c)->text(), held[c]);
        }
        QCOMPARE(table->item(5, 0)->text(), QStringLiteral("-y"));

        // The shown run plotted: its three phases, its failed hold shaded; its row current and
        // chosen in the list, where the run that was not kept cannot be chosen.
        QCOMPARE(panel.plottedDirection(), 2);
        QCOMPARE(table->currentRow(), 2);
        QCOMPARE(list->count(), 6);
        QCOMPARE(list->currentIndex(), 2);
        QCOMPARE(list->currentText(), QStringLiteral("gravity along +x, failed"));
        QCOMPARE(list->itemText(0), QStringLiteral("gravity along -z, held"));
        auto *items = qobject_cast<QStandardItemModel *>(list->model());
        QVERIFY(!items->item(4)->isEnabled());
        QVERIFY(items->item(5)->isEnabled());
        QCOMPARE(phaseLabels(drift), QStringList({ "settle", "lift", "hold" }));
        QCOMPARE(qobject_cast<QAreaSeries *>(series(drift, "failed"))->name(), QStringLiteral("failed in hold"));
        QCOMPARE(qobject_cast<QLineSeries *>(series(drift, "translation"))->count(), 27);
        QCOMPARE(panel.findChild<QSlider *>("ReplaySlider")->maximum(), 27);
        QCOMPARE(chosen.count(), 0);

        // Choosing -z in the list plots its run, with the shake; clicking a row plots that one.
        list->setCurrentIndex(0);
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(chosen.last().at(0).toInt(), 0);
        QCOMPARE(panel.plottedDirection(), 0);
        QCOMPARE(table->currentRow(), 0);
        QCOMPARE(phaseLabels(drift), QStringList({ "settle", "lift", "hold", "shake x", "shake y", "shake z" }));
        QVERIFY(!series(drift, "failed"));
        QCOMPARE(qobject_cast<QLineSeries *>(series(drift, "translation"))->count(), 31);
        QCOMPARE(panel.findChild<QSlider *>("ReplaySlider")->maximum(), 31);
        table->setCurrentCell(3, 1);
        QCOMPARE(panel.plottedDirection(), 3);
        QCOMPARE(list->currentIndex(), 3);
        QCOMPARE(chosen.count(), 2);
        // +y's run was not kept: its row stays unplotted, the plots stay with -x.
        table->setCurrentCell(4, 0);
        QCOMPARE(panel.plottedDirection(), 3);
        QCOMPARE(table->currentRow(), 3);
        QCOMPARE(list->currentIndex(), 3);
        QCOMPARE(chosen.count(), 2);

        // Another direction ends a replay under way: its frames are another run's.
        QSignalSpy ended(&panel, &RefinementPanel::replayEnded);
        panel.showReplayFrame(10);
        QCOMPARE(panel.replayFrame(), 10);
        panel.plotDirection(0);
        QCOMPARE(ended.count(), 1);
        QCOMPARE(panel.replayFrame(), -1);
        QCOMPARE(panel.trace().phases.size(), 6);
    }

    void theTableOfDirectionsFitsItsWrappedReasonsAtAnyWidth()
    {
        RefinementPanel panel;
        panel.setAttribute(Qt::WA_DontShowOnScreen);
        panel.setDirections(sixDirections(), 2);
        auto *table = panel.findChild<QTableWidget *>("GravityTable");
        auto rows = [table] {
            int h = table->horizontalHeader()->height() + 2 * table->frameWidth();
            for (int r = 0; r < table->rowCount(); ++r)
                h += table->rowHeight(r);
            return h;
        };
        panel.resize(440, 1300);
        panel.show();
        int narrow = 0;
        for (int width : { 440, 800, 360 }) {
            panel.resize(width, 1300);
            QTRY_COMPARE(table->height(), rows());
            if (width == 360)
                narrow = table->rowHeight(2);
        }
        QVERIFY(narrow > table->rowHeight(0)); // +x's reason wraps
    }

    void theSingleLiftIsOneRowAndNoChoice()
    {
        RefinementPanel panel;
        RefinementPanel::Trace t = failedTrace();
        panel.setDirections({ { "down", false, 0.03, 0.015, "the object moved 30.0 mm", t } }, 0);
        auto *table = panel.findChild<QTableWidget *>("GravityTable");
        QVERIFY(table->isVisibleTo(&panel));
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("down"));
        QCOMPARE(table->item(0, 1)->text(), QStringLiteral("no"));
        QCOMPARE(table->item(0, 2)->text(), QStringLiteral("30.0"));
        QVERIFY(!panel.findChild<QComboBox *>("GravityDirectionCombo")->isVisibleTo(&panel));
        QCOMPARE(panel.plottedDirection(), 0);
        QCOMPARE(phaseLabels(panel.findChild<QChartView *>("DriftChart")),
            QStringList({ "settle", "lift", "hold", "shake x", "shake y", "shake z" }));

        // A trace without directions (and an empty list) shows no rows.
        panel.setTrace(t);
        QVERIFY(!table->isVisibleTo(&panel));
        QCOMPARE(panel.plottedDirection(), -1);
        QVERIFY(panel.findChild<QChartView *>("DriftChart")->isVisibleTo(&panel));
        panel.setDirections({}, 0);
        QVERIFY(!table->isVisibleTo(&panel));
        QVERIFY(!panel.findChild<QChartView *>("DriftChart")->isVisibleTo(&panel));
    }
};

QTEST_MAIN(TestRefinementPanel)
#include "test_refinement_panel.moc"
