// The tokenizer of XmlTokenizer.hpp. Well-formedness rules follow XML 1.0
// (W3C, 5th ed.) sections 2.3 (names), 2.4 (character data), 3.1 (tags)
// and 4.1 (character references), minus DTDs.
#include "mesh/XmlTokenizer.hpp"

#include <algorithm>
#include <cstdint>

namespace ptvk {

namespace {

bool is_name_start(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u == '_' || u == ':' || u >= 0x80;
}
bool is_name_char(char c) {
    const auto u = static_cast<unsigned char>(c);
    return is_name_start(c) || (u >= '0' && u <= '9') || u == '-' || u == '.';
}

std::size_t count_newlines(std::string_view s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// Length of a valid reference at s[0] == '&' (including ';'), or 0. The
// longest is "&#x10FFFF;", so only a short window is searched (a value full
// of '&' must not cost quadratic time).
std::size_t reference_length(std::string_view s) {
    const std::size_t semi = s.substr(0, 12).find(';');
    if (semi == std::string_view::npos || semi > 12) return 0;
    const std::string_view body = s.substr(1, semi - 1);
    if (body == "lt" || body == "gt" || body == "amp" || body == "quot" || body == "apos") return semi + 1;
    if (body.size() >= 2 && body[0] == '#') {
        const bool hex = body[1] == 'x';
        const std::string_view digits = body.substr(hex ? 2 : 1);
        if (digits.empty()) return 0;
        std::uint32_t v = 0;
        for (char c : digits) {
            int d;
            if (c >= '0' && c <= '9')
                d = c - '0';
            else if (hex && c >= 'a' && c <= 'f')
                d = c - 'a' + 10;
            else if (hex && c >= 'A' && c <= 'F')
                d = c - 'A' + 10;
            else
                return 0;
            v = v * (hex ? 16u : 10u) + static_cast<std::uint32_t>(d);
        }
        if (v == 0 || v > 0x10FFFF) return 0;
        return semi + 1;
    }
    return 0;
}

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
        out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
        out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
        out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
}

class XmlTokenizer {
public:
    XmlTokenizer(const std::string& name, std::string_view data, const XmlLimits& limits)
        : name_(name), d_(data), limits_(limits) {}

