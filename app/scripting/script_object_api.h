#pragma once

#include <QJSValue>
#include <QObject>

class QJSEngine;

namespace gw::app {

class Document;

/// The `object` global of the JavaScript API (docs/scripting/graspwright.d.ts): the first object of
/// the world, its surface and its mass, edited with the same commands as the Object panel (one undo
/// step of the world's history each). Bad values throw a RangeError and change nothing.
class ObjectApi : public QObject {
    Q_OBJECT
    Q_PROPERTY(QString name READ name)
    Q_PROPERTY(QJSValue mass READ mass)

public:
    ObjectApi(Document *document, QJSEngine *engine, QObject *parent = nullptr);

    /// "" when the world has no object.
    QString name() const;
    /// Kilograms; null without an object.
    QJSValue mass() const;

    /// {friction, soft, stiffness, fragile}.
    Q_INVOKABLE QJSValue surface();
    /// Sets the keys given; the others keep their values.
    Q_INVOKABLE void setSurface(const QJSValue &surface);
    Q_INVOKABLE void setMass(double kilograms);

private:
    bool check(const char *function);

    Document *m_document;
    QJSEngine *m_engine;
};

} // namespace gw::app
