#pragma once
// What the `graspwright db` commands share (db_commands.cpp, db_query_command.cpp).

#include "cli/cli_commands.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstdlib>
#include <ctime>
#include <string>

namespace gw::app::db {

/// The command line of one db command: its options by name, and what is left.
class Arguments {
public:
    explicit Arguments(QStringList args)
        : m_args(std::move(args))
    {
    }
    QString value(const QString &name) { return takeOption(m_args, name); }
    bool flag(const QString &name) { return m_args.removeOne(name); }
    long long number(const QString &name, long long fallback, long long minimum)
    {
        const QString v = value(name);
        if (v.isEmpty())
            return fallback;
        return wholeNumber(v, name.toStdString(), minimum);
    }
    double real(const QString &name, double fallback, double minimum)
    {
        const QString v = value(name);
        if (v.isEmpty())
            return fallback;
        return realNumber(v, name.toStdString(), minimum);
    }
    /// The one file argument that must be left.
    std::string file()
    {
        if (m_args.size() != 1 || m_args.first().startsWith("--"))
            throw UsageError{ m_args.isEmpty() ? "the database is missing"
                                               : "unexpected '" + m_args.join(' ').toStdString() + "'" };
        return m_args.first().toStdString();
    }

    /// The two file arguments that must be left (`db export-lib DB OUT`).
    std::pair<std::string, std::string> twoFiles(const char *what)
    {
        if (m_args.size() != 2 || m_args[0].startsWith("--") || m_args[1].startsWith("--"))
            throw UsageError{ std::string(what) + " takes two files" };
        return { m_args[0].toStdString(), m_args[1].toStdString() };
    }

private:
    QStringList m_args;
};

inline QString qs(const std::string &s)
{
    return QString::fromStdString(s);
}

/// Now in UTC, ISO 8601; SOURCE_DATE_EPOCH (seconds) fixes it, for reproducible files.
inline std::string nowUtc()
{
    std::time_t t = std::time(nullptr);
    if (const char *epoch = std::getenv("SOURCE_DATE_EPOCH"))
        t = std::time_t(std::atoll(epoch));
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buffer;
}

/// `db query`: the k nearest entries of an object, their grasps, and the grasp for it.
QJsonObject query(Arguments a, std::size_t budget);

} // namespace gw::app::db
