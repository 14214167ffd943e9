#pragma once

#include "sim/refinement.h"

#include <QObject>
#include <QPointer>
#include <QString>

#include <memory>

class QThread;

namespace gw::widgets {
class RefinementPanel;
}

namespace gw::app {

class Document;

/// Runs the refinement manager on the document's grasp off the GUI thread, with progress and
/// cancel in the refinement panel; the result becomes one undo step of the document.
class RefinementController : public QObject {
    Q_OBJECT

public:
    RefinementController(Document *document, widgets::RefinementPanel *panel, QObject *parent = nullptr);
    ~RefinementController() override;

    /// Starts a refinement of the current hand on the first object. False with `error` set when
    /// there is nothing to refine or one runs already.
    bool start(QString *error = nullptr);
    /// Refines on the calling thread and applies the result (scripts and batch work).
    bool runNow(QString *error = nullptr);
    void cancel();
    bool isRunning() const;
    sim::RefinementOptions &options() { return m_options; }

    struct Job; ///< one refinement's inputs and result

signals:
    /// A refinement ended: applied (false when cancelled or failed) with a sentence for the status bar.
    void finished(bool applied, const QString &message);

private:
    std::shared_ptr<Job> prepare(QString *error) const;
    bool apply(const Job &job);
    void showRecord();

    Document *m_document;
    QPointer<widgets::RefinementPanel> m_panel;
    sim::RefinementOptions m_options;
    std::shared_ptr<Job> m_running;
    QThread *m_thread = nullptr;
};

} // namespace gw::app
