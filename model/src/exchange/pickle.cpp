#include "exchange/pickle.h"

#include "model/core/errors.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <variant>

namespace gw::model::exchange::pickle {

// ---- the reader ----------------------------------------------------------------------------

struct Global {
    std::string module, name;
};
struct Dtype {
    std::string name;
};
using Tuple = std::vector<std::shared_ptr<Value>>;
struct List {
    std::vector<std::shared_ptr<Value>> items;
};
struct DictValue {
    std::vector<std::pair<std::shared_ptr<Value>, std::shared_ptr<Value>>> items;
};
struct Mark { };
struct NdArray {
    std::vector<std::size_t> shape;
    std::string dtype;
    std::string raw;
    std::shared_ptr<Value> object; ///< a 0-d object array's item
};

struct Value {
    std::variant<std::monostate, bool, long long, double, std::string, Tuple, List, DictValue, Global, Dtype, NdArray,
        Mark>
        v;
    bool bytes = false; ///< a std::string that was bytes, not text
};

namespace {

using Ptr = std::shared_ptr<Value>;

template <class T> Ptr make(T t)
{
    auto p = std::make_shared<Value>();
    p->v = std::move(t);
    return p;
}

class Machine {
public:
    Machine(const std::string &data, std::size_t start, std::string file)
        : m_data(data)
        , m_pos(start)
        , m_file(std::move(file))
    {
    }

    Ptr run()
    {
        for (;;) {
            if (m_pos >= m_data.size())
                fail("the pickle ends before its STOP");
            const unsigned char op = static_cast<unsigned char>(m_data[m_pos++]);
            switch (op) {
            case 0x80:
                take(1);
                break; // PROTO
            case 0x95:
                take(8);
                break; // FRAME
            case '.':
                return pop(); // STOP
            case '(':
                m_marks.push_back(m_stack.size());
                break;
            case '}':
                push(make(DictValue{}));
                break;
            case ']':
                push(make(List{}));
                break;
            case ')':
                push(make(Tuple{}));
                break;
            case 't':
                push(make(popMark()));
                break;
            case 0x85:
            case 0x86:
            case 0x87: { // TUPLE1-3
                Tuple t(std::size_t(op - 0x84));
                for (std::size_t i = t.size(); i-- > 0;)
                    t[i] = pop();
                push(make(std::move(t)));
                break;
            }
            case 's': {
                Ptr v = pop(), k = pop();
                dict(top()).items.emplace_back(k, v);
                break;
            }
            case 'u':
                setItems(popMark());
                break;
            case 'a': {
                Ptr v = pop();
                list(top()).items.push_back(v);
                break;
            }
            case 'e': {
                Tuple vs = popMark();
                for (Ptr &v : vs)
                    list(top()).items.push_back(v);
                break;
            }
            case 'X':
                push(text(u32()));
                break;
            case 0x8c:
                push(text(u8()));
                break; // SHORT_BINUNICODE
            case 'B':
                push(binary(u32()));
                break;
            case 'C':
                push(binary(u8()));
                break;
            case 'J':
                push(make((long long)std::int32_t(u32())));
                break;
            case 'K':
                push(make((long long)u8()));
                break;
            case 'M': {
                const std::size_t lo = u8();
                push(make((long long)(lo | (u8() << 8))));
                break;
            }
            case 'G':
                push(make(binfloat()));
                break;
            case 'N':
                push(make(std::monostate{}));
                break;
            case 0x88:
                push(make(true));
                break;
            case 0x89:
                push(make(false));
                break;
            case 'c': {
                std::string m = line();
                push(make(Global{ m, line() }));
                break;
            }
            case 0x93: {
                Ptr n = pop(), m = pop();
                push(make(Global{ str(m), str(n) }));
                break;
            } // STACK_GLOBAL
            case 'q':
                memo(u8());
                break;
            case 'r':
                memo(u32());
                break;
            case 0x94:
                memo(m_memo.size());
                break; // MEMOIZE
            case 'h':
                push(recall(u8()));
                break;
            case 'j':
                push(recall(u32()));
                break;
            case 'R': {
                Ptr args = pop(), f = pop();
                push(call(f, args));
                break;
            }
            case 'b': {
                Ptr state = pop();
                build(top(), state);
                break;
            }
            default:
                fail("pickle opcode 0x" + hex(op) + ", which no NumPy file of grasps uses");
            }
        }
    }

