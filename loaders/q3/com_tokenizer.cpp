// loaders/q3/com_tokenizer.cpp — COM_ParseExt emulation with line tracking.
#include "loaders/q3/com_tokenizer.h"

namespace md3r {

ComTokenizer::ComTokenizer(std::string_view text) : text_(text) {
    size_t nul = text_.find('\0');
    if (nul != std::string_view::npos) text_ = text_.substr(0, nul);
}

bool ComTokenizer::skip_whitespace(bool& crossed_newline) {
    while (pos_ < text_.size() && static_cast<unsigned char>(text_[pos_]) <= 0x20) {
        if (text_[pos_] == '\n') {
            crossed_newline = true;
            ++line_;
            line_start_ = pos_ + 1;
        }
        ++pos_;
    }
    return pos_ < text_.size();
}

ComToken ComTokenizer::next(bool allow_line_breaks) {
    ComToken tok;
    if (done_) {
        tok.end = true;
        tok.line = line_;
        tok.column = column_at(pos_);
        return tok;
    }
    bool crossed = false;
    for (;;) {
        if (!skip_whitespace(crossed)) {
            done_ = true;
            tok.end = true;
            tok.line = line_;
            tok.column = column_at(pos_);
            return tok;
        }
        if (crossed && !allow_line_breaks) {
            tok.line = line_;
            tok.column = column_at(pos_);
            return tok;
        }
        char c = text_[pos_];
        char c1 = pos_ + 1 < text_.size() ? text_[pos_ + 1] : '\0';
        if (c == '/' && c1 == '/') {  // checked before "/*": "//****" banners are line comments
            pos_ += 2;
            while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        } else if (c == '/' && c1 == '*') {
            pos_ += 2;
            while (pos_ < text_.size() && !(text_[pos_] == '*' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/')) {
                if (text_[pos_] == '\n') {
                    ++line_;
                    line_start_ = pos_ + 1;
                }
                ++pos_;
            }
            if (pos_ < text_.size()) pos_ += 2;
        } else {
            break;
        }
    }
    tok.line = line_;
    tok.column = column_at(pos_);
    if (text_[pos_] == '"') {
        tok.quoted = true;
        ++pos_;
        while (pos_ < text_.size()) {
            char c = text_[pos_++];
            if (c == '"') return tok;
            if (c == '\n') {
                ++line_;
                line_start_ = pos_;
            }
            if (tok.text.size() < kMaxTokenChars) tok.text.push_back(c);
            else tok.truncated = true;
        }
        return tok;  // unterminated quote: runs to the end of the text
    }
    do {
        if (tok.text.size() < kMaxTokenChars) tok.text.push_back(text_[pos_]);
        else tok.truncated = true;
        ++pos_;
    } while (pos_ < text_.size() && static_cast<unsigned char>(text_[pos_]) > 0x20);
    return tok;
}

ComToken ComTokenizer::peek(bool allow_line_breaks) const {
    ComTokenizer copy = *this;
    return copy.next(allow_line_breaks);
}

void ComTokenizer::skip_rest_of_line() {
    while (pos_ < text_.size()) {
        char c = text_[pos_++];
        if (c == '\n') {
            ++line_;
            line_start_ = pos_;
            break;
        }
    }
}

}  // namespace md3r
