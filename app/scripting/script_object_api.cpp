#include "scripting/script_object_api.h"
#include "scripting/script_values.h"

#include "editing/document.h"

#include "model/bodies/object.h"

#include <QJSEngine>

#include <cmath>

namespace gw::app {

ObjectApi::ObjectApi(Document *document, QJSEngine *engine, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_engine(engine)
{
}

QString ObjectApi::name() const
{
    return m_document->object() ? QString::fromStdString(m_document->object()->name) : QString();
}

QJSValue ObjectApi::mass() const
{
    return m_document->object() ? QJSValue(m_document->object()->mass.mass) : QJSValue(QJSValue::NullValue);
}

bool ObjectApi::check(const char *function)
{
    if (m_document->object())
        return true;
    m_engine->throwError(QJSValue::GenericError, tr("%1: the world has no object").arg(function));
    return false;
}

QJSValue ObjectApi::surface()
{
    if (!check("object.surface"))
        return {};
    return surfaceValue(m_engine, m_document->object()->surface);
}

void ObjectApi::setSurface(const QJSValue &surface)
{
    if (!check("object.setSurface"))
        return;
    model::SurfaceProperties s = m_document->object()->surface;
    if (surface.hasProperty("friction"))
        s.friction = surface.property("friction").toNumber();
    if (surface.hasProperty("soft"))
        s.soft = surface.property("soft").toBool();
    if (surface.hasProperty("stiffness"))
        s.stiffness = surface.property("stiffness").toNumber();
    if (surface.hasProperty("fragile"))
        s.fragile = surface.property("fragile").toBool();
    if (!m_document->setObjectSurface(s))
        m_engine->throwError(QJSValue::RangeError,
            tr("object.setSurface: friction must be a finite number of 0 or more, and a soft surface needs a "
               "positive stiffness"));
}

void ObjectApi::setMass(double kilograms)
{
    if (check("object.setMass") && !m_document->setObjectMass(kilograms))
        m_engine->throwError(
            QJSValue::RangeError, tr("object.setMass: the mass must be a positive number of kilograms"));
}

} // namespace gw::app
