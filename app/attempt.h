#pragma once

#include <QString>

#include <exception>

namespace gw::app {

/// Runs `work`; a thrown error becomes `error` (its message) and false, so a failed load or save
/// leaves what was open as it was and says why.
template <typename Work> bool attempt(Work &&work, QString *error)
{
    try {
        work();
        return true;
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

/// Sets `error` (when given) to `message` and returns false: how the controllers refuse an edit.
inline bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace gw::app
