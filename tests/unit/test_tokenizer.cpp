// The text formats' shared tokenizer (core/Tokenizer.hpp) and TextReader on
// top of it: tokens, lines and the line count every "file:line" error
// depends on, and that TextReader reads the caller's bytes in place.
#include "core/TextReader.hpp"
#include "core/Tokenizer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace ptvk {
namespace {

TEST(Tokenizer, IsSpaceIsTheCLocaleSetOfSixBytes) {
    for (char c : std::string(" \t\n\v\f\r")) EXPECT_TRUE(is_space(c)) << int(c);
    for (int c = 0; c < 256; ++c) {
        const char ch = static_cast<char>(c);
        const bool expected = ch == ' ' || ch == '\t' || ch == '\n' || ch == '\v' || ch == '\f' || ch == '\r';
        EXPECT_EQ(is_space(ch), expected) << c;
    }
}

TEST(Tokenizer, TokensCountTheLinesTheyStartOn) {
    Tokenizer t("a  b\n\n c\r\n\v\fd", 5);
    EXPECT_EQ(t.next_token(), "a");
    EXPECT_EQ(t.line(), 5u);
    EXPECT_EQ(t.next_token(), "b");
    EXPECT_EQ(t.next_token(), "c");
    EXPECT_EQ(t.line(), 7u);
    EXPECT_EQ(t.next_token(), "d");  // \v and \f separate, but only \n counts a line
    EXPECT_EQ(t.line(), 8u);
    EXPECT_EQ(t.next_token(), "");
    EXPECT_FALSE(t.skip_space());
    EXPECT_EQ(t.remaining(), 0u);
}

TEST(Tokenizer, PeekDoesNotConsumeTheToken) {
    Tokenizer t("\n  key value");
    EXPECT_EQ(t.peek_token(), "key");
    EXPECT_EQ(t.line(), 2u);
    EXPECT_EQ(t.next_token(), "key");
    EXPECT_EQ(t.peek_token(), "value");
    EXPECT_EQ(t.next_token(), "value");
    EXPECT_EQ(t.peek_token(), "");
}

TEST(Tokenizer, LinesDropTheirNewlineAndCarriageReturn) {
    Tokenizer t("one two\r\n\nlast");
    EXPECT_EQ(t.next_token(), "one");
    EXPECT_TRUE(t.more_on_line());
    EXPECT_EQ(t.next_line(), std::optional<std::string_view>("two"));
    EXPECT_EQ(t.line(), 2u);
    EXPECT_FALSE(t.more_on_line());
    EXPECT_EQ(t.next_line(), std::optional<std::string_view>(""));
    EXPECT_EQ(t.next_line(), std::optional<std::string_view>("last"));
    EXPECT_EQ(t.line(), 3u);  // no newline after the last line
    EXPECT_EQ(t.next_line(), std::nullopt);
}

TEST(Tokenizer, SeekCountsTheNewlinesItPassesButSkipBytesDoesNot) {
    Tokenizer t("a\nb\nc\nd");
    t.seek(4);
    EXPECT_EQ(t.line(), 3u);
    EXPECT_EQ(t.next_token(), "c");
    t.seek(100);  // clamped to the end
    EXPECT_EQ(t.pos(), 7u);
    Tokenizer b("x\n\n\ny");
    b.skip_bytes(4);  // binary data: its 0x0A bytes are not lines
    EXPECT_EQ(b.line(), 1u);
    EXPECT_EQ(b.next_token(), "y");
    b.skip_bytes(10);
    EXPECT_EQ(b.remaining(), 0u);
}

TEST(Tokenizer, QuoteTokenCutsLongTokensAtFortyCharacters) {
    EXPECT_EQ(quote_token("abc"), "'abc'");
    EXPECT_EQ(quote_token(std::string(40, 'x')), "'" + std::string(40, 'x') + "'");
    EXPECT_EQ(quote_token(std::string(41, 'x')), "'" + std::string(40, 'x') + "...'");
}

TEST(TextReader, ReadsTheCallersBytesWithoutCopying) {
    const std::string file = "3 4.5 word\n";
    TextReader r("f.txt", file);
    EXPECT_EQ(r.text().data(), file.data());
    EXPECT_EQ(r.text().size(), file.size());
    auto tok = r.next_token();
    ASSERT_TRUE(tok);
    EXPECT_EQ(tok->data(), file.data());  // a view into the file, not a copy
}

template <class T>
std::string error_of(const Result<T>& r) {
    return r.ok() ? "(no error)" : r.error().message;
}

TEST(TextReader, TypedReadsNameTheLineInErrors) {
    const std::string file = "7\n-2\nx\n1e999\n";
    TextReader r("f.txt", file);
    auto a = r.next_uint("the count");
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(*a, 7u);
    EXPECT_EQ(error_of(r.next_uint("the size")), "f.txt:2: the size must not be negative, got -2");
    EXPECT_EQ(error_of(r.next_int("the id")), "f.txt:3: expected an integer for the id, got 'x'");
    EXPECT_EQ(error_of(r.next_double("x")), "f.txt:4: x is not finite ('1e999')");
    EXPECT_EQ(error_of(r.next_double("y")), "f.txt:5: unexpected end of file, expected y");
}

}  // namespace
}  // namespace ptvk
