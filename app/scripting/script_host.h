#pragma once

#include <QString>

#include <memory>

class QJSEngine;

namespace gw::app {

class AppApi;
class HandApi;
class ConsoleApi;
class MainWindow;

/// Runs JavaScript files against the application: globals `app`, `hand` and `console`.
class ScriptHost {
public:
    explicit ScriptHost(MainWindow *window);
    ~ScriptHost();

    /// Runs a script file. Returns the exit status: app.quit(code)'s code, 0 when the script ends
    /// by itself, 1 on an uncaught error (reported on standard error as "FILE:LINE: message").
    int runFile(const QString &path);
    /// Evaluates source text; `fileName` names it in error messages.
    int run(const QString &source, const QString &fileName);

private:
    std::unique_ptr<QJSEngine> m_engine;
    AppApi *m_app;
    HandApi *m_hand;
    ConsoleApi *m_console;
};

} // namespace gw::app
