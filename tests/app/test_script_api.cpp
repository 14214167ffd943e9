// The JavaScript API as documented (docs/scripting/graspwright.d.ts) and as the engine exposes it
// (the Q_PROPERTY and Q_INVOKABLE members of the objects behind `app`, `app.database`, `hand`,
// `grasp` and `object`) name the same members: a call nobody documented, or a documented call that is gone, fails.
#include "scripting/script_api.h"
#include "scripting/script_database_api.h"
#include "scripting/script_devices_api.h"
#include "scripting/script_object_api.h"

#include <QFile>
#include <QMetaMethod>
#include <QMetaObject>
#include <QMetaProperty>
#include <QRegularExpression>
#include <QSet>
#include <QTest>

using namespace gw;

namespace {

/// The members of each top-level block of the .d.ts ("declare const app: {" or "interface Database {"),
/// by block name: the lines indented one level, "readonly x:", "x?:", "f(...)".
QMap<QString, QSet<QString>> documented(const QString &file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    const QRegularExpression start(R"(^(?:declare const (\w+): \{|interface (\w+) \{)$)");
    const QRegularExpression member(R"(^    (?:readonly )?(\w+)\??[(:])");
    QMap<QString, QSet<QString>> out;
    QString block;
    for (const QString &line : QString::fromUtf8(f.readAll()).split('\n')) {
        if (const QRegularExpressionMatch m = start.match(line); m.hasMatch()) {
            block = m.captured(1).isEmpty() ? m.captured(2) : m.captured(1);
            out[block];
        } else if (line.startsWith('}')) {
            block.clear();
        } else if (const QRegularExpressionMatch m = member.match(line); m.hasMatch() && !block.isEmpty()) {
            out[block].insert(m.captured(1));
        }
    }
    return out;
}

/// What the engine shows of a QObject class: its own properties and invokable methods.
QSet<QString> exposed(const QMetaObject &meta)
{
    QSet<QString> out;
    for (int i = meta.propertyOffset(); i < meta.propertyCount(); ++i)
        out.insert(QString::fromLatin1(meta.property(i).name()));
    for (int i = meta.methodOffset(); i < meta.methodCount(); ++i) {
        const QMetaMethod m = meta.method(i);
        if (m.access() == QMetaMethod::Public && m.methodType() != QMetaMethod::Signal)
            out.insert(QString::fromLatin1(m.name()));
    }
    return out;
}

QString sorted(QSet<QString> names)
{
    QStringList list(names.begin(), names.end());
    list.sort();
    return list.join(", ");
}

} // namespace

class TestScriptApi : public QObject {
    Q_OBJECT

private slots:
    void theDeclarationsAndTheEngineNameTheSameMembers_data()
    {
        QTest::addColumn<QString>("block");
        QTest::addColumn<const QMetaObject *>("meta");
        QTest::newRow("app") << "app" << &app::AppApi::staticMetaObject;
        QTest::newRow("app.database") << "Database" << &app::DatabaseApi::staticMetaObject;
        QTest::newRow("hand") << "hand" << &app::HandApi::staticMetaObject;
        QTest::newRow("grasp") << "grasp" << &app::GraspApi::staticMetaObject;
        QTest::newRow("object") << "object" << &app::ObjectApi::staticMetaObject;
        QTest::newRow("devices") << "devices" << &app::DevicesApi::staticMetaObject;
    }

    void theDeclarationsAndTheEngineNameTheSameMembers()
    {
        QFETCH(QString, block);
        QFETCH(const QMetaObject *, meta);
        const QMap<QString, QSet<QString>> docs = documented(GW_TESTS_SOURCE "/../docs/scripting/graspwright.d.ts");
        QVERIFY2(docs.contains(block), qPrintable("graspwright.d.ts declares no " + block));
        const QSet<QString> engine = exposed(*meta), declared = docs[block];
        QVERIFY2(!engine.isEmpty(), "the engine's object has no members");
        QSet<QString> undocumented = engine, gone = declared;
        undocumented.subtract(declared);
        gone.subtract(engine);
        QVERIFY2(undocumented.isEmpty(),
            qPrintable(block + ": in the engine, not in graspwright.d.ts: " + sorted(undocumented)));
        QVERIFY2(gone.isEmpty(), qPrintable(block + ": in graspwright.d.ts, not in the engine: " + sorted(gone)));
    }
};

QTEST_GUILESS_MAIN(TestScriptApi)
#include "test_script_api.moc"
