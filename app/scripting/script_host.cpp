#include "scripting/script_host.h"

#include "scripting/script_api.h"
#include "scripting/script_devices_api.h"
#include "scripting/script_object_api.h"
#include "scripting/script_recovery_api.h"
#include "window/main_window.h"

#include <QFile>
#include <QJSEngine>

#include <iostream>

namespace gw::app {

ScriptHost::ScriptHost(MainWindow *window)
    : m_engine(std::make_unique<QJSEngine>())
    , m_app(new AppApi(window, m_engine.get()))
    , m_hand(new HandApi(window->document(), m_engine.get()))
    , m_console(new ConsoleApi)
{
    // The engine takes ownership of the wrappers (JavaScriptOwnership for newQObject results).
    m_engine->globalObject().setProperty("app", m_engine->newQObject(m_app));
    m_engine->globalObject().setProperty("hand", m_engine->newQObject(m_hand));
    auto *grasp = new GraspApi(window->document(), m_engine.get());
    grasp->setRefinement(window->refinement());
    grasp->setDatabase(window->databaseController());
    m_engine->globalObject().setProperty("grasp", m_engine->newQObject(grasp));
    m_engine->globalObject().setProperty(
        "object", m_engine->newQObject(new ObjectApi(window->document(), m_engine.get())));
    m_engine->globalObject().setProperty(
        "devices", m_engine->newQObject(new DevicesApi(window->devices(), m_engine.get())));
    m_engine->globalObject().setProperty(
        "recovery", m_engine->newQObject(new RecoveryApi(window->recovery(), m_engine.get())));
    m_engine->globalObject().setProperty("__console", m_engine->newQObject(m_console));
    m_engine->evaluate(R"JS(
        var console = (function () {
            function text(args) {
                return Array.prototype.map.call(args, function (a) {
                    return typeof a === "object" && a !== null ? JSON.stringify(a) : String(a);
                }).join(" ");
            }
            return {
                log: function () { __console.write(0, text(arguments)); },
                info: function () { __console.write(0, text(arguments)); },
                warn: function () { __console.write(1, text(arguments)); },
                error: function () { __console.write(1, text(arguments)); }
            };
        })();
    )JS");
}

ScriptHost::~ScriptHost() = default;

int ScriptHost::runFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        std::cerr << "graspwright: " << path.toStdString()
                  << ": cannot open the script: " << file.errorString().toStdString() << std::endl;
        return 1;
    }
    return run(QString::fromUtf8(file.readAll()), path);
}

int ScriptHost::run(const QString &source, const QString &fileName)
{
    const QJSValue result = m_engine->evaluate(source, fileName, 1);
    if (m_app->quitRequested())
        return m_app->exitCode();
    if (result.isError()) {
        std::cerr << fileName.toStdString() << ':' << result.property("lineNumber").toInt() << ": "
                  << result.toString().toStdString() << std::endl;
        return 1;
    }
    return 0;
}

} // namespace gw::app
