#pragma once
// A small strict XML reader for the tests of the VTK files (elements, attributes, text; no
// DTD, no entities beyond the five predefined ones). Throws std::runtime_error on anything
// that is not well-formed, e.g. a mismatched end tag or a duplicate attribute.
#include <cctype>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace isph::testing {

struct XmlElement {
    std::string name;
    std::map<std::string, std::string> attr;
    std::vector<XmlElement> children;
    std::string text;  // character data directly inside, concatenated

    const XmlElement* child(const std::string& n) const {
        for (const XmlElement& c : children)
            if (c.name == n) return &c;
        return nullptr;
    }
    std::vector<const XmlElement*> all(const std::string& n) const {
        std::vector<const XmlElement*> r;
        for (const XmlElement& c : children)
            if (c.name == n) r.push_back(&c);
        return r;
    }
    // the descendant with attribute Name == n (DataArray lookup)
    const XmlElement* named(const std::string& n) const {
        auto it = attr.find("Name");
        if (it != attr.end() && it->second == n) return this;
        for (const XmlElement& c : children)
            if (const XmlElement* e = c.named(n)) return e;
        return nullptr;
    }
};

class XmlReader {
   public:
    explicit XmlReader(std::string s) : s_(std::move(s)) {}

    XmlElement document() {
        skip_space();
        if (s_.compare(i_, 5, "<?xml") == 0) {
            const std::size_t e = s_.find("?>", i_);
            if (e == std::string::npos) fail("unterminated XML declaration");
            i_ = e + 2;
        }
        skip_space();
        XmlElement root = element();
        skip_space();
        if (i_ != s_.size()) fail("content after the root element");
        return root;
    }

   private:
    [[noreturn]] void fail(const std::string& why) const {
        throw std::runtime_error("XML error at offset " + std::to_string(i_) + ": " + why);
    }
    void skip_space() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    static bool name_char(char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
               c == ':';
    }
    std::string name() {
        const std::size_t b = i_;
        while (i_ < s_.size() && name_char(s_[i_])) ++i_;
        if (b == i_) fail("expected a name");
        return s_.substr(b, i_ - b);
    }
    std::string unescape(const std::string& t) const {
        std::string r;
        for (std::size_t k = 0; k < t.size(); ++k) {
            if (t[k] == '<') fail("'<' in text or attribute");
            if (t[k] != '&') {
                r += t[k];
                continue;
            }
            const std::size_t e = t.find(';', k);
            if (e == std::string::npos) fail("unterminated entity");
            const std::string ent = t.substr(k + 1, e - k - 1);
            if (ent == "amp")
                r += '&';
            else if (ent == "lt")
                r += '<';
            else if (ent == "gt")
                r += '>';
            else if (ent == "quot")
                r += '"';
            else if (ent == "apos")
                r += '\'';
            else
                fail("unknown entity &" + ent + ";");
            k = e;
        }
        return r;
    }
    XmlElement element() {
        if (i_ >= s_.size() || s_[i_] != '<') fail("expected '<'");
        ++i_;
        XmlElement el;
        el.name = name();
        while (true) {
            skip_space();
            if (i_ >= s_.size()) fail("unterminated start tag");
            if (s_.compare(i_, 2, "/>") == 0) {
                i_ += 2;
                return el;
            }
            if (s_[i_] == '>') {
                ++i_;
                break;
            }
            const std::string key = name();
            skip_space();
            if (i_ >= s_.size() || s_[i_] != '=') fail("expected '=' after attribute " + key);
            ++i_;
            skip_space();
            if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("expected a quote");
            const char q = s_[i_++];
            const std::size_t e = s_.find(q, i_);
            if (e == std::string::npos) fail("unterminated attribute value");
            if (!el.attr.emplace(key, unescape(s_.substr(i_, e - i_))).second)
                fail("duplicate attribute " + key);
            i_ = e + 1;
        }
        while (true) {
            const std::size_t lt = s_.find('<', i_);
            if (lt == std::string::npos) fail("missing end tag </" + el.name + ">");
            el.text += unescape(s_.substr(i_, lt - i_));
            i_ = lt;
            if (s_.compare(i_, 2, "</") == 0) {
                i_ += 2;
                const std::string end = name();
                if (end != el.name) fail("end tag </" + end + "> does not match <" + el.name + ">");
                skip_space();
                if (i_ >= s_.size() || s_[i_] != '>') fail("expected '>'");
                ++i_;
                return el;
            }
            el.children.push_back(element());
        }
    }

    std::string s_;
    std::size_t i_ = 0;
};

inline XmlElement parse_xml(const std::string& text) { return XmlReader(text).document(); }

/// Decodes standard base64 (whitespace ignored); throws on a bad character.
inline std::vector<unsigned char> decode_base64(const std::string& s) {
    std::vector<unsigned char> out;
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : s) {
        if (std::isspace(static_cast<unsigned char>(c))) continue;
        if (c == '=') break;
        int v;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+')
            v = 62;
        else if (c == '/')
            v = 63;
        else
            throw std::runtime_error(std::string("bad base64 character '") + c + "'");
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
        }
    }
    return out;
}

/// The values of an inline binary VTK DataArray (UInt64 byte-count header, little endian);
/// throws if the header does not match the data.
template <class T>
std::vector<T> decode_vtk_array(const XmlElement& array) {
    const std::vector<unsigned char> b = decode_base64(array.text);
    std::uint64_t n = 0;
    if (b.size() < sizeof n) throw std::runtime_error("DataArray shorter than its header");
    std::memcpy(&n, b.data(), sizeof n);
    if (n != b.size() - sizeof n || n % sizeof(T) != 0)
        throw std::runtime_error("DataArray header says " + std::to_string(n) + " bytes, has " +
                                 std::to_string(b.size() - sizeof n));
    std::vector<T> v(n / sizeof(T));
    if (n > 0) std::memcpy(v.data(), b.data() + sizeof n, n);
    return v;
}

}  // namespace isph::testing