    [[noreturn]] void fail(const std::string &why) const
    {
        throw LoadError(m_file, "byte " + std::to_string(m_pos) + ": " + why);
    }

private:
    static std::string hex(unsigned v)
    {
        const char *d = "0123456789abcdef";
        return { d[(v >> 4) & 15], d[v & 15] };
    }
    std::string take(std::size_t n)
    {
        if (n > m_data.size() - m_pos)
            fail("the pickle ends inside a value");
        std::string s = m_data.substr(m_pos, n);
        m_pos += n;
        return s;
    }
    void setItems(const Tuple &kv)
    {
        if (kv.size() % 2)
            fail("SETITEMS with an odd count");
        for (std::size_t i = 0; i < kv.size(); i += 2)
            dict(top()).items.emplace_back(kv[i], kv[i + 1]);
    }
    double binfloat() // BINFLOAT: big-endian
    {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i)
            bits = (bits << 8) | u8();
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
    }
    std::size_t u8() { return static_cast<unsigned char>(take(1)[0]); }
    std::size_t u32()
    {
        const std::string b = take(4);
        std::uint32_t v = 0;
        for (int i = 3; i >= 0; --i)
            v = (v << 8) | static_cast<unsigned char>(b[std::size_t(i)]);
        return v;
    }
    std::string line()
    {
        const std::size_t end = m_data.find('\n', m_pos);
        if (end == std::string::npos || end - m_pos > 200)
            fail("a GLOBAL's name does not end");
        std::string s = m_data.substr(m_pos, end - m_pos);
        m_pos = end + 1;
        return s;
    }
    Ptr text(std::size_t n) { return make(take(n)); }
    Ptr binary(std::size_t n)
    {
        Ptr p = make(take(n));
        p->bytes = true;
        return p;
    }
    void push(Ptr p)
    {
        if (m_stack.size() > 100000)
            fail("the pickle's stack grows past 100000 values");
        m_stack.push_back(std::move(p));
    }
    Ptr pop()
    {
        if (m_stack.empty() || (!m_marks.empty() && m_stack.size() <= m_marks.back()))
            fail("the pickle pops from an empty stack");
        Ptr p = m_stack.back();
        m_stack.pop_back();
        return p;
    }
    Ptr &top()
    {
        if (m_stack.empty())
            fail("the pickle's stack is empty");
        return m_stack.back();
    }
    Tuple popMark()
    {
        if (m_marks.empty())
            fail("the pickle has no MARK to pop to");
        Tuple out(m_stack.begin() + std::ptrdiff_t(m_marks.back()), m_stack.end());
        m_stack.resize(m_marks.back());
        m_marks.pop_back();
        return out;
    }
    DictValue &dict(Ptr &p)
    {
        if (auto *d = std::get_if<DictValue>(&p->v))
            return *d;
        fail("SETITEM on something that is no dict");
    }
    List &list(Ptr &p)
    {
        if (auto *l = std::get_if<List>(&p->v))
            return *l;
        fail("APPEND on something that is no list");
    }
    std::string str(const Ptr &p)
    {
        if (auto *s = std::get_if<std::string>(&p->v))
            return *s;
        fail("a string was expected");
    }
    void memo(std::size_t i)
    {
        if (i > 1000000)
            fail("a memo index past 1000000");
        if (m_memo.size() <= i)
            m_memo.resize(i + 1);
        m_memo[i] = top();
    }
    Ptr recall(std::size_t i)
    {
        if (i >= m_memo.size() || !m_memo[i])
            fail("the pickle recalls memo " + std::to_string(i) + ", never stored");
        return m_memo[i];
    }
    Ptr call(const Ptr &f, const Ptr &args)
    {
        const Global *g = std::get_if<Global>(&f->v);
        const Tuple *a = std::get_if<Tuple>(&args->v);
        if (!g || !a)
            fail("REDUCE of something that is no global");
        const bool multiarray = g->module == "numpy.core.multiarray" || g->module == "numpy._core.multiarray";
        if (multiarray && g->name == "_reconstruct")
            return make(NdArray{});
        if (g->module == "numpy" && g->name == "dtype" && !a->empty())
            return make(Dtype{ str((*a)[0]) });
        if (multiarray && g->name == "scalar" && a->size() == 2) {
            const Dtype *d = std::get_if<Dtype>(&(*a)[0]->v);
            const std::string raw = str((*a)[1]);
            if (d && d->name == "f8" && raw.size() == 8) {
                double v;
                std::memcpy(&v, raw.data(), 8);
                return make(v);
            }
            if (d && d->name == "f4" && raw.size() == 4) {
                float v;
                std::memcpy(&v, raw.data(), 4);
                return make(double(v));
            }
            fail("a NumPy scalar that is no float");
        }
        if (g->module == "_codecs" && g->name == "encode" && !a->empty()) { // protocol 2's bytes
            std::string latin1, s = str((*a)[0]);
            for (std::size_t i = 0; i < s.size(); ++i) {
                const unsigned char c = static_cast<unsigned char>(s[i]);
                latin1 += c < 0x80 ? char(c) : char(((c & 0x1f) << 6) | (static_cast<unsigned char>(s[++i]) & 0x3f));
            }
            Ptr p = make(latin1);
            p->bytes = true;
            return p;
        }
        fail("the pickle calls " + g->module + "." + g->name + ", which no NumPy file of grasps needs");
    }
    void build(Ptr &target, const Ptr &state)
    {
        if (std::holds_alternative<Dtype>(target->v))
            return; // the byte order: NumPy writes '<' for little-endian floats, '|' for objects
        auto *array = std::get_if<NdArray>(&target->v);
        const Tuple *s = std::get_if<Tuple>(&state->v);
        if (!array || !s || s->size() != 5)
            fail("BUILD of something that is no NumPy array");
        const Tuple *shape = std::get_if<Tuple>(&(*s)[1]->v);
        const Dtype *dtype = std::get_if<Dtype>(&(*s)[2]->v);
        if (!shape || !dtype)
            fail("a NumPy array without its shape or dtype");
        std::size_t count = 1;
        for (const Ptr &d : *shape) {
            const long long *n = std::get_if<long long>(&d->v);
            if (!n || *n < 0 || *n > (1 << 26))
                fail("a NumPy array's dimension is out of range");
            array->shape.push_back(std::size_t(*n));
            count *= std::size_t(*n);
            if (count > (std::size_t(1) << 26))
                fail("a NumPy array of more than 2^26 values");
        }
        array->dtype = dtype->name;
        if (const List *l = std::get_if<List>(&(*s)[4]->v)) {
            if (l->items.size() != 1 || !array->shape.empty())
                fail("an object array that holds more than one value");
            array->object = l->items[0];
        } else {
            array->raw = str((*s)[4]);
            const std::size_t size = dtype->name == "f8" ? 8 : dtype->name == "f4" ? 4 : 0;
            if (size == 0 || array->raw.size() != count * size)
                fail("a NumPy array of dtype " + dtype->name + " whose bytes do not fill its shape");
        }
    }

