#pragma once

#include <Eigen/Geometry>

#include <QUndoCommand>

#include <functional>
#include <memory>
#include <vector>

namespace gw::app {

/// Ids of mergeable commands (QUndoCommand::id), one per kind of edit.
enum CommandId {
    kSetJointValueId = 1,
    kSetWristPoseId,
    kSetHandConfigurationId,
    kSetGraspTypeId,
    kSetWorldId,
    kSetObjectId,
    kSetFingerPathId,
    kSetContactsId,
    kSetRefinementId,
};

inline bool sameValue(double a, double b)
{
    return a == b;
}
inline bool sameValue(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
{
    return a.size() == b.size() && a == b;
}
inline bool sameValue(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b)
{
    return a.matrix() == b.matrix();
}
inline bool sameValue(const QString &a, const QString &b)
{
    return a == b;
}
template <typename T> bool sameValue(const std::shared_ptr<T> &a, const std::shared_ptr<T> &b)
{
    return a == b;
}
template <typename T> bool sameValue(const std::vector<T> &a, const std::vector<T> &b)
{
    return a == b;
}
/// Any other value with ==, records for example.
template <typename T> bool sameValue(const T &a, const T &b)
{
    return a == b;
}

/// One edit of one value, undone by setting the old value again (Tiled's ChangeValue). Edits with the
/// same id and the same non-zero merge key (one drag) merge into one step; a drag that ends on the
/// value it started from makes the step obsolete, so it leaves nothing on the stack.
template <typename T> class ChangeValue : public QUndoCommand {
public:
    using Apply = std::function<void(const T &)>;

    ChangeValue(const QString &text, int id, int mergeKey, T oldValue, T newValue, Apply apply)
        : QUndoCommand(text)
        , m_id(id)
        , m_mergeKey(mergeKey)
        , m_old(std::move(oldValue))
        , m_new(std::move(newValue))
        , m_apply(std::move(apply))
    {
    }

    void undo() override { m_apply(m_old); }
    void redo() override { m_apply(m_new); }
    int id() const override { return m_mergeKey != 0 ? m_id : -1; }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *o = static_cast<const ChangeValue *>(other);
        if (o->m_mergeKey != m_mergeKey || o->text() != text())
            return false;
        m_new = o->m_new;
        setObsolete(sameValue(m_new, m_old));
        return true;
    }

private:
    int m_id;
    int m_mergeKey;
    T m_old;
    T m_new;
    Apply m_apply;
};

} // namespace gw::app
