#pragma once

// Values between the JavaScript API and the C++ one: three numbers as an array and back, a surface.
#include "model/bodies/object.h"

#include <Eigen/Core>

#include <QJSEngine>
#include <QJSValue>

#include <cmath>

namespace gw::app {

/// [x, y, z].
inline QJSValue toArray(QJSEngine *engine, const Eigen::Vector3d &v)
{
    QJSValue a = engine->newArray(3);
    for (int i = 0; i < 3; ++i)
        a.setProperty(quint32(i), v[i]);
    return a;
}

/// An array of three finite numbers; `ok` false for anything else.
inline Eigen::Vector3d toVector(const QJSValue &v, bool *ok)
{
    *ok = v.isArray() && v.property("length").toInt() == 3;
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3 && *ok; ++i) {
        const QJSValue c = v.property(quint32(i));
        *ok = c.isNumber() && std::isfinite(c.toNumber());
        out[i] = c.toNumber();
    }
    return out;
}

/// {friction, soft, stiffness, fragile}.
inline QJSValue surfaceValue(QJSEngine *engine, const model::SurfaceProperties &s)
{
    QJSValue out = engine->newObject();
    out.setProperty("friction", s.friction);
    out.setProperty("soft", s.soft);
    out.setProperty("stiffness", s.stiffness);
    out.setProperty("fragile", s.fragile);
    return out;
}

} // namespace gw::app