    const std::string &m_data;
    std::size_t m_pos;
    std::string m_file;
    std::vector<Ptr> m_stack, m_memo;
    std::vector<std::size_t> m_marks;
};

} // namespace

Dict::Dict(std::shared_ptr<Value> dict, std::string file)
    : m_dict(std::move(dict))
    , m_file(std::move(file))
{
}

const Value *Dict::find(const std::string &key) const
{
    for (const auto &[k, v] : std::get<DictValue>(m_dict->v).items)
        if (const auto *s = std::get_if<std::string>(&k->v); s && *s == key)
            return v.get();
    return nullptr;
}

std::string Dict::string(const std::string &key, const std::string &otherwise) const
{
    const Value *v = find(key);
    const auto *s = v ? std::get_if<std::string>(&v->v) : nullptr;
    return s ? *s : otherwise;
}

double Dict::number(const std::string &key, double otherwise) const
{
    const Value *v = find(key);
    if (const auto *d = v ? std::get_if<double>(&v->v) : nullptr)
        return *d;
    if (const auto *i = v ? std::get_if<long long>(&v->v) : nullptr)
        return double(*i);
    return otherwise;
}

std::vector<std::string> Dict::strings(const std::string &key) const
{
    std::vector<std::string> out;
    const Value *v = find(key);
    if (const auto *l = v ? std::get_if<List>(&v->v) : nullptr)
        for (const Ptr &item : l->items)
            if (const auto *s = std::get_if<std::string>(&item->v))
                out.push_back(*s);
    return out;
}

Array Dict::array(const std::string &key) const
{
    const Value *v = find(key);
    const auto *a = v ? std::get_if<NdArray>(&v->v) : nullptr;
    if (!a || a->shape.empty() || a->shape.size() > 2)
        throw LoadError(m_file, "'" + key + "' is missing, or no array of one or two dimensions");
    Array out{ key, a->shape, {} };
    const std::size_t size = a->dtype == "f8" ? 8 : 4;
    for (std::size_t i = 0; i < a->raw.size() / size; ++i) {
        double d;
        if (size == 8)
            std::memcpy(&d, a->raw.data() + 8 * i, 8);
        else {
            float f;
            std::memcpy(&f, a->raw.data() + 4 * i, 4);
            d = f;
        }
        if (!std::isfinite(d))
            throw LoadError(m_file, "'" + key + "' holds a value that is not finite");
        out.values.push_back(d);
    }
    return out;
}

Dict readNpyDict(const std::string &bytes, const std::string &file)
{
    std::size_t start = 0;
    if (bytes.rfind("\x93NUMPY", 0) == 0) {
        if (bytes.size() < 10)
            throw LoadError(file, "the .npy header is cut short");
        const int major = static_cast<unsigned char>(bytes[6]);
        const std::size_t length = major == 1
            ? std::size_t(static_cast<unsigned char>(bytes[8])) | std::size_t(static_cast<unsigned char>(bytes[9])) << 8
            : 0;
        if (major != 1 || 10 + length > bytes.size())
            throw LoadError(file, "a .npy of format 1.0 was expected");
        const std::string header = bytes.substr(10, length);
        if (header.find("'|O'") == std::string::npos)
            throw LoadError(file, "the .npy holds no pickled dict (its dtype is not object): " + header);
        start = 10 + length;
    }
    Machine m(bytes, start, file);
    Ptr root = m.run();
    if (auto *a = std::get_if<NdArray>(&root->v); a && a->object)
        root = a->object;
    if (!std::holds_alternative<DictValue>(root->v))
        throw LoadError(file, "the pickle holds no dict");
    return Dict(root, file);
}

} // namespace gw::model::exchange::pickle