    Result<XmlDocument> run() {
        if (d_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
        std::vector<std::size_t> stack;
        for (;;) {
            const std::size_t lt = d_.find('<', pos_);
            const std::size_t text_end = lt == std::string_view::npos ? d_.size() : lt;
            if (text_end > pos_) {
                const std::string_view text = d_.substr(pos_, text_end - pos_);
                if (!stack.empty()) {
                    doc_.nodes[stack.back()].text.push_back({pos_, text_end, line_});
                } else {
                    for (std::size_t i = 0; i < text.size(); ++i)
                        if (!is_xml_space(text[i])) {
                            line_ += count_newlines(text.substr(0, i));
                            return error(doc_.root != kXmlNone ? "content after the root element"
                                                            : "text before the root element");
                        }
                }
                line_ += count_newlines(text);
            }
            if (lt == std::string_view::npos) break;
            pos_ = lt;
            const std::string_view rest = d_.substr(pos_);
            if (rest.starts_with("<?")) {
                PTVK_CHECK_OK(skip_until("?>", "processing instruction"));
            } else if (rest.starts_with("<!--")) {
                PTVK_CHECK_OK(skip_until("-->", "comment"));
            } else if (rest.starts_with("<![CDATA[")) {
                if (stack.empty()) return error("CDATA outside the root element");
                const std::size_t e = d_.find("]]>", pos_ + 9);
                if (e == std::string_view::npos) return error("unterminated CDATA section");
                doc_.nodes[stack.back()].text.push_back({pos_ + 9, e, line_});
                line_ += count_newlines(d_.substr(pos_, e - pos_));
                pos_ = e + 3;
            } else if (rest.starts_with("<!")) {
                return error("DOCTYPE and other markup declarations are not supported");
            } else if (rest.starts_with("</")) {
                pos_ += 2;
                const std::string_view nm = read_name();
                if (nm.empty()) return error("expected an element name after '</'");
                skip_space();
                if (pos_ >= d_.size() || d_[pos_] != '>')
                    return error("expected '>' to end </" + std::string(nm) + ">");
                ++pos_;
                if (stack.empty()) return error("end tag </" + std::string(nm) + "> without a start tag");
                const XmlNode& open = doc_.nodes[stack.back()];
                if (open.name != nm)
                    return error("end tag </" + std::string(nm) + "> does not match <" + std::string(open.name) +
                                 "> opened at line " + std::to_string(open.line));
                stack.pop_back();
            } else {
                PTVK_CHECK_OK(start_tag(stack));
            }
        }
        if (!stack.empty()) {
            const XmlNode& open = doc_.nodes[stack.back()];
            return error("unexpected end of file: <" + std::string(open.name) + "> opened at line " +
                         std::to_string(open.line) + " is not closed");
        }
        if (doc_.root == kXmlNone) return error("no root element");
        return std::move(doc_);
    }

private:
    Error error(std::string_view msg) const { return Error::at_line(name_, line_, msg); }

    void skip_space() {
        while (pos_ < d_.size() && is_xml_space(d_[pos_])) {
            if (d_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    std::string_view read_name() {
        const std::size_t start = pos_;
        if (pos_ >= d_.size() || !is_name_start(d_[pos_])) return {};
        while (pos_ < d_.size() && is_name_char(d_[pos_])) ++pos_;
        return d_.substr(start, pos_ - start);
    }
    Result<void> skip_until(std::string_view end, std::string_view what) {
        const std::size_t e = d_.find(end, pos_ + 2);
        if (e == std::string_view::npos) return error("unterminated " + std::string(what));
        line_ += count_newlines(d_.substr(pos_, e - pos_));
        pos_ = e + end.size();
        return success();
    }

    Result<void> start_tag(std::vector<std::size_t>& stack) {
        ++pos_;  // '<'
        const std::string_view nm = read_name();
        if (nm.empty()) return error("expected an element name after '<'");
        if (stack.empty() && doc_.root != kXmlNone) return error("more than one root element");
        if (doc_.nodes.size() >= limits_.max_elements)
            return error("more than " + std::to_string(limits_.max_elements) + " XML elements");
        if (stack.size() >= limits_.max_depth) return error("elements nested more than " + std::to_string(limits_.max_depth) + " deep");
        XmlNode node;
        node.name = nm;
        node.line = line_;
        bool self_closing = false;
        for (;;) {
            const std::size_t before = pos_;
            skip_space();
            if (pos_ >= d_.size()) return error("unexpected end of file inside <" + std::string(nm) + ">");
            if (d_[pos_] == '>') {
                ++pos_;
                break;
            }
            if (d_.substr(pos_).starts_with("/>")) {
                pos_ += 2;
                self_closing = true;
                break;
            }
            if (pos_ == before) return error("expected whitespace before an attribute of <" + std::string(nm) + ">");
            const std::string_view an = read_name();
            if (an.empty())
                return error("unexpected character " + quote_token(d_.substr(pos_, 1)) + " in <" + std::string(nm) + ">");
            skip_space();
            if (pos_ >= d_.size() || d_[pos_] != '=')
                return error("expected '=' after attribute '" + std::string(an) + "'");
            ++pos_;
            skip_space();
            if (pos_ >= d_.size() || (d_[pos_] != '"' && d_[pos_] != '\''))
                return error("the value of attribute '" + std::string(an) + "' must be quoted");
            const char q = d_[pos_++];
            const std::size_t e = d_.find(q, pos_);
            if (e == std::string_view::npos) return error("unterminated value of attribute '" + std::string(an) + "'");
            const std::string_view raw = d_.substr(pos_, e - pos_);
            for (std::size_t i = 0; i < raw.size(); ++i) {
                if (raw[i] == '<') return error("'<' in the value of attribute '" + std::string(an) + "'");
                if (raw[i] == '&' && reference_length(raw.substr(i)) == 0)
                    return error("invalid character reference in attribute '" + std::string(an) + "'");
            }
            for (const auto& a : node.attrs)
                if (a.name == an) return error("duplicate attribute '" + std::string(an) + "'");
            if (node.attrs.size() >= limits_.max_attributes)
                return error("<" + std::string(nm) + "> has more than " + std::to_string(limits_.max_attributes) +
                             " attributes");
            node.attrs.push_back({an, raw});
            line_ += count_newlines(raw);
            pos_ = e + 1;
        }
        const std::size_t index = doc_.nodes.size();
        if (!stack.empty()) doc_.nodes[stack.back()].children.push_back(index);
        else doc_.root = index;
        doc_.nodes.push_back(std::move(node));
        if (self_closing) return success();
        stack.push_back(index);
        if (!limits_.opaque_element.empty() && nm == limits_.opaque_element) {
            // The payload is binary (or base64) from just after '_' to the
            // closing tag; it may contain '<', so it is not tokenized. The
            // last closing tag in the file ends it.
            const std::string tag(nm);
            if (doc_.has_opaque) return error("a second <" + tag + ">");
            skip_space();
            if (pos_ >= d_.size() || d_[pos_] != '_') return error("<" + tag + "> must start with '_'");
            const std::size_t begin = pos_ + 1;
            const std::size_t end = d_.rfind("</" + tag + ">");
            if (end == std::string_view::npos || end < begin) return error("<" + tag + "> is not closed");
            doc_.has_opaque = true;
            doc_.opaque_node = index;
            doc_.opaque_begin = begin;
            doc_.opaque_end = end;
            pos_ = end;
        }
        return success();
    }

    const std::string& name_;
    std::string_view d_;
    const XmlLimits& limits_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    XmlDocument doc_;
};

}  // namespace

bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Replaces the references in an attribute value (validated by the tokenizer).
std::string decode_xml_references(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size();) {
        if (raw[i] != '&') {
            out.push_back(raw[i++]);
            continue;
        }
        const std::size_t len = reference_length(raw.substr(i));
        const std::string_view body = raw.substr(i + 1, len - 2);
        if (body == "lt") out.push_back('<');
        else if (body == "gt") out.push_back('>');
        else if (body == "amp") out.push_back('&');
        else if (body == "quot") out.push_back('"');
        else if (body == "apos") out.push_back('\'');
        else {
            const bool hex = body[1] == 'x';
            std::uint32_t v = 0;
            for (char c : body.substr(hex ? 2 : 1))
                v = v * (hex ? 16u : 10u) +
                    static_cast<std::uint32_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
            append_utf8(out, v);
        }
        i += len;
    }
    return out;
}

const XmlNode* XmlDocument::child(const XmlNode& n, std::string_view tag) const {
    for (auto c : n.children)
        if (nodes[c].name == tag) return &nodes[c];
    return nullptr;
}

std::vector<const XmlNode*> XmlDocument::children(const XmlNode& n, std::string_view tag) const {
    std::vector<const XmlNode*> out;
    for (auto c : n.children)
        if (nodes[c].name == tag) out.push_back(&nodes[c]);
    return out;
}

std::optional<std::string> xml_attr(const XmlNode& n, std::string_view key) {
    for (const auto& a : n.attrs)
        if (a.name == key) return decode_xml_references(a.raw);
    return std::nullopt;
}

Result<XmlDocument> parse_xml(const std::string& name, std::string_view data, const XmlLimits& limits) {
    XmlTokenizer t(name, data, limits);
    return t.run();
}

}  // namespace ptvk
