#include "core/Tokenizer.hpp"

namespace ptvk {

std::optional<std::string_view> Tokenizer::next_line() {
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::string_view l = text_.substr(start, pos_ - start);
    if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
    }
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
}

void Tokenizer::seek(std::size_t pos) {
    if (pos > text_.size()) pos = text_.size();
    for (std::size_t i = pos_; i < pos; ++i)
        if (text_[i] == '\n') ++line_;
    pos_ = pos;
}

std::string quote_token(std::string_view tok) {
    std::string s(tok.substr(0, 40));
    if (tok.size() > 40) s += "...";
    return "'" + s + "'";
}

}  // namespace ptvk
