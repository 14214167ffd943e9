#pragma once
// A database as a compact read-only library file (`graspwright db export-lib DB OUT.gwlib`): the
// metric tree's nodes, the descriptors in one block, and each entry's record in bytes. A robot
// program opens it without Xerces and without parsing anything but the nodes it visits and the
// entries it returns: opening maps the file, a query reads the nodes and descriptors it needs.

#include "model/database/database.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gw::model {

/// Writes `database` (every entry, the tree as it stands) to `file` atomically. Throws SaveError
/// naming the file.
void exportLibrary(const Database &database, const std::filesystem::path &file);

class GraspLibrary {
public:
    /// Maps a library file. Throws LoadError naming the file when it is no library or is cut short.
    static GraspLibrary open(const std::filesystem::path &file);
    GraspLibrary(GraspLibrary &&) noexcept;
    GraspLibrary &operator=(GraspLibrary &&) noexcept;
    ~GraspLibrary();

    const std::string &name() const;
    const std::string &handName() const;
    /// The hand's file, absolute (stored relative to the library's folder).
    std::filesystem::path handFile() const;
    const std::string &descriptor() const;
    const std::vector<DescriptorComponent> &components() const;
    std::size_t size() const;
    /// The number of values of a descriptor.
    std::size_t dimensions() const;

    /// The k nearest entries by the database's metric, exact, nearest first (ties by name), as
    /// Database::query answers; a hit's `leaf` is empty.
    QueryResult query(const std::vector<float> &descriptor, const QueryOptions &options = {}) const;
    /// The entry of that name, or nullopt.
    std::optional<DatabaseEntry> find(const std::string &entryName) const;

private:
    struct Impl;
    explicit GraspLibrary(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

} // namespace gw::model
