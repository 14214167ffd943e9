#include "undo_commands.h"

#include "document.h"

namespace gw::app {

SetJointValue::SetJointValue(
    Document *document, int qIndex, double oldValue, double newValue, int mergeKey)
    : m_document(document)
    , m_qIndex(qIndex)
    , m_oldValue(oldValue)
    , m_newValue(newValue)
    , m_mergeKey(mergeKey)
{
    setText(QObject::tr("Set %1").arg(m_document->jointName(m_qIndex)));
}

void SetJointValue::undo()
{
    m_document->applyJointValue(m_qIndex, m_oldValue);
}

void SetJointValue::redo()
{
    m_document->applyJointValue(m_qIndex, m_newValue);
}

bool SetJointValue::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const SetJointValue *>(other);
    if (o->m_qIndex != m_qIndex || o->m_mergeKey != m_mergeKey)
        return false;
    m_newValue = o->m_newValue;
    setObsolete(m_newValue == m_oldValue);
    return true;
}

} // namespace gw::app
