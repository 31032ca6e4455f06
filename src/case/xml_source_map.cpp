#include "xml_source_map.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace seiche::case_reader {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool starts_with_at(const std::string& text, std::size_t at, const char* prefix) {
  return text.compare(at, std::char_traits<char>::length(prefix), prefix) == 0;
}

/// Appends one code point as UTF-8.
void append_utf8(std::string& out, unsigned long code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

/// Decodes the XML entity starting at text[at] == '&' into `out`; returns the characters consumed
/// (0 when it is not a known entity: the '&' is then kept as it is, as tinyxml2 does).
std::size_t decode_entity(const std::string& text, std::size_t at, std::string& out) {
  static const std::pair<const char*, char> named[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
  for (const auto& [entity, character] : named) {
    if (starts_with_at(text, at, entity)) {
      out += character;
      return std::char_traits<char>::length(entity);
    }
  }
  if (starts_with_at(text, at, "&#")) {
    const std::size_t semicolon = text.find(';', at);
    if (semicolon == std::string::npos || semicolon - at > 12) return 0;
    const bool hex = at + 2 < text.size() && (text[at + 2] == 'x' || text[at + 2] == 'X');
    const std::string digits = text.substr(at + (hex ? 3 : 2), semicolon - at - (hex ? 3 : 2));
    if (digits.empty()) return 0;
    try {
      append_utf8(out, std::stoul(digits, nullptr, hex ? 16 : 10));
    } catch (...) {
      return 0;
    }
    return semicolon - at + 1;
  }
  return 0;
}

/// Appends text[begin, end) to `mapped`, decoding entities when `decode` is set.
void append_mapped(const std::string& text, std::size_t begin, std::size_t end, bool decode,
                   MappedText& mapped) {
  for (std::size_t k = begin; k < end;) {
    if (decode && text[k] == '&') {
      const std::size_t used = decode_entity(text, k, mapped.text);
      if (used > 0) {
        mapped.file_offsets.resize(mapped.text.size(), k);
        k += used;
        continue;
      }
    }
    mapped.text += text[k];
    mapped.file_offsets.push_back(k);
    ++k;
  }
  mapped.end_offset = end;
}

/// Index just past the first occurrence of `terminator` at or after `from` (text size if none).
std::size_t skip_past(const std::string& text, std::size_t from, const char* terminator) {
  const std::size_t found = text.find(terminator, from);
  return found == std::string::npos ? text.size()
                                    : found + std::char_traits<char>::length(terminator);
}

}  // namespace

XmlSourceMap::XmlSourceMap(std::string file, std::string text)
    : file_(std::move(file)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t k = 0; k < text_.size(); ++k)
    if (text_[k] == '\n') line_starts_.push_back(k + 1);
  scan();
}

SourceLocation XmlSourceMap::location(std::size_t offset) const {
  const auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t line_index = static_cast<std::size_t>(next - line_starts_.begin()) - 1;
  return {file_, static_cast<int>(line_index + 1),
          static_cast<int>(offset - line_starts_[line_index] + 1)};
}

std::string XmlSourceMap::line_text(std::size_t offset) const {
  const SourceLocation where = location(offset);
  const std::size_t begin = line_starts_[where.line - 1];
  std::size_t end = text_.find('\n', begin);
  if (end == std::string::npos) end = text_.size();
  if (end > begin && text_[end - 1] == '\r') --end;
  return text_.substr(begin, end - begin);
}

