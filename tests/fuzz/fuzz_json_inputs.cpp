// The batch commands' JSON inputs (app/cli/json_input.cpp): `quality --contacts C.json` read whole
// (contacts, friction, cone edges, centre, torque scale within the limits), and any object's numbers
// as `hand fk --joints`, `hand ik --targets` and a study's grid read them. Qt's JSON parser underneath
// is Debian's, not instrumented; what we do with its values is.
#include "fuzz_support.h"

#include "cli/cli_commands.h"

#include <QString>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace gw;
    const auto file = fuzz::asFile(data, size, "in.json");
    const QString path = QString::fromStdString(file.string());
    try {
        app::readQualityInput(path);
    } catch (const app::Failure &) {
    } catch (const model::LoadError &) {
    }
    try {
        const QJsonObject o = app::readJson(path);
        for (auto it = o.begin(); it != o.end(); ++it) {
            const std::string key = it.key().toStdString();
            try {
                app::jsonNumber(o, key.c_str(), file.string(), 0.0, -1e6, 1e6, false);
            } catch (const app::Failure &) {
            }
            try {
                app::vector3(it.value(), key);
            } catch (const app::Failure &) {
            }
        }
    } catch (const app::Failure &) {
    } catch (const model::LoadError &) {
    }
    return 0;
}
