#include "application.h"
#include "sim/physics/allocator.h"

#include "cli/cli_commands.h"
#include "cli/command_table.h"
#include "database/database_controller.h"
#include "editing/document.h"
#include "input/device_manager.h"
#include "scripting/script_host.h"
#include "window/main_window.h"

#include "model/io/package_path.h"
#include "widgets/viewport/viewport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace gw::app {

namespace {

const char *kUsage = "Usage: graspwright [--offscreen] [--script F.js] [--screenshot F.png] "
                     "[--size WxH] [--device SPEC]... [--hand HAND] [--object OBJ] [FILE...]";

// Options Qt's own QApplication takes; accepted here so that they reach it.
const char *kQtOptionsWithValue[] = { "platform", "platformpluginpath", "platformtheme", "display", "style",
    "stylesheet", "qwindowgeometry", "qwindowtitle", "qwindowicon", "session" };
const char *kQtFlags[] = { "reverse", "nograb", "dograb", "sync" };

} // namespace

std::optional<Options> parseCommandLine(const QStringList &arguments, QString *output, QString *error, int *exitCode)
{
    QCommandLineParser parser;
    parser.setApplicationDescription("Graspwright: build grasp databases for robotic hands.");
    const QCommandLineOption help({ "h", "help" }, "Show this help and exit.");
    const QCommandLineOption version({ "v", "version" }, "Show the version and exit.");
    const QCommandLineOption offscreen("offscreen", "Run without a display; the 3D view renders into images.");
    const QCommandLineOption script(
        "script", "Run a JavaScript file against the application and exit with its status.", "F.js");
    const QCommandLineOption screenshot("screenshot", "Write a PNG of the main window and exit.", "F.png");
    const QCommandLineOption size("size", "The main window's size in pixels (default 1280x800).", "WxH");
    const QCommandLineOption device("device",
        "Connect an input device (repeatable): spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, "
        "cyberglove:/dev/ttyX or replay:FILE.",
        "SPEC");
    const QCommandLineOption hand(
        "hand", "The hand of a grasp file (.gwgrasp.xml): where it names none, or in place of its own.", "HAND");
    const QCommandLineOption object("object", "The object a grasp file is for, in place of the one it names.", "OBJ");
    parser.addOptions({ help, version, offscreen, script, screenshot, size, device, hand, object });
    for (const char *name : kQtOptionsWithValue) {
        QCommandLineOption o(name, "", "value");
        o.setFlags(QCommandLineOption::HiddenFromHelp);
        parser.addOption(o);
    }
    for (const char *name : kQtFlags) {
        QCommandLineOption o(name, "");
        o.setFlags(QCommandLineOption::HiddenFromHelp);
        parser.addOption(o);
    }
    parser.addPositionalArgument("FILE",
        "Databases (a folder or .gwdb.xml), worlds (.gwworld.xml), grasp files (.gwgrasp.xml), hands (URDF) "
        "and objects (URDF or mesh) to open.",
        "[FILE...]");

    *exitCode = 2;
    if (!parser.parse(QStringList{ "graspwright" } + arguments)) {
        QString suggestion;
        if (parser.unknownOptionNames().size() == 1) {
            std::vector<std::string> names;
            for (const QCommandLineOption &o :
                { help, version, offscreen, script, screenshot, size, device, hand, object })
                names.push_back(o.names().constLast().toStdString());
            const std::string n = nearest(parser.unknownOptionNames().first().toStdString(), names);
            if (!n.empty())
                suggestion = QString(" Did you mean '--%1'?").arg(QString::fromStdString(n));
        }
        *error = parser.errorText() + suggestion + "\n" + kUsage + "\nRun 'graspwright --help' for the options.";
        return std::nullopt;
    }
    if (parser.isSet(help) || parser.isSet(version)) {
        *exitCode = 0;
        *output
            = parser.isSet(help) ? QString::fromStdString(programHelp()) : QString("graspwright %1\n").arg(GW_VERSION);
        return std::nullopt;
    }
    Options o;
    o.offscreen = parser.isSet(offscreen);
    o.script = parser.value(script);
    o.screenshot = parser.value(screenshot);
    if (parser.isSet(size)) {
        static const QRegularExpression form("^(\\d{2,5})x(\\d{2,5})$");
        const auto m = form.match(parser.value(size));
        if (!m.hasMatch()) {
            *error = QString("--size expects WIDTHxHEIGHT in pixels, such as 1280x800, not '%1'\n%2")
                         .arg(parser.value(size), kUsage);
            return std::nullopt;
        }
        o.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    }
    o.devices = parser.values(device);
    o.hand = parser.value(hand);
    o.object = parser.value(object);
    o.files = parser.positionalArguments();
    return o;
}

