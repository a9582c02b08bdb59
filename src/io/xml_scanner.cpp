#include "xml_scanner.hpp"

#include <algorithm>
#include <charconv>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "text_parsing.hpp"

namespace erythro::io_detail {

std::optional<std::string> XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return v;
  return std::nullopt;
}

std::vector<const XmlElement*> XmlElement::children_named(std::string_view child_name) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement& c : children)
    if (c.name == child_name) out.push_back(&c);
  return out;
}

namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == ':' || c == '-' || c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

class Scanner {
 public:
  Scanner(const std::filesystem::path& path, std::string_view text) : path_(path), text_(text) {}

  InputError error(const std::string& value, const std::string& allowed) const {
    return InputError(fmt::format("{}:{}", path_.string(), line_at(pos_)), value, allowed);
  }

  // 1-based line of a position; counts forward from the last query (positions mostly increase).
  int line_at(std::size_t pos) const {
    pos = std::min(pos, text_.size());
    if (pos < line_pos_) {
      line_pos_ = 0;
      line_ = 1;
    }
    line_ += static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(line_pos_),
                                         text_.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
    line_pos_ = pos;
    return line_;
  }

  bool done() const { return pos_ >= text_.size(); }
  bool starts_with(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  std::size_t pos() const { return pos_; }

  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }

  // Skips past `terminator`; throws if it never comes.
  void skip_past(std::string_view terminator, std::string_view what) {
    const std::size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos)
      throw error(fmt::format("an unterminated {}", what), fmt::format("a {} closed by \"{}\"", what, terminator));
    pos_ = end + terminator.size();
  }

  std::string_view take_until(std::string_view terminator, std::string_view what) {
    const std::size_t start = pos_;
    skip_past(terminator, what);
    return text_.substr(start, pos_ - terminator.size() - start);
  }

  std::string read_name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
    if (pos_ == start)
      throw error(quote(text_.substr(start, 10)), "an XML name (tag or attribute)");
    return std::string(text_.substr(start, pos_ - start));
  }

  void expect(char c, std::string_view context) {
    if (peek() != c)
      throw error(done() ? std::string("end of file") : quote(text_.substr(pos_, 10)),
                  fmt::format("'{}' {}", c, context));
    ++pos_;
  }

  // Character data up to the next '<', entities decoded.
  std::string read_text() {
    const std::size_t start = pos_;
    const std::size_t end = std::min(text_.find('<', pos_), text_.size());
    pos_ = end;
    return decode(text_.substr(start, end - start));
  }

  std::string decode(std::string_view raw) const {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const std::size_t semi = raw.find(';', i);
      if (semi == std::string_view::npos) throw error(quote(raw.substr(i, 10)), "an XML entity like &amp;");
      const std::string_view entity = raw.substr(i + 1, semi - i - 1);
      if (entity == "lt") out += '<';
      else if (entity == "gt") out += '>';
      else if (entity == "amp") out += '&';
      else if (entity == "quot") out += '"';
      else if (entity == "apos") out += '\'';
      else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x' || entity[1] == 'X';
        const std::string_view digits = entity.substr(hex ? 2 : 1);
        unsigned long cp = 0;
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
        if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty() || cp > 0x10FFFF)
          throw error(quote(raw.substr(i, semi - i + 1)), "a valid character reference");
        append_utf8(out, cp);
      } else {
        throw error(quote(raw.substr(i, semi - i + 1)),
                    "one of the XML entities &lt; &gt; &amp; &quot; &apos; or &#N;");
      }
      i = semi;
    }
    return out;
  }

 private:
  const std::filesystem::path& path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  mutable std::size_t line_pos_ = 0;
  mutable int line_ = 1;
};

}  // namespace

XmlElement parse_xml(const std::filesystem::path& path, std::string_view text,
                     const std::vector<std::string>& refused, const std::string& refused_reason) {
  Scanner s(path, text);
  std::vector<XmlElement> stack;
  std::optional<XmlElement> root;

  while (!s.done()) {
    if (s.peek() != '<') {
      const std::size_t at = s.pos();
      std::string chars = s.read_text();
      if (!stack.empty()) {
        stack.back().text += chars;
      } else if (!trim(chars).empty()) {
        throw InputError(fmt::format("{}:{}", path.string(), s.line_at(at)), quote(trim(chars)),
                         "XML markup (text outside the root element)");
      }
      continue;
    }
    if (s.starts_with("<?")) {
      s.skip_past("?>", "processing instruction");
    } else if (s.starts_with("<!--")) {
      s.skip_past("-->", "comment");
    } else if (s.starts_with("<![CDATA[")) {
      s.skip_past("<![CDATA[", "CDATA section");
      const std::string_view data = s.take_until("]]>", "CDATA section");
      if (stack.empty()) throw s.error("a CDATA section outside the root element", "XML markup");
      stack.back().text += std::string(data);
    } else if (s.starts_with("<!")) {
      s.skip_past(">", "declaration");
    } else if (s.starts_with("</")) {
      s.skip_past("</", "end tag");
      const std::string name = s.read_name();
      s.skip_space();
      s.expect('>', fmt::format("closing the end tag </{}>", name));
      if (stack.empty() || stack.back().name != name)
        throw s.error(fmt::format("</{}>", name),
                      stack.empty() ? std::string("no end tag: no element is open")
                                    : fmt::format("</{}> (closing <{}> of line {})", stack.back().name,
                                                  stack.back().name, stack.back().line));
      XmlElement done = std::move(stack.back());
      stack.pop_back();
      if (stack.empty()) {
        if (root) throw s.error(fmt::format("a second root element <{}>", done.name), "a single root element");
        root = std::move(done);
      } else {
        stack.back().children.push_back(std::move(done));
      }
    } else {
      XmlElement element;
      element.line = s.line_at(s.pos());
      s.expect('<', "opening a tag");
      element.name = s.read_name();
      if (std::find(refused.begin(), refused.end(), element.name) != refused.end())
        throw s.error(fmt::format("<{}>", element.name), refused_reason);
      bool self_closing = false;
      while (true) {
        s.skip_space();
        if (s.starts_with("/>")) {
          s.skip_past("/>", "tag");
          self_closing = true;
          break;
        }
        if (s.peek() == '>') {
          s.expect('>', "");
          break;
        }
        if (s.done()) throw s.error("end of file", fmt::format("the end of the tag <{}>", element.name));
        std::string key = s.read_name();
        s.skip_space();
        s.expect('=', fmt::format("after the attribute {} of <{}>", key, element.name));
        s.skip_space();
        const char q = s.peek();
        if (q != '"' && q != '\'')
          throw s.error(fmt::format("an unquoted value of attribute {}", key), "a value in '...' or \"...\"");
        s.expect(q, "");
        const std::string_view raw = s.take_until(std::string_view(&q, 1), "attribute value");
        element.attributes.emplace_back(std::move(key), s.decode(raw));
      }
      if (self_closing) {
        if (stack.empty()) {
          if (root) throw s.error(fmt::format("a second root element <{}>", element.name), "a single root element");
          root = std::move(element);
        } else {
          stack.back().children.push_back(std::move(element));
        }
      } else {
        stack.push_back(std::move(element));
      }
    }
  }
  if (!stack.empty())
    throw InputError(fmt::format("{}:{}", path.string(), stack.back().line),
                     fmt::format("<{}> never closed (end of file)", stack.back().name),
                     fmt::format("a matching </{}>", stack.back().name));
  if (!root) throw InputError(path.string(), "(no XML element)", "an XML file with a root element");
  return std::move(*root);
}

}  // namespace erythro::io_detail
