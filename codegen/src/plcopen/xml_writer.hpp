// A small streaming XML writer (header-only) for the PLCopen export: elements, attributes and text, escaped and
// forced to well-formed UTF-8 (ST sources may carry Latin-1 bytes or control characters in comments).
#pragma once
#include <cassert>
#include <string>
#include <utility>
#include <vector>

#include <stc/utf8.hpp>

namespace stc::xml {

using Attrs = std::vector<std::pair<std::string, std::string>>;

// Valid UTF-8 without the characters XML 1.0 forbids. Invalid bytes become U+FFFD; C0 controls other
// than TAB, LF and CR are dropped.
std::string sanitize_utf8(const std::string& s);
// Escapes for element content (&, <, >, CR) and for double-quoted attribute values (also ", TAB, LF, CR).
std::string escape_text(const std::string& s);
std::string escape_attr(const std::string& s);

class Writer {
 public:
  Writer();
  // <tag a="v">, indented on its own line; children follow until close().
  void open(const std::string& tag, const Attrs& attrs = {});
  // <tag a="v"/>
  void empty(const std::string& tag, const Attrs& attrs = {});
  // <tag a="v">text</tag> on one line; the text is written verbatim (escaped), without indentation.
  void text_element(const std::string& tag, const std::string& text, const Attrs& attrs = {});
  void close();
  // The document; every element must be closed.
  const std::string& str() const { return out_; }

 private:
  std::string out_;
  std::vector<std::string> stack_;
  void start_tag(const std::string& tag, const Attrs& attrs);
  void indent();
};

// ---------------------------------------------------------------- implementation



inline std::string sanitize_utf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    unsigned cp = 0;
    std::size_t n = stc::utf8_sequence(s, i, cp);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
      continue;
    }
    bool allowed = cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp != 0xFFFE && cp != 0xFFFF);
    if (allowed) out.append(s, i, n);
    i += n;
  }
  return out;
}

inline std::string escape_text(const std::string& s) {
  std::string out;
  for (char c : sanitize_utf8(s)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\r': out += "&#13;"; break;  // a literal CR would be normalised away by the reader
      default: out += c;
    }
  }
  return out;
}

inline std::string escape_attr(const std::string& s) {
  std::string out;
  for (char c : sanitize_utf8(s)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\t': out += "&#9;"; break;  // attribute-value normalisation would turn these into spaces
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: out += c;
    }
  }
  return out;
}

inline Writer::Writer() { out_ = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"; }

inline void Writer::indent() { out_.append(stack_.size() * 2, ' '); }

inline void Writer::start_tag(const std::string& tag, const Attrs& attrs) {
  indent();
  out_ += '<';
  out_ += tag;
  for (const auto& [k, v] : attrs) {
    out_ += ' ';
    out_ += k;
    out_ += "=\"";
    out_ += escape_attr(v);
    out_ += '"';
  }
}

inline void Writer::open(const std::string& tag, const Attrs& attrs) {
  start_tag(tag, attrs);
  out_ += ">\n";
  stack_.push_back(tag);
}

inline void Writer::empty(const std::string& tag, const Attrs& attrs) {
  start_tag(tag, attrs);
  out_ += "/>\n";
}

inline void Writer::text_element(const std::string& tag, const std::string& text, const Attrs& attrs) {
  start_tag(tag, attrs);
  out_ += '>';
  out_ += escape_text(text);
  out_ += "</" + tag + ">\n";
}

inline void Writer::close() {
  assert(!stack_.empty());
  std::string tag = std::move(stack_.back());
  stack_.pop_back();
  indent();
  out_ += "</" + tag + ">\n";
}

}  // namespace stc::xml
