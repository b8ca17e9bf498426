// loaders/q3/com_tokenizer.h — the engine's COM_ParseExt tokeniser (qcommon/q_shared.c semantics),
// with line/column tracking for messages. Used by animation.cfg and shader-script parsing.
//
// Rules: bytes <= 0x20 are whitespace (treated as unsigned; the engine's signed char would also
// treat bytes >= 0x80 as whitespace, which no shipped file exercises); "//" comments run to end of
// line and are checked before "/*"; "/* ... */" block comments; '"' starts a quoted token that runs
// to the next '"' (or the end); other tokens run until whitespace (comments inside a word do not
// end it). Tokens are truncated to 1023 characters. A NUL byte ends the text, as in the C engine.
#pragma once

#include <string>
#include <string_view>

namespace md3r {

struct ComToken {
    std::string text;       // empty for end of text, for a quoted "" token, or for a refused line break
    int line = 1;           // 1-based line where the token starts (or where scanning stopped)
    int column = 1;         // 1-based byte column
    bool end = false;       // no more tokens at all
    bool quoted = false;
    bool truncated = false; // longer than 1023 characters in the source
};

class ComTokenizer {
public:
    static constexpr size_t kMaxTokenChars = 1023;

    explicit ComTokenizer(std::string_view text);

    // COM_ParseExt(&p, allow_line_breaks). With allow_line_breaks == false, a token on a later
    // line is not consumed: an empty token comes back instead (end stays false).
    ComToken next(bool allow_line_breaks = true);
    // The token next() would return, without consuming it.
    ComToken peek(bool allow_line_breaks = true) const;
    // SkipRestOfLine: consume everything up to and including the next '\n'.
    void skip_rest_of_line();

    bool at_end() const { return pos_ >= text_.size(); }
    size_t pos() const { return pos_; }
    // A copy positioned here whose text ends at byte `end` (for parsing one braced section).
    ComTokenizer limited(size_t end) const {
        ComTokenizer c = *this;
        if (end < c.text_.size()) c.text_ = c.text_.substr(0, end);
        return c;
    }
    int line() const { return line_; }

private:
    // SkipWhitespace; returns false at end of text.
    bool skip_whitespace(bool& crossed_newline);
    int column_at(size_t pos) const { return static_cast<int>(pos - line_start_) + 1; }

    std::string_view text_;
    size_t pos_ = 0;
    int line_ = 1;
    size_t line_start_ = 0;
    bool done_ = false;
};

}  // namespace md3r
