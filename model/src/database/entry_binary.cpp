#include "database/entry_binary.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace gw::model::binary {

namespace {

class Out {
public:
    explicit Out(std::string &s)
        : m_s(s)
    {
    }
    template <class T> void raw(T v) { m_s.append(reinterpret_cast<const char *>(&v), sizeof v); }
    void u8(bool v) { raw<std::uint8_t>(v ? 1 : 0); }
    void u32(std::size_t v) { raw<std::uint32_t>(std::uint32_t(v)); }
    void f64(double v) { raw<double>(v); }
    void str(const std::string &v)
    {
        u32(v.size());
        m_s += v;
    }
    void vec(const Eigen::Vector3d &v)
    {
        for (int i = 0; i < 3; ++i)
            f64(v[i]);
    }
    void pose(const Eigen::Isometry3d &p)
    {
        for (int i = 0; i < 16; ++i)
            f64(p.matrix().data()[i]);
    }
    void joints(const JointValues &j)
    {
        u32(j.size());
        for (const auto &[k, v] : j) {
            str(k);
            f64(v);
        }
    }
    void optional(const std::optional<double> &v)
    {
        u8(v.has_value());
        if (v)
            f64(*v);
    }

private:
    std::string &m_s;
};

class In {
public:
    explicit In(std::string_view s)
        : m_s(s)
    {
    }
    template <class T> T raw()
    {
        if (m_s.size() - m_at < sizeof(T))
            throw std::runtime_error("an entry's record ends inside a value");
        T v;
        std::memcpy(&v, m_s.data() + m_at, sizeof v);
        m_at += sizeof v;
        return v;
    }
    bool u8() { return raw<std::uint8_t>() != 0; }
    std::size_t u32() { return raw<std::uint32_t>(); }
    /// A count of items of at least `bytes` each, which the record must have room for.
    std::size_t count(std::size_t bytes)
    {
        const std::size_t n = u32();
        if (n > (m_s.size() - m_at) / std::max<std::size_t>(bytes, 1))
            throw std::runtime_error("an entry's record counts more items than it holds");
        return n;
    }
    double f64() { return raw<double>(); }
    std::string str()
    {
        const std::size_t n = count(1);
        std::string v(m_s.substr(m_at, n));
        m_at += n;
        return v;
    }
    Eigen::Vector3d vec() { return { f64(), f64(), f64() }; }
    Eigen::Isometry3d pose()
    {
        Eigen::Isometry3d p;
        for (int i = 0; i < 16; ++i)
            p.matrix().data()[i] = f64();
        return p;
    }
    JointValues joints()
    {
        JointValues j;
        for (std::size_t i = 0, n = count(12); i < n; ++i) {
            std::string k = str();
            j[std::move(k)] = f64();
        }
        return j;
    }
    std::optional<double> optional()
    {
        if (!u8())
            return std::nullopt;
        return f64();
    }
    bool done() const { return m_at == m_s.size(); }

private:
    std::string_view m_s;
    std::size_t m_at = 0;
};

void write(Out &o, const ValidationRecord &v)
{
    o.str(v.gravity);
    o.u32(v.directions.size());
    for (const GravityVerdict &d : v.directions) {
        o.str(d.direction);
        o.u8(d.passed);
        o.f64(d.maxTranslation);
        o.f64(d.maxRotation);
        o.str(d.reason);
    }
    o.u8(v.passed);
    o.str(v.reason);
    for (double x : { v.translationTolerance, v.rotationTolerance, v.shakeAcceleration, v.duration, v.maxTranslation,
             v.maxRotation })
        o.f64(x);
    o.u32(v.drift.size());
    for (const DriftSample &s : v.drift)
        for (double x : { s.time, s.translation, s.rotation })
            o.f64(x);
    o.u32(v.studies.size());
    for (const StudyRecord &s : v.studies) {
        o.str(s.name);
        o.str(s.kind);
        o.str(s.time);
        o.u8(s.handFollows);
        o.f64(s.palmOffset);
        o.u32(std::size_t(s.passed));
        o.f64(s.low);
        o.f64(s.high);
        o.u32(s.trials.size());
        for (const StudyTrialRecord &t : s.trials) {
            o.vec(t.offset);
            o.f64(t.angle);
            o.vec(t.axis);
            for (double x : { t.frictionScale, t.massScale })
                o.f64(x);
            o.u8(t.passed);
            o.f64(t.maxTranslation);
            o.f64(t.maxRotation);
            o.str(t.reason);
        }
    }
}

ValidationRecord readValidation(In &in)
{
    ValidationRecord v;
    v.gravity = in.str();
    for (std::size_t i = 0, n = in.count(25); i < n; ++i) {
        GravityVerdict d;
        d.direction = in.str();
        d.passed = in.u8();
        d.maxTranslation = in.f64();
        d.maxRotation = in.f64();
        d.reason = in.str();
        v.directions.push_back(std::move(d));
    }
    v.passed = in.u8();
    v.reason = in.str();
    for (double *x : { &v.translationTolerance, &v.rotationTolerance, &v.shakeAcceleration, &v.duration,
             &v.maxTranslation, &v.maxRotation })
        *x = in.f64();
    for (std::size_t i = 0, n = in.count(24); i < n; ++i)
        v.drift.push_back({ in.f64(), in.f64(), in.f64() });
    for (std::size_t i = 0, n = in.count(40); i < n; ++i) {
        StudyRecord s;
        s.name = in.str();
        s.kind = in.str();
        s.time = in.str();
        s.handFollows = in.u8();
        s.palmOffset = in.f64();
        s.passed = int(in.u32());
        s.low = in.f64();
        s.high = in.f64();
        for (std::size_t t = 0, m = in.count(90); t < m; ++t) {
            StudyTrialRecord r;
            r.offset = in.vec();
            r.angle = in.f64();
            r.axis = in.vec();
            r.frictionScale = in.f64();
            r.massScale = in.f64();
            r.passed = in.u8();
            r.maxTranslation = in.f64();
            r.maxRotation = in.f64();
            r.reason = in.str();
            s.trials.push_back(std::move(r));
        }
        v.studies.push_back(std::move(s));
    }
    return v;
}

void write(Out &o, const Grasp &g)
{
    for (const std::string *s : { &g.name, &g.type, &g.hand })
        o.str(*s);
    o.pose(g.wrist);
    o.str(g.preshape);
    o.joints(g.joints);
    o.u32(g.path.size());
    for (const GraspWaypoint &w : g.path) {
        o.str(w.phase);
        o.f64(w.time);
        o.joints(w.joints);
        o.pose(w.wrist);
    }
    o.u32(g.contacts.size());
    for (const GraspContact &c : g.contacts) {
        o.str(c.finger);
        o.str(c.link);
        o.vec(c.point);
        o.vec(c.normal);
        o.f64(c.force);
        o.u8(c.active);
        o.u8(c.appliedForce.has_value());
        if (c.appliedForce)
            o.vec(*c.appliedForce);
    }
    o.str(g.algorithm);
    o.u32(g.parameters.size());
    for (const auto &[k, v] : g.parameters) {
        o.str(k);
        o.str(v);
    }
    o.u8(g.quality.has_value());
    if (const auto &q = g.quality) {
        o.u8(q->forceClosure);
        o.f64(q->epsilonL1);
        o.f64(q->volumeL1);
        o.optional(q->epsilonLinf);
        o.u32(std::size_t(q->graspMatrixRank));
        o.f64(q->friction);
        o.u32(std::size_t(q->coneEdges));
    }
    o.u8(g.validation.has_value());
    if (g.validation)
        write(o, *g.validation);
    for (const std::string *s : { &g.provenance.author, &g.provenance.time, &g.provenance.method, &g.provenance.note })
        o.str(*s);
}

Grasp readGrasp(In &in)
{
    Grasp g;
    for (std::string *s : { &g.name, &g.type, &g.hand })
        *s = in.str();
    g.wrist = in.pose();
    g.preshape = in.str();
    g.joints = in.joints();
    for (std::size_t i = 0, n = in.count(140); i < n; ++i) {
        GraspWaypoint w;
        w.phase = in.str();
        w.time = in.f64();
        w.joints = in.joints();
        w.wrist = in.pose();
        g.path.push_back(std::move(w));
    }
    for (std::size_t i = 0, n = in.count(66); i < n; ++i) {
        GraspContact c;
        c.finger = in.str();
        c.link = in.str();
        c.point = in.vec();
        c.normal = in.vec();
        c.force = in.f64();
        c.active = in.u8();
        if (in.u8())
            c.appliedForce = in.vec();
        g.contacts.push_back(std::move(c));
    }
    g.algorithm = in.str();
    for (std::size_t i = 0, n = in.count(8); i < n; ++i) {
        std::string k = in.str();
        g.parameters[std::move(k)] = in.str();
    }
    if (in.u8()) {
        GraspQualityRecord q;
        q.forceClosure = in.u8();
        q.epsilonL1 = in.f64();
        q.volumeL1 = in.f64();
        q.epsilonLinf = in.optional();
        q.graspMatrixRank = int(in.u32());
        q.friction = in.f64();
        q.coneEdges = int(in.u32());
        g.quality = q;
    }
    if (in.u8())
        g.validation = readValidation(in);
    for (std::string *s : { &g.provenance.author, &g.provenance.time, &g.provenance.method, &g.provenance.note })
        *s = in.str();
    return g;
}

} // namespace

