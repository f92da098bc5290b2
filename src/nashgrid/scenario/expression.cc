#include "nashgrid/scenario/expression.h"

#include <cctype>

namespace nashgrid {

namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::map<std::string, Rational>& names, const SourceLocation& where)
      : text_(text), names_(names), where_(where) {}

  Rational parse() {
    skip_space();
    if (pos_ == text_.size()) fail(pos_, "empty expression");
    Rational v = sum();
    skip_space();
    if (pos_ != text_.size()) fail(pos_, std::string("unexpected '") + text_[pos_] + "' in expression");
    return v;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    SourceLocation w = where_;
    if (w.column > 0) w.column += static_cast<int>(at);
    // Long inputs are quoted around the offending character only.
    std::string quoted(text_);
    if (quoted.size() > 80) {
      const std::size_t from = at > 40 ? at - 40 : 0;
      quoted = (from > 0 ? "..." : "") + std::string(text_.substr(from, 80)) +
               (from + 80 < text_.size() ? "..." : "");
    }
    throw InputError(w, what + " (in \"" + quoted + "\")");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  Rational sum() {
    Rational v = product();
    for (;;) {
      if (accept('+'))
        v += product();
      else if (accept('-'))
        v -= product();
      else
        return v;
    }
  }
  Rational product() {
    Rational v = unary();
    for (;;) {
      if (accept('*')) {
        v *= unary();
      } else if (accept('/')) {
        skip_space();
        std::size_t at = pos_;
        Rational d = unary();
        if (d == 0) fail(at, "division by zero");
        v /= d;
      } else {
        return v;
      }
    }
  }
  // Parentheses and unary signs recurse: a depth limit keeps a hostile or mistyped input
  // ("((((...", "----...") from overflowing the stack.
  struct Nesting {
    Parser& p;
    explicit Nesting(Parser& parser, std::size_t at) : p(parser) {
      if (++p.depth_ > kMaxExpressionDepth)
        p.fail(at, "expression nested deeper than " + std::to_string(kMaxExpressionDepth) + " levels");
    }
    ~Nesting() { --p.depth_; }
  };
  Rational unary() {
    skip_space();
    const std::size_t at = pos_;
    if (accept('-')) {
      Nesting nest(*this, at);
      return -unary();
    }
    if (accept('+')) {
      Nesting nest(*this, at);
      return unary();
    }
    return primary();
  }
  Rational primary() {
    skip_space();
    if (pos_ == text_.size()) fail(pos_, "expression ends where a value was expected");
    std::size_t start = pos_;
    char c = text_[pos_];
    if (c == '(') {
      Nesting nest(*this, pos_);
      ++pos_;
      Rational v = sum();
      if (!accept(')')) fail(pos_, "missing ')'");
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      // A decimal literal (digits, one point, an optional exponent); "1/3" is 1 divided by 3.
      while (pos_ < text_.size() &&
             (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.'))
        ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
        std::size_t e = pos_ + 1;
        if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
        if (e < text_.size() && std::isdigit(static_cast<unsigned char>(text_[e]))) {
          pos_ = e;
          while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
        }
      }
      auto v = parse_rational(text_.substr(start, pos_ - start));
      if (!v) fail(start, "bad number '" + std::string(text_.substr(start, pos_ - start)) + "'");
      return *v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
      std::string name(text_.substr(start, pos_ - start));
      auto it = names_.find(name);
      if (it == names_.end()) fail(start, "unknown parameter '" + name + "'");
      return it->second;
    }
    fail(start, std::string("unexpected '") + c + "' in expression");
  }

  std::string_view text_;
  const std::map<std::string, Rational>& names_;
  const SourceLocation& where_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Rational evaluate_expression(std::string_view text, const std::map<std::string, Rational>& names,
                             const SourceLocation& where) {
  return Parser(text, names, where).parse();
}

}  // namespace nashgrid
