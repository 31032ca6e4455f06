#include "seiche/core/diagnostics.hpp"

#include <gtest/gtest.h>

namespace seiche {

TEST(Diagnostics, ErrorInsideExpressionShowsLineColumnAndCaret) {
  SourceText source{"g * grad(etaa)", {"lake.xml", 12, 5}};
  DiagnosticSink sink;
  sink.error_at(source, 9, "unknown name 'etaa'; did you mean 'eta'?");
  ASSERT_TRUE(sink.has_errors());
  const Diagnostic& d = sink.all().front();
  EXPECT_EQ(d.where.line, 12);
  EXPECT_EQ(d.where.column, 14);
  const std::string text = format(d);
  EXPECT_EQ(text.rfind("lake.xml:12: error: unknown name 'etaa'", 0), 0u) << text;
  EXPECT_NE(text.find("^ column 14"), std::string::npos) << text;
}

TEST(Diagnostics, AHugeLineIsEchoedAsAWindowAroundTheCaret) {
  // A 10 MB generated expression with an unknown name in its middle: the message echoes a short
  // window of the line with the caret under the name, not the line itself.
  const std::string filler(5'000'000, ' ');
  const std::string text = "1 +" + filler + "etaa" + filler + "+ 2";
  SourceText source{text, {"huge.xml", 7, 1}};
  DiagnosticSink sink;
  const std::size_t offset = 3 + filler.size();
  sink.error_at(source, offset, "unknown name 'etaa'");
  const std::string message = format(sink.all().front());
  EXPECT_LT(message.size(), 600u) << message.substr(0, 300);
  const std::size_t echo = message.find(" | ");
  const std::size_t caret = message.find("| ", echo + 3);
  ASSERT_NE(echo, std::string::npos);
  ASSERT_NE(caret, std::string::npos);
  const std::string echoed = message.substr(echo + 3, message.find('\n', echo) - echo - 3);
  const std::size_t caret_column = message.find('^', caret) - (caret + 2);
  EXPECT_EQ(echoed.substr(caret_column, 4), "etaa") << echoed;
  EXPECT_EQ(echoed.rfind("... ", 0), 0u) << "cut at the start";
  EXPECT_EQ(echoed.substr(echoed.size() - 4), " ...") << "cut at the end";
  EXPECT_NE(message.find("^ column " + std::to_string(offset + 1)), std::string::npos)
      << "the column is the real one";
}

TEST(Diagnostics, AShortLineIsEchoedWhole) {
  SourceText source{"a + bb", {"short.xml", 2, 1}};
  DiagnosticSink sink;
  sink.error_at(source, 4, "unknown name 'bb'");
  const std::string message = format(sink.all().front());
  EXPECT_NE(message.find("2 | a + bb\n"), std::string::npos) << message;
  EXPECT_NE(message.find("|     ^ column 5"), std::string::npos) << message;
}

TEST(Diagnostics, OffsetAfterNewlineMovesToNextLine) {
  SourceText source{"a +\n  b_q", {"case.xml", 3, 7}};
  const SourceLocation where = location_of(source, 6);
  EXPECT_EQ(where.line, 4);
  EXPECT_EQ(where.column, 3);
  EXPECT_EQ(line_containing(source, 6), "  b_q");
}

TEST(Diagnostics, ClosestMatchFindsTyposOnly) {
  EXPECT_EQ(closest_match("etaa", {"eta", "b", "v"}), "eta");
  EXPECT_EQ(closest_match("kernal", {"kernel", "radius"}), "kernel");
  EXPECT_EQ(closest_match("zzzzzz", {"eta", "b"}), "");
}

TEST(Diagnostics, JoinAlternatives) {
  EXPECT_EQ(join_alternatives({"a", "b", "c"}), "'a', 'b' or 'c'");
}

}  // namespace seiche
