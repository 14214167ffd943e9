// The database's dialogs: the File > Database menu's (new, open, save as, add a grasp, move an entry, the
// cache budget), the confirmation before unsaved edits are lost, and the reports of what failed.
#include "database/database_controller.h"

#include "database/database_refinement.h"
#include "editing/document.h"

#include "model/matching/descriptor.h"
#include "widgets/database/database_browser.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>
#include <QUndoStack>

#include <iostream>

namespace gw::app {

void DatabaseController::report(const QString &title, const QString &message)
{
    m_window->statusBar()->showMessage(message, 10000);
    if (m_interactive)
        QMessageBox::warning(m_window, title, message);
    else
        std::cerr << "graspwright: " << message.toStdString() << std::endl;
}

bool DatabaseController::confirmDiscard()
{
    if (!isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(m_window, tr("Unsaved database changes"),
        tr("The database %1 has unsaved changes. Save them?").arg(QString::fromStdString(m_database->name())),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) {
        QString error;
        if (save(&error))
            return true;
        report(tr("Cannot save the database"), error);
        return false;
    }
    return answer == QMessageBox::Discard;
}

void DatabaseController::newDialog()
{
    if (!confirmDiscard())
        return;
    const QString path = QFileDialog::getSaveFileName(
        m_window, tr("New Database"), QString(), tr("Grasp databases (*.gwdb.xml);;Database folders (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!create(path, &error))
        report(tr("Cannot create the database"), error);
}

void DatabaseController::openDialog()
{
    if (!confirmDiscard())
        return;
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open Database"), QString(), tr("Grasp databases (*.gwdb.xml index.xml);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    // index.xml stands for its folder.
    const QString target = QFileInfo(path).fileName() == "index.xml" ? QFileInfo(path).absolutePath() : path;
    if (!open(target, &error))
        report(tr("Cannot open the database"), error);
}

void DatabaseController::saveAsDialog()
{
    const QString path = QFileDialog::getSaveFileName(
        m_window, tr("Save Database As"), QString(), tr("Grasp databases (*.gwdb.xml);;Database folders (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveAs(path, &error))
        report(tr("Cannot save the database"), error);
}

void DatabaseController::addDialog()
{
    if (!m_database)
        return;
    const model::GraspObject *object = m_document->object();
    if (!object) {
        report(tr("Cannot add the grasp"), tr("a grasp needs a hand and an object: load both first"));
        return;
    }
    const std::optional<model::DatabaseEntry> existing = m_database->find(object->name);
    QString family;
    if (!existing && m_interactive) {
        QDialog dialog(m_window);
        dialog.setWindowTitle(tr("Add Grasp to Database"));
        auto *families = new QComboBox(&dialog);
        families->setEditable(true);
        families->addItems(m_browser->families());
        families->setCurrentText(QString());
        families->lineEdit()->setPlaceholderText(tr("choose a family or type a new one"));
        auto *form = new QFormLayout(&dialog);
        form->addRow(tr("Object"), new QLabel(QString::fromStdString(object->name), &dialog));
        form->addRow(tr("Family"), families);
        auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
        form->addRow(buttons);
        connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
        connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
        if (dialog.exec() != QDialog::Accepted)
            return;
        family = families->currentText();
    }
    QString error, entry;
    if (!addCurrentGrasp(family, &error, &entry))
        report(tr("Cannot add the grasp"), error);
    else
        m_window->statusBar()->showMessage(m_undoStack->undoText(), 5000);
}

void DatabaseController::moveDialog(const QString &entry)
{
    if (!m_interactive)
        return;
    const auto choices = leaves();
    QStringList labels;
    for (const auto &c : choices)
        labels << c.second;
    bool ok = false;
    const QString chosen
        = QInputDialog::getItem(m_window, tr("Move %1").arg(entry), tr("Into the leaf"), labels, 0, false, &ok);
    if (!ok)
        return;
    QString error;
    if (!moveEntry(entry, choices[static_cast<std::size_t>(labels.indexOf(chosen))].first, &error))
        report(tr("Cannot move %1").arg(entry), error);
}

void DatabaseController::budgetDialog()
{
    bool ok = false;
    const int mb = QInputDialog::getInt(m_window, tr("Database Cache Budget"),
        tr("Memory for subtrees read from a folder database (MB):"), cacheBudgetMB(), 1, 65536, 16, &ok);
    if (ok)
        setCacheBudgetMB(mb);
}

} // namespace gw::app
