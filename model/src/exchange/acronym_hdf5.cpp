// ACRONYM's HDF5 for two-jaw grippers (GraspGen reads the same layout): grasps/transforms, the
// gripper's pose in the object's frame, and grasps/qualities/flex/object_in_gripper, whether it
// held. The file is made in memory (HDF5's core driver) and written atomically. Graspwright's own
// datasets under graspwright/ keep each grasp's name and closed joints, which ACRONYM has no place for.
#include "exchange/exchange_private.h"
#include "exchange/format_writers.h"

#include "model/bodies/hand.h"
#include "model/core/atomic_file.h"
#include "model/core/errors.h"

#include <hdf5.h>

#include <memory>

namespace gw::model::exchange::detail {

namespace {

/// An HDF5 identifier closed when it goes.
class Id {
public:
    Id(hid_t id, herr_t (*close)(hid_t))
        : m_id(id)
        , m_close(close)
    {
    }
    ~Id()
    {
        if (m_id >= 0)
            m_close(m_id);
    }
    Id(const Id &) = delete;
    Id &operator=(const Id &) = delete;
    operator hid_t() const { return m_id; }
    bool ok() const { return m_id >= 0; }

private:
    hid_t m_id;
    herr_t (*m_close)(hid_t);
};

class H5Writer {
public:
    explicit H5Writer(hid_t file)
        : m_file(file)
        , m_lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose)
    {
        H5Pset_create_intermediate_group(m_lcpl, 1);
    }
    void doubles(const char *path, const std::vector<hsize_t> &shape, const std::vector<double> &values)
    {
        Id space(shape.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(shape.size()), shape.data(), nullptr),
            H5Sclose);
        Id set(H5Dcreate2(m_file, path, H5T_IEEE_F64LE, space, m_lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(set.ok() && H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0, path);
    }
    void integers(const char *path, const std::vector<long long> &values)
    {
        const hsize_t n = values.size();
        Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        Id set(H5Dcreate2(m_file, path, H5T_STD_I64LE, space, m_lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(set.ok() && H5Dwrite(set, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0, path);
    }
    /// One variable-length UTF-8 string (a scalar), or a list of them.
    void strings(const char *path, const std::vector<std::string> &values, bool scalar)
    {
        Id type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        const hsize_t n = values.size();
        Id space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
        std::vector<const char *> c;
        for (const std::string &s : values)
            c.push_back(s.c_str());
        Id set(H5Dcreate2(m_file, path, type, space, m_lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(set.ok() && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data()) >= 0, path);
    }

private:
    static void check(bool ok, const char *path)
    {
        if (!ok)
            throw SaveError(std::string("HDF5 could not write ") + path);
    }
    hid_t m_file;
    Id m_lcpl;
};

class H5Reader {
public:
    H5Reader(hid_t file, std::string name)
        : m_file(file)
        , m_name(std::move(name))
    {
    }
    bool has(const char *path) const { return H5Lexists(m_file, path, H5P_DEFAULT) > 0; }
    /// A float dataset and its shape.
    std::vector<double> doubles(const char *path, std::vector<hsize_t> *shape) const
    {
        Id set(H5Dopen2(m_file, path, H5P_DEFAULT), H5Dclose);
        if (!set.ok())
            throw LoadError(m_name, std::string("the file has no ") + path);
        Id space(H5Dget_space(set), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space);
        std::vector<hsize_t> dims(std::size_t(std::max(rank, 0)));
        H5Sget_simple_extent_dims(space, dims.data(), nullptr);
        hsize_t count = 1;
        for (hsize_t d : dims)
            count *= d;
        if (count > (hsize_t(1) << 26))
            throw LoadError(m_name, std::string(path) + " holds more than 2^26 values");
        std::vector<double> out(count);
        if (count && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
            throw LoadError(m_name, std::string(path) + " is not a dataset of numbers");
        for (double v : out)
            if (!std::isfinite(v))
                throw LoadError(m_name, std::string(path) + " holds a value that is not finite");
        if (shape)
            *shape = dims;
        return out;
    }
    std::vector<std::string> strings(const char *path) const
    {
        Id set(H5Dopen2(m_file, path, H5P_DEFAULT), H5Dclose);
        if (!set.ok())
            return {};
        Id space(H5Dget_space(set), H5Sclose);
        const hssize_t n = H5Sget_simple_extent_npoints(space);
        if (n <= 0 || n > 1000000)
            return {};
        Id type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, H5T_VARIABLE);
        H5Tset_cset(type, H5T_CSET_UTF8);
        std::vector<char *> c(std::size_t(n), nullptr);
        if (H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data()) < 0)
            throw LoadError(m_name, std::string(path) + " is not a dataset of strings");
        std::vector<std::string> out;
        for (char *s : c)
            out.push_back(s ? s : "");
        H5Dvlen_reclaim(type, space, H5P_DEFAULT, c.data());
        return out;
    }

private:
    hid_t m_file;
    std::string m_name;
};

void quietHdf5()
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors come back as sentences, not on stderr
}

} // namespace

void checkTwoJaws(const Hand &hand)
{
    if (hand.fingers.size() != 2)
        throw std::invalid_argument("ACRONYM's format is for grippers of two jaws; hand '" + hand.name + "' has "
            + std::to_string(hand.fingers.size()) + " fingers");
}

void writeAcronym(const ObjectGrasps &object, const ExchangeHand &hand, const std::filesystem::path &file)
{
    const Hand &h = *hand.hand;
    checkTwoJaws(h);
    quietHdf5();
    Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_core(fapl, 1 << 20, 0); // in memory, no file behind it
    Id f(H5Fcreate("graspwright-acronym", H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
    if (!f.ok())
        throw SaveError(file.string() + ": HDF5 could not make the file");
    {
        H5Writer w(f);
        const std::vector<std::string> names = postureJoints(h);
        const hsize_t n = object.grasps.size();
        std::vector<double> transforms, joints;
        std::vector<long long> held;
        std::vector<std::string> graspNames;
        for (const Grasp &g : object.grasps) {
            const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = g.wrist.matrix();
            transforms.insert(transforms.end(), m.data(), m.data() + 16);
            held.push_back(g.validation && g.validation->passed ? 1 : 0);
            const std::vector<double> q = postureValues(names, closingPostures(g).back().joints, preshapeJoints(g, h));
            joints.insert(joints.end(), q.begin(), q.end());
            graspNames.push_back(g.name);
        }
        w.doubles("grasps/transforms", { n, 4, 4 }, transforms);
        w.integers("grasps/qualities/flex/object_in_gripper", held);
        w.strings("gripper/type", { h.name }, true);
        w.strings("object/file", { object.objectFile.string() }, true);
        w.doubles("object/scale", {}, { object.scale });
        if (object.mass)
            w.doubles("object/mass", {}, { *object.mass });
        w.strings("graspwright/grasp_names", graspNames, false);
        if (!names.empty()) {
            w.strings("graspwright/joint_names", names, false);
            w.doubles("graspwright/joints", { n, hsize_t(names.size()) }, joints);
        }
    }
    H5Fflush(f, H5F_SCOPE_GLOBAL);
    const ssize_t size = H5Fget_file_image(f, nullptr, 0);
    std::string bytes(std::size_t(std::max<ssize_t>(size, 0)), '\0');
    if (size <= 0 || H5Fget_file_image(f, bytes.data(), bytes.size()) != size)
        throw SaveError(file.string() + ": HDF5 could not give the file's bytes");
    writeFileAtomically(file, bytes);
}

ObjectGrasps readAcronym(const std::filesystem::path &file, const ExchangeHand &hand)
{
    const Hand &h = *hand.hand;
    quietHdf5();
    if (H5Fis_hdf5(file.c_str()) <= 0)
        throw LoadError(file.string(), "is not an HDF5 file");
    Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!f.ok())
        throw LoadError(file.string(), "HDF5 cannot open it");
    const H5Reader r(f, file.string());
    std::vector<hsize_t> shape;
    const std::vector<double> transforms = r.doubles("grasps/transforms", &shape);
    if (shape.size() != 3 || shape[1] != 4 || shape[2] != 4)
        throw LoadError(file.string(), "grasps/transforms is not N x 4 x 4");
    const std::size_t n = std::size_t(shape[0]);
    std::vector<double> held;
    if (r.has("grasps/qualities/flex/object_in_gripper"))
        held = r.doubles("grasps/qualities/flex/object_in_gripper", nullptr);
    ObjectGrasps out;
    out.object = file.stem().string();
    if (const std::vector<std::string> o = r.strings("object/file"); !o.empty()) {
        out.objectFile = o.front();
        out.object = out.objectFile.stem().string();
    }
    if (r.has("object/scale"))
        out.scale = r.doubles("object/scale", nullptr).at(0);
    if (r.has("object/mass"))
        out.mass = r.doubles("object/mass", nullptr).at(0);
    const std::vector<std::string> graspNames = r.strings("graspwright/grasp_names");
    const std::vector<std::string> names = r.strings("graspwright/joint_names");
    std::vector<double> joints;
    if (!names.empty()) {
        std::vector<hsize_t> js;
        joints = r.doubles("graspwright/joints", &js);
        if (js.size() != 2 || js[0] != n || js[1] != names.size())
            throw LoadError(file.string(), "graspwright/joints is not one row of joint_names per grasp");
    }
    JointValues open, closed;
    for (const Preshape &p : h.preshapes)
        if (p.name == "open")
            open = p.joints;
        else if (p.name == "closed")
            closed = p.joints;
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m;
        std::copy(
            transforms.begin() + std::ptrdiff_t(16 * i), transforms.begin() + std::ptrdiff_t(16 * i + 16), m.data());
        Grasp g;
        g.hand = h.name;
        g.name = i < graspNames.size() ? graspNames[i] : "grasp-" + std::to_string(i);
        g.wrist.matrix() = m;
        if (!(g.wrist.linear() * g.wrist.linear().transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
            throw LoadError(file.string(), "grasp " + std::to_string(i) + "'s transform is no rigid motion");
        g.joints = closed;
        for (std::size_t j = 0; j < names.size(); ++j) {
            if (const int k = h.model->jointIndex(names[j]); k < 0 || h.model->joints()[k].qSize != 1)
                throw LoadError(
                    file.string(), "joint '" + names[j] + "' is no joint of hand '" + h.name + "' that moves");
            g.joints[names[j]] = joints[i * names.size() + j];
        }
        g.path = { { "preshape", 1.0, open, g.wrist }, { "close", 2.0, g.joints, g.wrist } };
        g.provenance.method = "imported";
        g.provenance.note = "ACRONYM grasps from " + file.filename().string()
            + (i < held.size() ? held[i] > 0 ? " (held there)" : " (failed there)" : "");
        out.grasps.push_back(std::move(g));
    }
    return out;
}

} // namespace gw::model::exchange::detail