void writeEntry(std::string &out, const DatabaseEntry &e)
{
    Out o(out);
    o.str(e.name);
    o.str(e.family);
    o.str(e.href);
    o.u8(e.shape.has_value());
    if (e.shape) {
        o.u32(std::size_t(e.shape->kind));
        o.u32(e.shape->size.size());
        for (double s : e.shape->size)
            o.f64(s);
        o.pose(e.shape->pose);
    }
    o.f64(e.surface.friction);
    o.u8(e.surface.soft);
    o.f64(e.surface.stiffness);
    o.u8(e.surface.fragile);
    o.optional(e.mass);
    o.u32(e.grasps.size());
    for (const Grasp &g : e.grasps)
        write(o, g);
}

DatabaseEntry readEntry(std::string_view bytes)
{
    In in(bytes);
    DatabaseEntry e;
    e.name = in.str();
    e.family = in.str();
    e.href = in.str();
    if (in.u8()) {
        ParametricShape s;
        const std::size_t kind = in.u32();
        if (kind > std::size_t(ParametricShape::Kind::Torus))
            throw std::runtime_error("an entry's shape is of no kind there is");
        s.kind = ParametricShape::Kind(kind);
        for (std::size_t i = 0, n = in.count(8); i < n; ++i)
            s.size.push_back(in.f64());
        s.pose = in.pose();
        e.shape = std::move(s);
    }
    e.surface.friction = in.f64();
    e.surface.soft = in.u8();
    e.surface.stiffness = in.f64();
    e.surface.fragile = in.u8();
    e.mass = in.optional();
    for (std::size_t i = 0, n = in.count(100); i < n; ++i)
        e.grasps.push_back(readGrasp(in));
    if (!in.done())
        throw std::runtime_error("an entry's record has bytes after its end");
    return e;
}

} // namespace gw::model::binary