void XmlSourceMap::scan() {
  const std::string& t = text_;
  std::size_t at = 0;
  // Content collection for the innermost open element that has not yet met a child or end tag.
  RawElement* collecting = nullptr;
  auto stop_collecting = [&]() { collecting = nullptr; };
  while (at < t.size()) {
    const std::size_t open = t.find('<', at);
    if (open == std::string::npos) {
      if (collecting) append_mapped(t, at, t.size(), true, collecting->content);
      break;
    }
    if (collecting) append_mapped(t, at, open, true, collecting->content);
    if (starts_with_at(t, open, "<!--")) {
      at = skip_past(t, open + 4, "-->");
      continue;
    }
    if (starts_with_at(t, open, "<![CDATA[")) {
      const std::size_t begin = open + 9;
      const std::size_t close = t.find("]]>", begin);
      const std::size_t end = close == std::string::npos ? t.size() : close;
      if (collecting) append_mapped(t, begin, end, false, collecting->content);
      at = close == std::string::npos ? t.size() : close + 3;
      continue;
    }
    if (starts_with_at(t, open, "<?")) {
      at = skip_past(t, open + 2, "?>");
      continue;
    }
    if (starts_with_at(t, open, "<!")) {  // DOCTYPE and friends, with a possible [internal subset]
      std::size_t k = open + 2;
      int depth = 0;
      while (k < t.size() && !(t[k] == '>' && depth == 0)) {
        if (t[k] == '[') ++depth;
        if (t[k] == ']') --depth;
        ++k;
      }
      at = std::min(k + 1, t.size());
      continue;
    }
    stop_collecting();
    if (starts_with_at(t, open, "</")) {
      at = skip_past(t, open + 2, ">");
      continue;
    }
    // A start tag: name, attributes, then '>' or '/>'.
    RawElement element;
    element.offset = open;
    std::size_t k = open + 1;
    while (k < t.size() && !is_space(t[k]) && t[k] != '/' && t[k] != '>') element.name += t[k++];
    while (k < t.size()) {
      while (k < t.size() && is_space(t[k])) ++k;
      if (k >= t.size()) break;
      if (t[k] == '>') {
        ++k;
        break;
      }
      if (t[k] == '/') {
        element.self_closing = true;
        k = skip_past(t, k, ">");
        break;
      }
      RawAttribute attribute;
      attribute.name_offset = k;
      while (k < t.size() && !is_space(t[k]) && t[k] != '=' && t[k] != '>' && t[k] != '/')
        attribute.name += t[k++];
      while (k < t.size() && is_space(t[k])) ++k;
      if (k < t.size() && t[k] == '=') {
        ++k;
        while (k < t.size() && is_space(t[k])) ++k;
        if (k < t.size() && (t[k] == '"' || t[k] == '\'')) {
          const char quote = t[k++];
          std::size_t close = t.find(quote, k);
          if (close == std::string::npos) close = t.size();
          append_mapped(t, k, close, true, attribute.value);
          k = std::min(close + 1, t.size());
        }
      }
      if (attribute.name.empty()) ++k;  // malformed: tinyxml2 reports it, we only move on
      element.attributes.push_back(std::move(attribute));
    }
    element.content.end_offset = k;
    elements_.push_back(std::move(element));
    collecting = elements_.back().self_closing ? nullptr : &elements_.back();
    at = k;
    // Pointer stability: elements_ may reallocate on the next push_back, but collecting is reset
    // (stop_collecting) before any further start tag is pushed.
  }
}

MappedText trimmed(const MappedText& text) {
  std::size_t begin = 0, end = text.text.size();
  while (begin < end && is_space(text.text[begin])) ++begin;
  while (end > begin && is_space(text.text[end - 1])) --end;
  MappedText result;
  result.text = text.text.substr(begin, end - begin);
  if (!text.file_offsets.empty())
    result.file_offsets.assign(text.file_offsets.begin() + begin, text.file_offsets.begin() + end);
  result.end_offset = end < text.text.size() && !text.file_offsets.empty() ? text.file_offsets[end]
                                                                           : text.end_offset;
  result.source = text.source;
  return result;
}

SourceText to_source_text(const MappedText& text, const XmlSourceMap& map) {
  SourceText source;
  source.text = text.text;
  if (!text.file_offsets.empty())
    source.start = map.location(text.file_offsets.front());
  else
    source.start = map.location(text.end_offset);
  return source;
}

}  // namespace seiche::case_reader
