#pragma once
/// \file
/// \brief Where things sit in the raw text of an XML case file. tinyxml2 gives each element's line
/// but no columns; this map scans the raw text once (start tags, attributes, text and CDATA
/// content, skipping comments, declarations and processing instructions) so that every attribute
/// value and every piece of element text can be traced back to its file line and column.
#include <cstddef>
#include <string>
#include <vector>

#include "seiche/core/diagnostics.hpp"

namespace seiche::case_reader {

/// \brief Decoded text (entities replaced, CDATA unwrapped) with the file offset of every
/// character, so an offset inside the text maps exactly back into the file.
struct MappedText {
  std::string text;
  std::vector<std::size_t> file_offsets;  ///< one per character of `text`; empty: unknown
  std::size_t end_offset = 0;             ///< file offset just past the text
  const class XmlSourceMap* source = nullptr;  ///< the file the offsets refer to; null: unknown
};

struct RawAttribute {
  std::string name;
  std::size_t name_offset = 0;
  MappedText value;
};

/// \brief One start tag of the file, in document order.
struct RawElement {
  std::string name;
  std::size_t offset = 0;  ///< of its '<'
  std::vector<RawAttribute> attributes;
  bool self_closing = false;
  MappedText content;  ///< its text before the first child element or end tag, untrimmed
};

class XmlSourceMap {
 public:
  XmlSourceMap(std::string file, std::string text);

  const std::string& file() const { return file_; }
  /// Every start tag, in the order tinyxml2's depth-first traversal visits elements.
  const std::vector<RawElement>& elements() const { return elements_; }

  /// Line and column (from 1) of a file offset.
  SourceLocation location(std::size_t offset) const;
  /// The full file line holding `offset`, without its newline.
  std::string line_text(std::size_t offset) const;

 private:
  void scan();
  std::string file_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
  std::vector<RawElement> elements_;
};

/// \brief `text` without leading and trailing whitespace, the offsets trimmed alike.
MappedText trimmed(const MappedText& text);

/// \brief A SourceText for the compiler: the text and the file position of its first character.
SourceText to_source_text(const MappedText& text, const XmlSourceMap& map);

}  // namespace seiche::case_reader