/// Qt's platform plugins say things that mean nothing to a user of a batch run (the offscreen
/// plugin cannot propagate size hints, there is no runtime folder for sockets we never open): drop
/// those.
static void batchMessageHandler(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    static const char *const kNoise[] = { "This plugin does not support", "XDG_RUNTIME_DIR not set" };
    for (const char *noise : kNoise)
        if (message.contains(QLatin1String(noise)))
            return;
    std::cerr << qPrintable(qFormatLogMessage(type, context, message)) << std::endl;
}

static bool hasDisplay()
{
    for (const char *variable : { "DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM" })
        if (const char *value = std::getenv(variable); value && *value)
            return true;
    return false;
}

int run(int argc, char **argv)
{
    sim::tuneAllocatorForSolvers(); // before anything allocates: see sim/physics/allocator.h
    QStringList arguments;
    for (int i = 1; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    if (const std::optional<int> code = runBatchCommand(arguments))
        return *code;
    QString output, error;
    int exitCode = 0;
    const std::optional<Options> options = parseCommandLine(arguments, &output, &error, &exitCode);
    if (!options) {
        (exitCode == 0 ? std::cout : std::cerr)
            << (exitCode == 0 ? output : "graspwright: " + error).toStdString() << (exitCode == 0 ? "" : "\n");
        return exitCode;
    }
    // Missing files are reported before anything starts, display or not.
    for (const QString &f : options->files) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(f.toStdString(), ec)
            && !std::filesystem::is_directory(f.toStdString(), ec)) {
            std::cerr << "graspwright: " << f.toStdString() << ": no such file" << std::endl;
            return 1;
        }
    }
    if (!options->script.isEmpty() && !QFileInfo(options->script).isFile()) {
        std::cerr << "graspwright: " << options->script.toStdString() << ": no such script" << std::endl;
        return 1;
    }
    const bool batch = options->offscreen || !options->script.isEmpty() || !options->screenshot.isEmpty();
    if (batch)
        qInstallMessageHandler(batchMessageHandler);
    if (options->offscreen)
        qputenv("QT_QPA_PLATFORM", "offscreen");
    else if (!hasDisplay()) {
        std::cerr << "graspwright: no display to open a window on (DISPLAY is not set); "
                     "use --offscreen to run without one"
                  << std::endl;
        return 1;
    }

    QSurfaceFormat::setDefaultFormat(widgets::Viewport::requiredSurfaceFormat());
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication application(argc, argv);
    QApplication::setApplicationName("Graspwright");
    QApplication::setOrganizationName("Graspwright");
    QApplication::setApplicationVersion(GW_VERSION);

    // A batch run (offscreen, or a script) leaves the user's settings alone: it gets its own.
    QTemporaryDir scratch;
    std::unique_ptr<QSettings> settings = batch
        ? std::make_unique<QSettings>(scratch.filePath("settings.ini"), QSettings::IniFormat)
        : std::make_unique<QSettings>();

    Document document(packagePathFromEnvironment());
    MainWindow window(&document, settings.get(), !batch);
    if (options->size)
        window.resize(*options->size);
    window.show();
    if (!window.openFiles(options->files, options->hand, options->object))
        return 1;
    if (!batch)
        window.offerRecovery(); // a batch run's script restores with app.recovery
    for (const QString &spec : options->devices) {
        QString error;
        if (!window.devices()->connectDevice(spec, &error)) {
            std::cerr << "graspwright: --device " << spec.toStdString() << ": " << error.toStdString() << std::endl;
            return 2;
        }
    }
    QApplication::processEvents();

    if (batch) {
        int status = 0;
        if (!options->script.isEmpty()) {
            ScriptHost host(&window);
            status = host.runFile(options->script);
        }
        if (!options->screenshot.isEmpty()) {
            const QImage image = window.screenshot();
            if (image.isNull() || !image.save(options->screenshot, "PNG")) {
                std::cerr << "graspwright: " << options->screenshot.toStdString() << ": cannot write the screenshot"
                          << std::endl;
                return 1;
            }
        }
        if (!options->script.isEmpty() || !options->screenshot.isEmpty())
            return status;
    }
    return application.exec();
}

} // namespace gw::app
