#pragma once
// Python pickles of NumPy data, as np.save writes a dict: a writer of protocol 3 and a reader that
// runs no code. The reader knows the opcodes of protocols 2 to 4 that such files use and calls
// nothing but NumPy's array, dtype and scalar constructors; any other global is refused.

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gw::model::exchange::pickle {

class Writer {
public:
    Writer();
    void beginDict();
    void key(const std::string &k) { string(k); }
    void endDict();
    void string(const std::string &s);
    void strings(const std::vector<std::string> &list);
    /// A float64 array of that shape (row-major).
    void array(const std::vector<std::size_t> &shape, const std::vector<double> &values);
    /// A numpy.float64 scalar.
    void scalar(double value);
    /// The pickle of a 0-d object array holding what was written (np.save's payload).
    std::string bytes() const;

private:
    void dtype(const std::string &name, char order, int flags);
    std::string m_out;
};

/// The .npy file of a pickled 0-d object array (format 1.0).
std::string npyObjectFile(const std::string &pickle);

/// A float array read back, as doubles: 1-d is one row.
struct Array {
    std::string name;
    std::vector<std::size_t> shape;
    std::vector<double> values;
    std::size_t rows() const { return shape.size() == 1 ? 1 : shape.empty() ? 0 : shape[0]; }
    std::size_t columns() const { return shape.empty() ? 0 : shape.back(); }
    const double *row(std::size_t i) const { return values.data() + i * columns(); }
};

struct Value;

/// The dict of a DexGraspBench file, by key.
class Dict {
public:
    explicit Dict(std::shared_ptr<Value> dict, std::string file);
    std::string string(const std::string &key, const std::string &otherwise) const;
    double number(const std::string &key, double otherwise) const;
    std::vector<std::string> strings(const std::string &key) const;
    /// A float array of 1 or 2 dimensions; throws LoadError when it is missing.
    Array array(const std::string &key) const;

private:
    const Value *find(const std::string &key) const;
    std::shared_ptr<Value> m_dict;
    std::string m_file;
};

/// Reads a .npy of a pickled dict (or a pickled dict alone). Throws LoadError naming the file and
/// the byte at fault.
Dict readNpyDict(const std::string &bytes, const std::string &file);

} // namespace gw::model::exchange::pickle
