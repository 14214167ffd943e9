#pragma once

#include <QUndoCommand>

namespace gw::app {

class Document;

/// Ids of mergeable commands (QUndoCommand::id), one per kind of edit.
enum CommandId {
    kSetJointValueId = 1,
};

/// Sets one configuration coordinate of the hand (radians or metres). Pushed by the joint panel,
/// the script API and, later, devices and handles alike. Edits with the same non-zero merge key
/// (one slider drag) merge into one step; a drag that ends where it began leaves no step at all.
class SetJointValue : public QUndoCommand {
public:
    SetJointValue(Document *document, int qIndex, double oldValue, double newValue, int mergeKey);

    void undo() override;
    void redo() override;
    int id() const override { return m_mergeKey != 0 ? kSetJointValueId : -1; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    void updateText();

    Document *m_document;
    int m_qIndex;
    double m_oldValue;
    double m_newValue;
    int m_mergeKey;
};

} // namespace gw::app
