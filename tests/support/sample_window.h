#pragma once

// The app tests' main window: a throw-away settings file, a document, the window shown on a world
// and its database controller, as a user starts the application.

#include "database/database_controller.h"
#include "editing/document.h"
#include "window/main_window.h"

#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

namespace gw::test {

struct SampleWindow {
    QTemporaryDir dir;
    std::unique_ptr<QSettings> settings;
    std::unique_ptr<app::Document> document;
    std::unique_ptr<app::MainWindow> window;
    app::DatabaseController *controller = nullptr;

    /// Shows a 1400 x 900 window on `world`; false when it cannot be shown or the world not opened.
    bool open(const QString &world)
    {
        settings = std::make_unique<QSettings>(dir.filePath("settings.ini"), QSettings::IniFormat);
        settings->clear();
        document = std::make_unique<app::Document>(model::PackagePath{});
        window = std::make_unique<app::MainWindow>(document.get(), settings.get(), false);
        window->resize(1400, 900);
        window->show();
        if (!QTest::qWaitForWindowExposed(window.get()) || !window->openFile(world))
            return false;
        controller = window->findChild<app::DatabaseController *>();
        return controller != nullptr;
    }

    void close()
    {
        window.reset();
        document.reset();
        controller = nullptr;
    }
};

} // namespace gw::test
