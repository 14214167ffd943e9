#include "model/io/xml_document.h"

#include "core/text_file.h"
#include "io/xml_depth.h"
#include "io/xml_sax.h"
#include "model/core/errors.h"
#include "model/core/limits.h"

#include <xercesc/framework/MemBufInputSource.hpp>
#include <xercesc/framework/XMLGrammarPoolImpl.hpp>
#include <xercesc/sax/EntityResolver.hpp>
#include <xercesc/sax/Locator.hpp>
#include <xercesc/sax/SAXParseException.hpp>
#include <xercesc/sax2/Attributes.hpp>
#include <xercesc/sax2/DefaultHandler.hpp>
#include <xercesc/sax2/SAX2XMLReader.hpp>
#include <xercesc/sax2/XMLReaderFactory.hpp>
#include <xercesc/util/PlatformUtils.hpp>
#include <xercesc/util/SecurityManager.hpp>
#include <xercesc/util/TransService.hpp>
#include <xercesc/util/XMLUni.hpp>

#include <memory>
#include <mutex>

namespace gw::model {

namespace detail {
std::string_view schemaText(); // generated from resources/schema/graspwright.xsd
}

const std::string *XmlElement::attribute(std::string_view key) const
{
    for (const auto &[k, v] : attributes)
        if (k == key)
            return &v;
    return nullptr;
}

const XmlElement *XmlElement::child(std::string_view childName) const
{
    for (const XmlElement &c : children)
        if (c.name == childName)
            return &c;
    return nullptr;
}

namespace {

using namespace xercesc;

std::string utf8(const XMLCh *s, XMLSize_t length)
{
    if (!s || length == 0)
        return {};
    // Most of a database is ASCII: copy it without a transcoder.
    std::string ascii(length, '\0');
    XMLSize_t i = 0;
    for (; i < length && s[i] < 0x80; ++i)
        ascii[i] = static_cast<char>(s[i]);
    if (i == length)
        return ascii;
    TranscodeToStr t(s, length, "UTF-8");
    return { reinterpret_cast<const char *>(t.str()), t.length() };
}

std::string utf8(const XMLCh *s)
{
    return s ? utf8(s, XMLString::stringLen(s)) : std::string();
}

std::string trim(const std::string &s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// Xerces' messages lack a final period; ours are sentences.
std::string sentence(std::string s)
{
    s = trim(s);
    if (!s.empty() && s.back() != '.')
        s += '.';
    return s;
}

using Problem = detail::XmlProblem;

struct Stop { };

/// Builds the element tree for parseXml().
class TreeSink : public detail::XmlSink {
public:
    void startElement(std::string &name, Attributes &attributes, int line, int column) override
    {
        XmlElement e;
        e.name = std::move(name);
        e.line = line;
        e.column = column;
        e.attributes = std::move(attributes);
        m_stack.push_back(std::move(e));
    }
    void endElement(std::string &text) override
    {
        XmlElement e = std::move(m_stack.back());
        m_stack.pop_back();
        e.text = std::move(text);
        if (m_stack.empty())
            root = std::move(e);
        else
            m_stack.back().children.push_back(std::move(e));
    }
    XmlElement root;

private:
    std::vector<XmlElement> m_stack;
};

/// Feeds a sink, records problems, and refuses DOCTYPEs and every external entity.
class Handler : public DefaultHandler {
public:
    Handler(bool collectAll, detail::XmlSink *sink)
        : m_collectAll(collectAll)
        , m_sink(sink)
    {
    }

    void setDocumentLocator(const Locator *const locator) override { m_locator = locator; }

    void startElement(
        const XMLCh *const, const XMLCh *const localname, const XMLCh *const, const Attributes &attrs) override
    {
        m_text.emplace_back();
        ++elements;
        if (!m_sink)
            return;
        std::string name = utf8(localname);
        m_attributes.clear();
        for (XMLSize_t i = 0; i < attrs.getLength(); ++i)
            m_attributes.emplace_back(utf8(attrs.getLocalName(i)), utf8(attrs.getValue(i)));
        m_sink->startElement(name, m_attributes, line(), column());
    }

    void endElement(const XMLCh *const, const XMLCh *const, const XMLCh *const) override
    {
        std::string text = trim(m_text.back());
        m_text.pop_back();
        if (m_sink)
            m_sink->endElement(text);
    }

    void characters(const XMLCh *const chars, const XMLSize_t length) override
    {
        if (!m_text.empty())
            m_text.back() += utf8(chars, length);
    }

    void startDTD(const XMLCh *const, const XMLCh *const, const XMLCh *const) override
    {
        report(line(), column(), "DOCTYPE declarations are not allowed in Graspwright files.", true);
    }

    InputSource *resolveEntity(const XMLCh *const, const XMLCh *const systemId) override
    {
        report(line(), column(),
            "external entity '" + utf8(systemId) + "' refused: Graspwright files may not load other files this way.",
            true);
        return nullptr;
    }

    void warning(const SAXParseException &) override { }
    void error(const SAXParseException &e) override { report(e, false); }
    void fatalError(const SAXParseException &e) override { report(e, true); }

    std::vector<Problem> problems;
    std::size_t elements = 0;

private:
    int line() const { return m_locator ? static_cast<int>(m_locator->getLineNumber()) : 0; }
    int column() const { return m_locator ? static_cast<int>(m_locator->getColumnNumber()) : 0; }

    void report(const SAXParseException &e, bool fatal)
    {
        report(static_cast<int>(e.getLineNumber()), static_cast<int>(e.getColumnNumber()),
            plainer(sentence(utf8(e.getMessage()))), fatal);
    }

    /// Xerces says "value '1e400 (INF)' must be less than maxExclusive facet value 'INF'" of a
    /// number that is not finite; say that instead.
    static std::string plainer(std::string message)
    {
        // Xerces words a minExclusive failure as "must be greater than or equal to minExclusive":
        // the bound itself is what is refused.
        if (const auto p = message.find("greater than or equal to minExclusive"); p != std::string::npos)
            message.replace(p, 37, "greater than minExclusive");
        if (message.find("facet value 'INF'") == std::string::npos
            && message.find("facet value '-INF'") == std::string::npos)
            return message;
        const auto b = message.find("value '");
        const auto e = b == std::string::npos ? b : message.find('\'', b + 7);
        if (e == std::string::npos)
            return message;
        std::string value = message.substr(b + 7, e - b - 7);
        if (const auto p = value.find(" ("); p != std::string::npos)
            value.resize(p);
        return "'" + value + "' is not a finite number.";
    }
    void report(int l, int c, std::string message, bool fatal)
    {
        problems.push_back({ l, c, std::move(message) });
        // After the first problem the document is not what the sink expects: it sees no more.
        m_sink = nullptr;
        if (fatal || !m_collectAll)
            throw Stop{};
    }

    bool m_collectAll;
    detail::XmlSink *m_sink;
    const Locator *m_locator = nullptr;
    std::vector<std::string> m_text;
    detail::XmlSink::Attributes m_attributes;
};

/// The schema grammar, parsed once per process and shared (read-only) by every reader.
class SchemaCache {
public:
    static SchemaCache &instance()
    {
        static SchemaCache cache;
        return cache;
    }
    XMLGrammarPool *pool() const { return m_pool.get(); }

private:
    SchemaCache()
    {
        XMLPlatformUtils::Initialize();
        m_pool = std::make_unique<XMLGrammarPoolImpl>(XMLPlatformUtils::fgMemoryManager);
        std::unique_ptr<SAX2XMLReader> reader(
            XMLReaderFactory::createXMLReader(XMLPlatformUtils::fgMemoryManager, m_pool.get()));
        reader->setFeature(XMLUni::fgSAX2CoreNameSpaces, true);
        reader->setFeature(XMLUni::fgXercesSchema, true);
        reader->setFeature(XMLUni::fgXercesSchemaFullChecking, true);
        const std::string_view xsd = detail::schemaText();
        MemBufInputSource source(reinterpret_cast<const XMLByte *>(xsd.data()), xsd.size(), "graspwright.xsd");
        if (!reader->loadGrammar(source, Grammar::SchemaGrammarType, true))
            throw std::logic_error("the compiled-in Graspwright schema does not load");
        m_pool->lockPool();
    }
    std::unique_ptr<XMLGrammarPool> m_pool;
};

} // namespace

std::vector<detail::XmlProblem> detail::parseXmlInto(
    std::string_view content, const std::string &systemId, bool collectAll, XmlSink *sink, bool schema)
{
    static std::mutex initMutex;
    XMLGrammarPool *pool;
    {
        std::lock_guard lock(initMutex);
        pool = SchemaCache::instance().pool();
    }
    if (!schema)
        pool = nullptr;
    std::unique_ptr<SAX2XMLReader> reader(XMLReaderFactory::createXMLReader(XMLPlatformUtils::fgMemoryManager, pool));
    reader->setFeature(XMLUni::fgSAX2CoreNameSpaces, true);
    reader->setFeature(XMLUni::fgSAX2CoreValidation, schema);
    reader->setFeature(XMLUni::fgXercesDynamic, false);
    reader->setFeature(XMLUni::fgXercesSchema, schema);
    reader->setFeature(XMLUni::fgXercesSchemaFullChecking, schema);
    reader->setFeature(XMLUni::fgXercesUseCachedGrammarInParse, schema);
    reader->setFeature(XMLUni::fgXercesCacheGrammarFromParse, false);
    reader->setFeature(XMLUni::fgXercesLoadSchema, false);
    reader->setFeature(XMLUni::fgXercesLoadExternalDTD, false);
    reader->setFeature(XMLUni::fgXercesDisableDefaultEntityResolution, true);
    reader->setFeature(XMLUni::fgXercesIdentityConstraintChecking, true);
    SecurityManager security;
    security.setEntityExpansionLimit(100);
    reader->setProperty(XMLUni::fgXercesSecurityManager, &security);

    Handler handler(collectAll, sink);
    reader->setContentHandler(&handler);
    reader->setErrorHandler(&handler);
    reader->setLexicalHandler(&handler);
    reader->setEntityResolver(&handler);
    MemBufInputSource source(reinterpret_cast<const XMLByte *>(content.data()), content.size(), systemId.c_str());
    try {
        reader->parse(source);
    } catch (const Stop &) {
    } catch (const XMLException &e) {
        handler.problems.push_back({ 0, 0, sentence(utf8(e.getMessage())) });
    }
    if (handler.problems.empty() && handler.elements == 0)
        handler.problems.push_back({ 1, 1, "the document is empty." });
    return std::move(handler.problems);
}

namespace {

/// Parses into an element tree (root) or, without one, only validates.
std::vector<Problem> parse(
    std::string_view content, const std::string &systemId, bool collectAll, XmlElement *root, bool schema = true)
{
    // A tree of elements (built, and freed, by recursion) goes as deep as the document; a database's
    // reader, which keeps no tree, has its own limit on how deep its branches go.
    if (const detail::DepthProblem deep = root ? detail::tooDeep(content, limits::kXmlDepth) : detail::DepthProblem{})
        return { { deep.line, deep.column,
            "the XML nests elements deeper than " + std::to_string(limits::kXmlDepth) + " levels." } };
    TreeSink tree;
    auto problems = detail::parseXmlInto(content, systemId, collectAll, root ? &tree : nullptr, schema);
    if (root)
        *root = std::move(tree.root);
    return problems;
}

} // namespace

XmlElement parseXml(std::string_view content, const std::string &systemId)
{
    XmlElement root;
    const auto problems = parse(content, systemId, false, &root);
    if (!problems.empty())
        throw LoadError(systemId, problems.front().line, problems.front().column, problems.front().message);
    return root;
}

XmlElement readXmlFile(const std::filesystem::path &file)
{
    return parseXml(readTextFile(file), file.string());
}

XmlElement parseForeignXml(std::string_view content, const std::string &systemId)
{
    XmlElement root;
    const auto problems = parse(content, systemId, false, &root, false);
    if (!problems.empty())
        throw LoadError(systemId, problems.front().line, problems.front().column, problems.front().message);
    return root;
}

XmlElement readForeignXmlFile(const std::filesystem::path &file)
{
    return parseForeignXml(readTextFile(file), file.string());
}

std::vector<std::string> validateXml(std::string_view content, const std::string &systemId)
{
    std::vector<std::string> out;
    for (const Problem &p : parse(content, systemId, true, nullptr))
        out.push_back(LoadError(systemId, p.line, p.column, p.message).what());
    return out;
}

} // namespace gw::model
