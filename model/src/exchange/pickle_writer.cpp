// The pickle writer: protocol 3, as np.save writes a dict wrapped in a 0-d object array, and the
// .npy file around it (the reader is pickle.cpp).
#include "exchange/pickle.h"

#include <cstdint>
#include <cstring>

namespace gw::model::exchange::pickle {

namespace {

void le32(std::string &out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out += char((v >> (8 * i)) & 0xff);
}

void integer(std::string &out, long long v)
{
    if (v >= 0 && v < 256) {
        out += 'K';
        out += char(v);
    } else {
        out += 'J';
        le32(out, std::uint32_t(std::int32_t(v)));
    }
}

constexpr char kReconstructChars[] = "cnumpy.core.multiarray\n_reconstruct\ncnumpy\nndarray\nK\x00\x85"
                                     "C\x01"
                                     "b\x87R";
const std::string kReconstruct(kReconstructChars, sizeof kReconstructChars - 1);

} // namespace

Writer::Writer() = default;

void Writer::dtype(const std::string &name, char order, int flags)
{
    m_out += "cnumpy\ndtype\n";
    m_out += 'X';
    le32(m_out, std::uint32_t(name.size()));
    m_out += name;
    m_out += "\x89\x88\x87R(K\x03X";
    le32(m_out, 1);
    m_out += order;
    m_out += "NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xff";
    integer(m_out, flags);
    m_out += "tb";
}

void Writer::beginDict()
{
    m_out += "}(";
}

void Writer::endDict()
{
    m_out += 'u';
}

void Writer::string(const std::string &s)
{
    m_out += 'X';
    le32(m_out, std::uint32_t(s.size()));
    m_out += s;
}

void Writer::strings(const std::vector<std::string> &list)
{
    m_out += ']';
    if (list.empty())
        return;
    m_out += '(';
    for (const std::string &s : list)
        string(s);
    m_out += 'e';
}

void Writer::array(const std::vector<std::size_t> &shape, const std::vector<double> &values)
{
    m_out += kReconstruct;
    m_out += "(K\x01(";
    for (std::size_t d : shape)
        integer(m_out, (long long)d);
    m_out += 't';
    dtype("f8", '<', 0);
    m_out += "\x89"
             "B";
    le32(m_out, std::uint32_t(values.size() * 8));
    m_out.append(reinterpret_cast<const char *>(values.data()), values.size() * 8);
    m_out += "tb";
}

void Writer::scalar(double value)
{
    m_out += "cnumpy.core.multiarray\nscalar\n";
    dtype("f8", '<', 0);
    m_out += "C\x08";
    m_out.append(reinterpret_cast<const char *>(&value), 8);
    m_out += "\x86R";
}

std::string Writer::bytes() const
{
    std::string out = "\x80\x03";
    out += kReconstruct;
    out += "(K\x01)";
    Writer d;
    d.dtype("O", '|', 63);
    out += d.m_out;
    out += "\x89](";
    out += m_out;
    out += "etb.";
    return out;
}

std::string npyObjectFile(const std::string &pickle)
{
    std::string header = "{'descr': '|O', 'fortran_order': False, 'shape': (), }";
    while ((10 + header.size() + 1) % 64 != 0)
        header += ' ';
    header += '\n';
    std::string out = "\x93NUMPY\x01";
    out += '\0';
    out += char(header.size() & 0xff);
    out += char(header.size() >> 8);
    return out + header + pickle;
}

} // namespace gw::model::exchange::pickle
